# What the gateways share: the simulated wearers and their pacing.
add_library(wns_gateway STATIC sim_source.cpp)
target_include_directories(wns_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_gateway PUBLIC wns_sim wns_service wns_dds PRIVATE wns_warnings)
