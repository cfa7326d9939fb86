# Security system tests (DDS Security over loopback, each in its own network
# namespace): a fresh PKI per test from deploy/security/make-pki.sh, the real
# services on the secured profiles, sec_probe as the outsider or the
# under-privileged insider.
add_executable(sec_probe sec_probe.cpp)
target_link_libraries(sec_probe PRIVATE wns_dds wns_sim wns_warnings)

foreach(name all_pairs_authenticate intruder_sees_nothing no_foreign_epochs dashboard_reads_poses_only
             no_plaintext_on_wire no_plaintext_in_shm)
  add_test(NAME security.${name}
    COMMAND ${CMAKE_SOURCE_DIR}/tests/system/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh
            ${CMAKE_BINARY_DIR}/bin)
  # Each test runs seven to ten participants' PKI-DH handshakes, and the
  # pipeline tests count the poses a late-matched dashboard gets: each takes
  # both processors of this 2-core machine, so that no other test's load
  # delays its handshakes.
  set_tests_properties(security.${name} PROPERTIES TIMEOUT 180 LABELS security PROCESSORS 2)
endforeach()
