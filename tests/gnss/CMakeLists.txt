# Decoders (known answers from the real files, corrupted and truncated
# input) and acceptance figures on the real data in tests/data.
add_executable(test_gnss_decoders
  test_fields.cpp
  test_gnss_time.cpp
  test_rinex_obs.cpp
  test_rinex_nav.cpp
  test_pos_writer.cpp
  test_ubx.cpp
  test_lnav.cpp
  test_android_raw.cpp
  test_carrier_phase.cpp
  test_inav.cpp
  test_nav_messages.cpp
  test_signals.cpp)
target_link_libraries(test_gnss_decoders PRIVATE wns_gnss wns_test_support wns_warnings)
# Small excerpts of independent tools' output (data, not code) the decoders are compared with.
target_compile_definitions(test_gnss_decoders PRIVATE WNS_GNSS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_gnss_decoders TEST_PREFIX gnss. PROPERTIES TIMEOUT 30)

add_executable(test_gnss_models
  test_ephemeris.cpp
  test_corrections.cpp
  test_spp_fde.cpp)
target_link_libraries(test_gnss_models PRIVATE wns_gnss wns_test_support wns_warnings)
gtest_discover_tests(test_gnss_models TEST_PREFIX gnss. PROPERTIES TIMEOUT 60)

add_executable(test_gnss_acceptance test_acceptance.cpp test_phase_acceptance.cpp test_reference_offset.cpp)
target_link_libraries(test_gnss_acceptance PRIVATE wns_gnss wns_test_support wns_warnings)
gtest_discover_tests(test_gnss_acceptance TEST_PREFIX gnss. PROPERTIES TIMEOUT 120)

# The whole WNS/GPS filter on the Longmont walk (services/wns-fuse).
# With wns-fusion's options to check that the daemon, configured for a real
# walk, runs wns-fuse's filter and start.
add_executable(test_gnss_fuse test_fuse_longmont.cpp)
target_link_libraries(test_gnss_fuse PRIVATE wns_fuse_core wns_fusion_options wns_fusion wns_sim wns_service
                                             wns_test_support wns_warnings)
gtest_discover_tests(test_gnss_fuse TEST_PREFIX gnss. PROPERTIES TIMEOUT 120)

# The GNSS gateway's UBX input with the carrier phase (services/wns-gnss-gateway).
add_executable(test_gnss_gateway_phase test_gateway_phase.cpp)
target_link_libraries(test_gnss_gateway_phase PRIVATE wns_gnss_gateway_inputs wns_test_support wns_warnings)
gtest_discover_tests(test_gnss_gateway_phase TEST_PREFIX gnss. PROPERTIES TIMEOUT 120)
