# The fusion service's core: per-wearer filters, reorder window, modes. No DDS.
add_library(wns_fusion src/engine.cpp src/membership.cpp)
target_include_directories(wns_fusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_fusion PUBLIC wns_nav PRIVATE wns_warnings)
