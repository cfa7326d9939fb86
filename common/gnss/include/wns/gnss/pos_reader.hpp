// Reads RTKLIB .pos solutions (GPST date and time, latitude and longitude in
// degrees, ellipsoidal height, Q, ns) as references; interpolates them in time.
#pragma once

#include "wns/gnss/diagnostics.hpp"
#include "wns/gnss/gnss_time.hpp"

#include <wns/nav/geodesy.hpp>

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace wns::gnss {

struct PosEpoch {
  GpsTime time;
  wns::nav::Geodetic position;
  int quality = 0;  ///< RTKLIB Q: 1 fixed, 2 float, 5 single
  int satellites = 0;
};

struct PosFile {
  std::vector<PosEpoch> epochs;
  std::vector<ParseError> errors;
};

PosFile parse_pos(std::istream& in, const std::string& file_name);
PosFile read_pos(const std::string& path);

/// The epochs of one quality, in time order.
std::vector<PosEpoch> epochs_with_quality(const PosFile& f, int quality);

/// Position at t by linear interpolation between two epochs at most max_gap_s
/// apart that bracket t; nullopt otherwise.
std::optional<wns::nav::Geodetic> interpolate_pos(const std::vector<PosEpoch>& epochs, const GpsTime& t,
                                                  double max_gap_s = 0.5);

/// Horizontal error statistics of a track against a reference (only at times
/// the reference covers): RMS, median and max of the horizontal distance.
struct TrackErrorStats {
  int epochs = 0;
  double horizontal_rms_m = 0.0;
  double horizontal_median_m = 0.0;
  double horizontal_max_m = 0.0;
};
TrackErrorStats horizontal_errors(const std::vector<GpsTime>& times, const std::vector<wns::nav::Geodetic>& track,
                                  const std::vector<PosEpoch>& reference, double max_gap_s = 0.5);

/// Horizontal distance between two positions in the local frame of b, m.
double horizontal_distance_m(const wns::nav::Geodetic& a, const wns::nav::Geodetic& b);

}  // namespace wns::gnss
