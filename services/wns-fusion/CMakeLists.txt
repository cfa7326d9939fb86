add_executable(wns-fusion main.cpp options.cpp)
target_link_libraries(wns-fusion PRIVATE wns_dds wns_fusion wns_sim wns_service wns_warnings)
