# Command-line front ends of the WNS step pipeline.
add_executable(wns-pdr wns_pdr_main.cpp run_front_end.cpp)
target_link_libraries(wns-pdr PRIVATE wns_pdr wns_pdr_io wns_service wns_warnings)

add_executable(wns-pdr-train wns_pdr_train_main.cpp run_front_end.cpp)
target_link_libraries(wns-pdr-train PRIVATE wns_pdr wns_pdr_io wns_service nlohmann_json::nlohmann_json wns_warnings)
