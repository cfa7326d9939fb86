add_executable(test_dds test_participant.cpp)
target_link_libraries(test_dds PRIVATE wns_dds wns_test_support wns_warnings)
target_compile_definitions(test_dds PRIVATE WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
gtest_discover_tests(test_dds)
