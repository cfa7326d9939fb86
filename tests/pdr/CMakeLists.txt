# Tests of the WNS front end: one executable per stage, plus the real-data
# acceptance figures (they read tests/data through WNS_DATA_DIR).
function(wns_pdr_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wns_pdr wns_pdr_io wns_test_support GTest::gtest_main wns_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

wns_pdr_test(test_pdr_filters test_low_pass.cpp test_tilt.cpp)
wns_pdr_test(test_pdr_validator test_sample_validator.cpp)
wns_pdr_test(test_pdr_detector test_step_detector.cpp test_step_features.cpp)
wns_pdr_test(test_pdr_step_length test_step_length.cpp)
wns_pdr_test(test_pdr_synthesis test_imu_synthesis.cpp)
wns_pdr_test(test_pdr_readers test_imu_readers.cpp)
wns_pdr_test(test_pdr_real_data test_real_data.cpp longmont_reference.cpp)
target_compile_definitions(test_pdr_real_data PRIVATE WNS_PDR_PLOT_DIR="${CMAKE_BINARY_DIR}/pdr-plots"
                                                   WNS_PDR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command: one JSON line on a real log, and a clear error on a bad line.
add_test(NAME wns_pdr_command_prints_one_json_line
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:wns-pdr> -DFORMAT=navigine
                 -DINPUT=${CMAKE_SOURCE_DIR}/tests/data/steps-navigine/NexusShort3.log
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_json_line.cmake)
add_test(NAME wns_pdr_command_names_the_bad_line
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:wns-pdr> -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_lines.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_lines.cmake)

if(WNS_BUILD_BENCHMARKS)
  add_executable(bench_pdr bench_pdr.cpp)
  target_link_libraries(bench_pdr PRIVATE wns_pdr benchmark::benchmark wns_warnings)
endif()
