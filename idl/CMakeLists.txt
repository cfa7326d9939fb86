# DDS types generated at build time by fastddsgen (with type objects, so
# tools can discover the types) from wns.idl.
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_sources ${gen_dir}/wns.cxx ${gen_dir}/wnsPubSubTypes.cxx ${gen_dir}/wnsTypeObject.cxx)
set(gen_headers ${gen_dir}/wns.h ${gen_dir}/wnsPubSubTypes.h ${gen_dir}/wnsTypeObject.h)
add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -typeobject -replace -d ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/wns.idl
  COMMAND ${CMAKE_COMMAND} -DFILE=${gen_dir}/wnsTypeObject.cxx -P ${CMAKE_CURRENT_SOURCE_DIR}/register_once.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wns.idl ${CMAKE_CURRENT_SOURCE_DIR}/register_once.cmake
  COMMENT "fastddsgen wns.idl"
  VERBATIM)

# The IDL text itself, for the schema records of recordings (wns/idl/text.hpp).
set(idl_text_cpp ${CMAKE_CURRENT_BINARY_DIR}/wns_idl_text.cpp)
add_custom_command(
  OUTPUT ${idl_text_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/wns.idl -DOUT=${idl_text_cpp} -DNAME=kWnsIdl
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wns.idl ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "embedding wns.idl"
  VERBATIM)

add_library(wns_idl ${gen_sources} ${idl_text_cpp})
target_include_directories(wns_idl SYSTEM PUBLIC ${gen_dir})
target_include_directories(wns_idl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_idl PUBLIC fastrtps fastcdr)
# Generated code: its own warnings are not ours to fix.
target_compile_options(wns_idl PRIVATE -w)
