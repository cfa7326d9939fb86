add_executable(wns-sim main.cpp compare.cpp plot.cpp)
target_link_libraries(wns-sim PRIVATE wns_sim wns_service nlohmann_json::nlohmann_json wns_warnings)
