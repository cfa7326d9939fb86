# DDS adapters: participants from XML profiles, topics, conversions between
# the IDL samples and the navigation core's structs, and the raw (undecoded)
# topic types the recorder and the player carry bytes with.
add_library(wns_dds src/participant.cpp src/convert.cpp src/raw_topics.cpp src/shards.cpp)
target_include_directories(wns_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_dds PUBLIC wns_idl wns_fusion wns_nav wns_service PRIVATE wns_warnings)
