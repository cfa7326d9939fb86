# wns-export: recordings and the live pose stream to GPX, KML, GeoJSON, CSV
# and NMEA through the pure writers of common/export. The inputs and the run
# are a library so that tests/export drives them in process.
add_library(wns_export_run STATIC inputs.cpp pose_convert.cpp export_run.cpp)
target_include_directories(wns_export_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_export_run PUBLIC wns_export wns_mcap wns_dds wns_idl PRIVATE wns_warnings)

add_executable(wns-export main.cpp)
target_link_libraries(wns-export PRIVATE wns_export_run wns_service wns_warnings)
