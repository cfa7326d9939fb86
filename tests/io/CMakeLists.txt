# Tests of the sensor gateway's input transports. Network tests use
# 127.0.0.1 with ephemeral ports only; the serial test uses a pseudo-terminal
# pair; replay pacing runs on a fake clock. Every test is bounded by
# io_context::run_for deadlines.
function(wns_io_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wns_io wns_test_support GTest::gtest_main wns_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endfunction()

wns_io_test(test_io_frames test_frame_decoder.cpp test_frame_damage.cpp)
target_link_libraries(test_io_frames PRIVATE wns_io_proto)
wns_io_test(test_io_text test_csv_line_decoder.cpp test_options.cpp)
wns_io_test(test_io_network test_udp_source.cpp test_tcp_source.cpp)
wns_io_test(test_io_serial test_serial_source.cpp)
target_link_libraries(test_io_serial PRIVATE util)
wns_io_test(test_io_replay test_csv_replay_source.cpp)
