add_executable(test_nav
  test_chi2.cpp
  test_covariance_kernels.cpp
  test_filter.cpp
  test_gnss_only_filter.cpp
  test_gnss_only_noise.cpp
  test_gnss_only_phase.cpp
  test_gnss_only_update.cpp
  test_geodesy.cpp
  test_mechanization.cpp
  test_noise_scale.cpp
  test_point_solver.cpp
  test_range_model.cpp
  test_smoother.cpp)
target_link_libraries(test_nav PRIVATE wns_nav wns_test_support wns_warnings)
# The navigation core's internal kernels (covariance_kernels.hpp) are tested directly.
target_include_directories(test_nav PRIVATE ${CMAKE_SOURCE_DIR}/common/nav/src)
gtest_discover_tests(test_nav)
