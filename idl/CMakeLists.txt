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

add_library(wns_idl ${gen_sources})
target_include_directories(wns_idl SYSTEM PUBLIC ${gen_dir})
target_link_libraries(wns_idl PUBLIC fastrtps fastcdr)
# Generated code: its own warnings are not ours to fix.
target_compile_options(wns_idl PRIVATE -w)
