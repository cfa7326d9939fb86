# Export tests: known answers per writer and for GPS to UTC, GeoJSON read
# back with nlohmann-json, end to end from recordings written with the
# recorder's file side (damaged ones too), and gpsbabel as an independent
# reader of the GPX, KML and NMEA files.
include(GoogleTest)
add_executable(test_export test_export_writers.cpp test_export_geojson.cpp test_export_recording.cpp)
target_link_libraries(test_export PRIVATE wns_export wns_export_run wns_record_files wns_test_support
                                          nlohmann_json::nlohmann_json wns_warnings)
target_compile_definitions(test_export PRIVATE WNS_EXPORT_BIN="$<TARGET_FILE:wns-export>")
add_dependencies(test_export wns-export)
gtest_discover_tests(test_export)

find_program(GPSBABEL gpsbabel)
if(GPSBABEL)
  add_executable(test_export_gpsbabel test_export_gpsbabel.cpp)
  target_link_libraries(test_export_gpsbabel PRIVATE wns_export wns_test_support wns_warnings)
  target_compile_definitions(test_export_gpsbabel PRIVATE WNS_GPSBABEL="${GPSBABEL}")
  gtest_discover_tests(test_export_gpsbabel)
else()
  message(STATUS "tests/export: gpsbabel missing (deploy/install-deps.sh installs it), no independent reader check")
endif()

# The real pipeline: a simulated walk recorded and exported live and from
# the recording (in a network namespace, loopback only).
set(wns_root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
if(GPSBABEL)
  add_test(NAME system.export_recording
    COMMAND ${wns_root}/tests/system/run_in_netns.sh ${wns_root}/tests/system/export_recording.sh
            ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(system.export_recording PROPERTIES TIMEOUT 240)
endif()
