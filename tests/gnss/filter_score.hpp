// The published covariance of a GNSS-only filter run against a truth: horizontal RMS, the fraction of epochs
// inside the 95% ellipse of the NE covariance and the mean 2-D NEES (the acceptance figures of the issue
// "real receivers used fully").
#pragma once

#include <wns/gnss/gnss_filter_run.hpp>
#include <wns/nav/geodesy.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace wns::gnss::test {

struct Score {
  int epochs = 0;
  double rms_m = 0.0;
  double median_m = 0.0;   ///< horizontal
  double inside_95 = 0.0;  ///< fraction of epochs inside the 95% ellipse of the NE covariance
  double nees = 0.0;       ///< mean 2-D NEES
};

using TruthAt = std::function<std::optional<Eigen::Vector3d>(const GpsTime&)>;

inline TruthAt fixed(const Eigen::Vector3d& r) {
  return [r](const GpsTime&) { return std::optional<Eigen::Vector3d>(r); };
}

inline Score score(const GnssFilterSummary& f, const TruthAt& truth) {
  Score s;
  std::vector<double> errors;
  for (const GnssFilterSolution& e : f.solutions) {
    const std::optional<Eigen::Vector3d> t = truth(e.time);
    if (!t) continue;
    const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(wns::nav::geodetic_from_ecef(*t));
    const Eigen::Vector2d d = (ned * (e.r_ecef_m - *t)).head<2>();
    const double q = d.dot(e.covariance_ned_m2.topLeftCorner<2, 2>().ldlt().solve(d));
    ++s.epochs;
    s.rms_m += d.squaredNorm();
    s.nees += q;
    s.inside_95 += q <= 5.991;
    errors.push_back(d.norm());
  }
  if (s.epochs == 0) return s;
  s.rms_m = std::sqrt(s.rms_m / s.epochs);
  s.nees /= s.epochs;
  s.inside_95 /= s.epochs;
  std::nth_element(errors.begin(), errors.begin() + s.epochs / 2, errors.end());
  s.median_m = errors[static_cast<std::size_t>(s.epochs / 2)];
  return s;
}

}  // namespace wns::gnss::test
