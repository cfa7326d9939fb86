add_executable(wns-sim main.cpp plot.cpp)
target_link_libraries(wns-sim PRIVATE wns_sim wns_warnings)
