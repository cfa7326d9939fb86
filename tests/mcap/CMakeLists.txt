# MCAP library tests, the independent reader check (npm's @mcap/core and
# @foxglove/omgidl-serialization) and the record/replay system tests. The
# reader's fuzz target is in tests/fuzz; mcap_seed_files writes its seeds.
include(GoogleTest)
add_executable(test_mcap test_mcap_round_trip.cpp test_mcap_bad_files.cpp test_mcap_recover.cpp
  test_mcap_write_errors.cpp)
target_link_libraries(test_mcap PRIVATE wns_mcap wns_test_support wns_warnings)
gtest_discover_tests(test_mcap)
add_executable(mcap_seed_files seed_files.cpp)
target_link_libraries(mcap_seed_files PRIVATE wns_mcap wns_warnings)

set(wns_root ${CMAKE_CURRENT_SOURCE_DIR}/../..)

# Sample files for the independent reader, which node reads (installed into the build tree by the test).
add_executable(sample_navpose_files sample_navpose_files.cpp)
target_link_libraries(sample_navpose_files PRIVATE wns_record_files wns_idl wns_warnings)
# The recorder's file side on a full disk.
add_executable(test_record_files test_record_files.cpp test_take_queue.cpp)
target_link_libraries(test_record_files PRIVATE wns_record_files wns_mcap wns_test_support wns_warnings)
gtest_discover_tests(test_record_files)
# The recorder's readers and drain thread over real DDS (loopback profile); the
# ASan option as in tests/dds (a Fast DDS 2.9 deletion mismatch).
add_executable(test_record_drain test_reader_drain.cpp)
target_link_libraries(test_record_drain PRIVATE wns_record_files wns_dds wns_idl GTest::gtest GTest::gtest_main
                      wns_warnings)
target_compile_definitions(test_record_drain PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
gtest_discover_tests(test_record_drain DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 90 ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
find_program(NODE node)
find_program(NPM npm)
if(NODE AND NPM)
  add_test(NAME mcap.independent_reader
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node/run_check.sh ${CMAKE_BINARY_DIR}/mcap-node ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(mcap.independent_reader PROPERTIES TIMEOUT 300 LABELS "network")
else()
  message(STATUS "tests/mcap: node or npm missing, no independent reader check")
endif()

# Multi-process tests: record, replay, record again; offline against live (run_in_netns.sh: loopback only).
foreach(name record_replay record_replay_recover)
  add_test(NAME system.${name}
    COMMAND ${wns_root}/tests/system/run_in_netns.sh ${wns_root}/tests/system/${name}.sh
            ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(system.${name} PROPERTIES TIMEOUT 240)
endforeach()
# Its replay timing check (p99 within 20 ms of the recording; 2.5 ms measured alone) needs the machine to itself:
# beside another multi-process test on 2 cores a fresh-clone run measured 20.5 ms.
set_tests_properties(system.record_replay PROPERTIES RUN_SERIAL TRUE)
