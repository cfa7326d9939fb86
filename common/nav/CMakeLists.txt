# The navigation core: Eigen and GeographicLib only (no DDS, no logging).
add_library(wns_nav
  src/chi2.cpp
  src/filter.cpp
  src/filter_clock_jump.cpp
  src/filter_phase.cpp
  src/gnss_only_filter.cpp
  src/gnss_only_phase.cpp
  src/gnss_only_update.cpp
  src/geodesy.cpp
  src/covariance_kernels.cpp
  src/measurement_model.cpp
  src/phase_gate.cpp
  src/mechanization.cpp
  src/noise_scale.cpp
  src/range_model.cpp
  src/smoother.cpp
  src/smoother_file.cpp
  src/point_solver.cpp
  src/spp.cpp)
target_include_directories(wns_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_nav PUBLIC Eigen3::Eigen PRIVATE GeographicLib::GeographicLib wns_warnings)
