# MCAP (https://mcap.dev/spec) written from the specification: a chunked,
# indexed writer (zstd, lz4 or none), a checking reader, recovery of an
# unclosed file. No DDS here: the recorder, the player and the info tool
# (services/wns-record, wns-replay, wns-info) use it with DDS.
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
