# GNSS receiver data: RINEX and UBX decoders, broadcast ephemerides,
# atmosphere corrections and single-point positioning. Eigen and the
# navigation core only (no DDS, no logging).
add_library(wns_gnss
  src/gnss_time.cpp
  src/fields.cpp
  src/rinex_obs.cpp
  src/rinex_nav.cpp
  src/ephemeris.cpp
  src/corrections.cpp
  src/signals.cpp
  src/group_delay.cpp
  src/carrier_phase.cpp
  src/measurements.cpp
  src/iono_levelling.cpp
  src/spp_fde.cpp
  src/pos_writer.cpp
  src/sp3.cpp
  src/spp_run.cpp
  src/ubx.cpp
  src/lnav.cpp
  src/inav.cpp
  src/nav_bits.cpp
  src/broadcast_fields.cpp
  src/cnav.cpp
  src/fnav.cpp
  src/beidou_nav.cpp
  src/ubx_nav.cpp
  src/pos_reader.cpp
  src/iono_dual_frequency.cpp
  src/filter_epoch.cpp
  src/log_epochs.cpp
  src/gnss_filter_run.cpp
  src/android_raw.cpp
  src/reference_offset.cpp)
target_include_directories(wns_gnss PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_gnss PUBLIC wns_nav Eigen3::Eigen PRIVATE wns_warnings)
