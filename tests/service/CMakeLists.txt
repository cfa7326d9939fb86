# Tests of the services' shared layer: systemd notifications over a real
# unix datagram socket bound by the test, and the pacer's tick.
add_executable(test_service test_cli.cpp test_notify.cpp test_pacer.cpp)
target_link_libraries(test_service PRIVATE wns_service GTest::gtest GTest::gtest_main wns_warnings)
gtest_discover_tests(test_service DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
