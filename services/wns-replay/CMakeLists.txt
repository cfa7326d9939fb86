# wns-replay: a recording back onto DDS at its original pace, or offline
# through the fusion engine. The fusion options are wns-fusion's own
# (options.cpp compiled here too, so both read the same keys the same way).
set(fusion_dir ${CMAKE_CURRENT_SOURCE_DIR}/../wns-fusion)
add_executable(wns-replay main.cpp recording.cpp player.cpp offline.cpp ${fusion_dir}/options.cpp)
target_include_directories(wns-replay PRIVATE ${fusion_dir})
target_link_libraries(wns-replay PRIVATE wns_record_shared wns_mcap wns_dds wns_fusion wns_sim wns_service wns_warnings)
