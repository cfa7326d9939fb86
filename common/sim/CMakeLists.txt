# Scenario simulator: wns-scenario/1 parsing, data generation, Monte Carlo scoring, reports.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(wns_sim
  src/generator.cpp
  src/raw_imu.cpp
  src/report.cpp
  src/runner.cpp
  src/scenario.cpp
  src/wearers.cpp)
target_include_directories(wns_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_sim
  PUBLIC wns_nav wns_pdr
  PRIVATE nlohmann_json::nlohmann_json Boost::headers Threads::Threads wns_warnings)
