add_executable(test_dds test_participant.cpp)
target_link_libraries(test_dds PRIVATE wns_dds wns_test_support wns_warnings)
target_compile_definitions(test_dds PRIVATE WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")
# Fast DDS 2.9's own statistics reader is deleted through a base of another
# size (new-delete-type-mismatch inside libfastrtps, at participant deletion);
# the sanitizer build reports everything else.
gtest_discover_tests(test_dds PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
