#include "wns/gnss/pos_reader.hpp"

#include "open_file.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wns::gnss {

PosFile parse_pos(std::istream& in, const std::string& file_name) {
  PosFile out;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '%') continue;
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double s = 0.0, lat = 0.0, lon = 0.0, hgt = 0.0, q = 0.0, ns = 0.0;
    char c1 = 0, c2 = 0, c3 = 0, c4 = 0;
    std::istringstream ls(line);
    ls >> y >> c1 >> mo >> c2 >> d >> h >> c3 >> mi >> c4 >> s >> lat >> lon >> hgt >> q >> ns;
    const CalendarTime time{y, mo, d, h, mi, s};
    // Q and ns are small counts written as reals; anything else is damage.
    if (!ls || c1 != '/' || c2 != '/' || c3 != ':' || c4 != ':' || lat < -90.0 || lat > 90.0 ||
        !is_valid_calendar(time) || !(q >= 0.0 && q <= 255.0) || !(ns >= 0.0 && ns <= 65535.0)) {
      out.errors.push_back(ParseError{file_name, n, "not a .pos record (GPST lat lon height Q ns ...); line skipped"});
      continue;
    }
    PosEpoch e;
    e.time = gps_time_from_calendar(time);
    e.position = wns::nav::Geodetic{lat * wns::nav::kDegToRad, lon * wns::nav::kDegToRad, hgt};
    e.quality = static_cast<int>(q);
    e.satellites = static_cast<int>(ns);
    out.epochs.push_back(e);
  }
  return out;
}

PosFile read_pos(const std::string& path) {
  return parse_opened_file<PosFile>(path, [&path](std::istream& in) { return parse_pos(in, path); });
}

std::vector<PosEpoch> epochs_with_quality(const PosFile& f, int quality) {
  std::vector<PosEpoch> out;
  for (const PosEpoch& e : f.epochs)
    if (e.quality == quality) out.push_back(e);
  // A file is written in time order, but interpolate_pos's search needs it whatever the file holds.
  std::stable_sort(out.begin(), out.end(),
                   [](const PosEpoch& a, const PosEpoch& b) { return seconds_between(a.time, b.time) < 0.0; });
  return out;
}

std::optional<wns::nav::Geodetic> interpolate_pos(const std::vector<PosEpoch>& epochs, const GpsTime& t,
                                                  double max_gap_s) {
  const auto after = std::lower_bound(epochs.begin(), epochs.end(), t, [](const PosEpoch& e, const GpsTime& x) {
    return seconds_between(e.time, x) < 0.0;
  });
  if (after == epochs.end()) return std::nullopt;
  if (std::abs(seconds_between(after->time, t)) < 1e-6) return after->position;
  if (after == epochs.begin()) return std::nullopt;
  const PosEpoch& a = *(after - 1);
  const PosEpoch& b = *after;
  const double span_s = seconds_between(b.time, a.time);
  if (span_s > max_gap_s || span_s <= 0.0) return std::nullopt;
  const double w = seconds_between(t, a.time) / span_s;
  return wns::nav::Geodetic{a.position.lat_rad + w * (b.position.lat_rad - a.position.lat_rad),
                            a.position.lon_rad + w * (b.position.lon_rad - a.position.lon_rad),
                            a.position.height_m + w * (b.position.height_m - a.position.height_m)};
}

double horizontal_distance_m(const wns::nav::Geodetic& a, const wns::nav::Geodetic& b) {
  const double dn = (a.lat_rad - b.lat_rad) * (wns::nav::meridian_radius_m(b.lat_rad) + b.height_m);
  const double de = (a.lon_rad - b.lon_rad) * (wns::nav::prime_vertical_radius_m(b.lat_rad) + b.height_m) *
                    std::cos(b.lat_rad);
  return std::hypot(dn, de);
}

TrackErrorStats horizontal_errors(const std::vector<GpsTime>& times, const std::vector<wns::nav::Geodetic>& track,
                                  const std::vector<PosEpoch>& reference, double max_gap_s) {
  TrackErrorStats st;
  std::vector<double> err;
  for (std::size_t i = 0; i < times.size() && i < track.size(); ++i) {
    const auto ref = interpolate_pos(reference, times[i], max_gap_s);
    if (!ref) continue;
    err.push_back(horizontal_distance_m(track[i], *ref));
  }
  st.epochs = static_cast<int>(err.size());
  if (err.empty()) return st;
  double sq = 0.0;
  for (double e : err) sq += e * e;
  st.horizontal_rms_m = std::sqrt(sq / static_cast<double>(err.size()));
  std::sort(err.begin(), err.end());
  st.horizontal_median_m = err[err.size() / 2];
  st.horizontal_max_m = err.back();
  return st;
}

}  // namespace wns::gnss
