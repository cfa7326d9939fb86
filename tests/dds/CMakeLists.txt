# DDS partitions by shard, in one process over the loopback profile.
add_executable(test_dds_shards test_shards.cpp)
target_link_libraries(test_dds_shards PRIVATE wns_dds GTest::gtest GTest::gtest_main wns_warnings)
target_compile_definitions(test_dds_shards PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
# Under AddressSanitizer (deploy/run-tests.sh WNS_SANITIZE=1), deleting a
# DataWriter trips ASan's new-delete-type-mismatch inside Debian's Fast DDS
# 2.9 (RTPSWriter's destructor frees an 88-byte object as 56 bytes); that one
# check is off for this test, every other stays on. No effect without ASan.
gtest_discover_tests(test_dds_shards DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 60 ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
