# Track export (wns_export): GPX 1.1, KML 2.2, GeoJSON (RFC 7946), CSV and
# NMEA 0183 writers fed plain TrackPoint structs, and GPS time to UTC. No DDS
# and no MCAP here: services/wns-export reads recordings and live poses and
# hands the writers their tracks. GPS calendar arithmetic is common/gnss's.
add_library(wns_export STATIC
  src/track.cpp
  src/utc.cpp
  src/gpx.cpp
  src/kml.cpp
  src/geojson.cpp
  src/csv.cpp
  src/nmea.cpp
  src/formats.cpp)
target_include_directories(wns_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_export PRIVATE wns_gnss wns_warnings)
