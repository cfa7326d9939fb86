# Multi-process tests: the real services over loopback DDS, each in its own
# network namespace, each bounded in time.
add_executable(inject_bad inject_bad.cpp)
target_link_libraries(inject_bad PRIVATE wns_dds wns_sim wns_warnings)
target_compile_definitions(inject_bad PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")

add_executable(serve_bytes serve_bytes.cpp)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
target_link_libraries(serve_bytes PRIVATE Boost::headers Boost::system wns_warnings)

add_executable(send_imu send_imu.cpp)
target_link_libraries(send_imu PRIVATE wns_io wns_pdr wns_warnings)

foreach(name one_wearer_paper_b twenty_wearers late_joiner gnss_restart bad_samples udp_wearable ubx_tcp_receiver
    fault_fusion_restart fault_gateway_paused fault_recorder_disk_full fault_sensor_restart fault_bad_config
    scale_out profiles_env)
  add_test(NAME system.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh
            ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(system.${name} PROPERTIES TIMEOUT 180)
endforeach()

# The Longmont walk's real UBX log and IMU through the daemons against wns-fuse
# (about 45 s at --rate 4).
add_test(NAME system.real_walk_longmont
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/real_walk_longmont.sh
          ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(system.real_walk_longmont PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE)
