# wns-replay: a recording back onto DDS at its original pace, or offline
# through the fusion engine with wns-fusion's own options.
add_executable(wns-replay main.cpp recording.cpp player.cpp offline.cpp pose_sink.cpp)
target_link_libraries(wns-replay PRIVATE wns_fusion_options wns_mcap wns_dds wns_fusion wns_sim wns_service wns_warnings)
