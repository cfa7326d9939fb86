#include "pose_convert.hpp"

namespace wns::exporter {

exports::TrackPoint to_track_point(const msg::NavPose& p) {
  exports::TrackPoint t;
  t.gps_week = p.gps_week();
  t.tow_s = p.t_s();
  t.step_index = p.step_index();
  t.latitude_deg = p.latitude_deg();
  t.longitude_deg = p.longitude_deg();
  t.height_m = p.height_m();
  t.north_m = p.moved_north_m();
  t.east_m = p.moved_east_m();
  t.velocity_north_mps = p.velocity_north_mps();
  t.velocity_east_mps = p.velocity_east_mps();
  t.heading_rad = p.heading_rad();
  t.step_length_m = p.step_length_m();
  // position_covariance_m2 is the north-east 2x2, row major; the two
  // off-diagonal entries are equal in a symmetric P, their mean is kept.
  t.cov_nn_m2 = p.position_covariance_m2()[0];
  t.cov_ne_m2 = 0.5 * (p.position_covariance_m2()[1] + p.position_covariance_m2()[2]);
  t.cov_ee_m2 = p.position_covariance_m2()[3];
  t.heading_sigma_rad = p.heading_sigma_rad();
  t.satellites_used = p.satellites_used();
  t.satellites_rejected = p.satellites_rejected();
  switch (p.mode()) {
    case msg::NAV_TIGHTLY_COUPLED: t.mode = exports::Mode::kTightlyCoupled; break;
    case msg::NAV_DEAD_RECKONING: t.mode = exports::Mode::kDeadReckoning; break;
    default: t.mode = exports::Mode::kInitializing; break;
  }
  return t;
}

}  // namespace wns::exporter
