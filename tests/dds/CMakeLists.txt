# DDS partitions by shard, in one process over the loopback profile.
add_executable(test_dds_shards test_shards.cpp)
target_link_libraries(test_dds_shards PRIVATE wns_dds GTest::gtest GTest::gtest_main wns_warnings)
target_compile_definitions(test_dds_shards PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
gtest_discover_tests(test_dds_shards DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
