# Real DDS in one process over the loopback profile: partitions by shard
# (test_dds_shards), taking in batches (test_dds_take) and the QoS profiles'
# reliable writer timings as Fast DDS reads them (test_dds_qos).
# Under AddressSanitizer (deploy/run-tests.sh WNS_SANITIZE=1), deleting a
# DataWriter trips ASan's new-delete-type-mismatch inside Debian's Fast DDS
# 2.9 (RTPSWriter's destructor frees an 88-byte object as 56 bytes); that one
# check is off for these tests, every other stays on. No effect without ASan.
foreach(name shards qos take)
  add_executable(test_dds_${name} test_${name}.cpp)
  target_link_libraries(test_dds_${name} PRIVATE wns_dds GTest::gtest GTest::gtest_main wns_warnings)
  target_compile_definitions(test_dds_${name} PRIVATE
    WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
    WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
  gtest_discover_tests(test_dds_${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 60 ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endforeach()
