# MCAP (https://mcap.dev/spec) written from the specification: a chunked,
# indexed writer (zstd, lz4 or none), a checking reader, recovery of an
# unclosed file. No DDS here; the recorder, player and info tool that use it
# with DDS are added below, and its tests.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

set(wns_mcap_sources
  src/compression.cpp
  src/crc32.cpp
  src/reader.cpp
  src/recover.cpp
  src/source.cpp
  src/writer.cpp)
add_library(wns_mcap STATIC ${wns_mcap_sources})
target_include_directories(wns_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 wns_warnings)

# The tools need the DDS layer; the fuzz build (WNS_FUZZ) has none.
set(wns_root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
if(TARGET wns_dds)
  add_subdirectory(${wns_root}/services/wns-record ${CMAKE_BINARY_DIR}/services/wns-record)
  add_subdirectory(${wns_root}/services/wns-replay ${CMAKE_BINARY_DIR}/services/wns-replay)
  add_subdirectory(${wns_root}/services/wns-info ${CMAKE_BINARY_DIR}/services/wns-info)
endif()
if(WNS_BUILD_TESTS AND NOT WNS_FUZZ)
  if(TARGET wns_test_support)
    add_subdirectory(${wns_root}/tests/mcap ${CMAKE_BINARY_DIR}/tests/mcap)
  else()
    message(WARNING "common/mcap: its tests need wns_test_support; add common/mcap after tests/ in the top level")
  endif()
endif()
