# WNS front end: raw IMU samples to step events. Eigen only.
add_library(wns_pdr
  src/front_end.cpp
  src/imu_synthesis.cpp
  src/neural_step_length.cpp
  src/sample_validator.cpp
  src/step_detector.cpp
  src/step_length_training.cpp
  src/tilt.cpp)
target_include_directories(wns_pdr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_pdr PUBLIC wns_nav Eigen3::Eigen PRIVATE wns_warnings)

# File formats and weights files (nlohmann-json); kept out of the core.
add_library(wns_pdr_io
  src/io/imu_readers.cpp
  src/io/network_json.cpp)
target_include_directories(wns_pdr_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Unix time to GPS time through common/gnss gnss_time (its leap second table).
target_link_libraries(wns_pdr_io PUBLIC wns_pdr PRIVATE wns_gnss nlohmann_json::nlohmann_json wns_warnings)
