add_executable(wns-info main.cpp summary.cpp)
target_link_libraries(wns-info PRIVATE wns_mcap wns_service wns_warnings)
