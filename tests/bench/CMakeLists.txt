add_executable(bench_nav bench_nav.cpp)
target_link_libraries(bench_nav PRIVATE wns_sim wns_nav benchmark::benchmark wns_warnings)
target_compile_definitions(bench_nav PRIVATE WNS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
