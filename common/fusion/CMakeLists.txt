# The fusion service's core: per-wearer filters, reorder window, modes, the start
# estimated from a walk and the handheld tuning (shared with wns-fuse). No DDS.
add_library(wns_fusion src/engine.cpp src/membership.cpp src/walk_start.cpp src/handheld.cpp src/pose_json.cpp src/smoothing.cpp)
target_include_directories(wns_fusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_fusion PUBLIC wns_nav PRIVATE wns_warnings)
