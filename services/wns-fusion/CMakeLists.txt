# wns-fusion. Its options (the config keys and the engine options they give)
# are a library: wns-replay --offline reads the same keys the same way.
add_library(wns_fusion_options STATIC options.cpp)
target_include_directories(wns_fusion_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_fusion_options PUBLIC wns_fusion wns_service PRIVATE wns_sim wns_warnings)

add_executable(wns-fusion main.cpp)
target_link_libraries(wns-fusion PRIVATE wns_fusion_options wns_dds wns_fusion wns_sim wns_service wns_warnings)
