add_executable(bench_nav bench_nav.cpp)
target_link_libraries(bench_nav PRIVATE wns_sim wns_nav benchmark::benchmark wns_warnings)
target_compile_definitions(bench_nav PRIVATE WNS_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/deploy/scenarios")

add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE wns_dds wns_sim wns_warnings)
target_compile_definitions(bench_pipeline PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")

add_executable(bench_record_publisher bench_record_publisher.cpp)
target_link_libraries(bench_record_publisher PRIVATE wns_dds wns_warnings)
target_compile_definitions(bench_record_publisher PRIVATE
  WNS_QOS_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/wns-qos.xml"
  WNS_LOOPBACK_FILE="${CMAKE_SOURCE_DIR}/deploy/dds/loopback.xml")

# The smoother's cost: a 500-step walk with and without it, and a long walk spilled to a file (JSON lines).
add_executable(bench_smoother bench_smoother.cpp)
target_link_libraries(bench_smoother PRIVATE wns_sim wns_nav wns_warnings)
target_compile_definitions(bench_smoother PRIVATE WNS_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/deploy/scenarios")
