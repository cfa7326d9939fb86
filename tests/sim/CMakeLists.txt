find_package(nlohmann_json REQUIRED)
add_executable(test_sim
  test_generator.cpp
  test_monte_carlo.cpp
  test_phase.cpp
  test_scenario.cpp
  test_smoothing.cpp)
target_link_libraries(test_sim PRIVATE wns_sim nlohmann_json::nlohmann_json wns_test_support wns_warnings)
# The Monte Carlo tests run two threads: ctest counts them as two processors.
gtest_discover_tests(test_sim PROPERTIES TIMEOUT 300 PROCESSORS 2)
