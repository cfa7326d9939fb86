// Time-differenced carrier phase in the WNS/GPS filter.
//
// (P1) measurement_model.hpp: one satellite's change of range from the epoch
// before, the receiver then at the clone c of the moved distance, to now, at
// D + V dt; the ambiguity is gone, and so is the receiver clock's change,
// which (P3) eliminates.
// (P2) Its noise, per row as the GNSS-only filter's (gnss_only_phase.cpp (T2)),
//   sigma_i^2 = 2 f_i^2 (a^2 + b^2 / sin^2 el) + (s dt)^2,
// and, common to the rows, the antenna's motion between the two epochs that
// the step model leaves out (FilterOptions::phase_motion_*_sigma_m):
//   R = diag(sigma_i^2) + L Sigma L^T,  L the rows' lines of sight in NED,
//   Sigma = diag(s_h^2, s_h^2, s_v^2).
// (P3) The receiver clock's change is the same in every row and is not taken
// from the clock states (a receiver may step its clock): the rows are gated
// together with it eliminated (phase_gate.hpp, chi2_m-1(1 - alpha)), the worst
// excluded while 3 remain, then differenced against the kept row of smallest
// variance: H_d = D H, z_d = D z, R_d = D R D^T, D = [-1 | I].
// (P4) The update of every state, the clone's two included, by the
// differenced rows with their full covariance (Joseph form).
//
// The clone is two augmented states (kCloneNorthKey, kCloneEastKey) holding
// D + V lever at the last epoch (the point its pseudoranges were taken at).
// They are created at the first epoch that brings phase differences, equal to
// that point; after that each epoch is marked, and the next step sets the
// clone to it before its propagation, a reset that the step's smoother record
// carries (smoother.hpp, AugmentedReset), so that the record describes the
// transition exactly. An epoch whose previous epoch was taken at the same
// node (no step in between: walking slowly, or standing) needs no clone: both
// points are functions of the state now, D + V lever and D + V lever_before,
// and the row's clone part goes onto the WNS states through clone_rows().
#include "covariance_kernels.hpp"
#include "phase_gate.hpp"
#include "wns/nav/filter.hpp"
#include "wns/nav/measurement_model.hpp"

#include <algorithm>
#include <cmath>

namespace wns::nav {

namespace {

constexpr double kSameEpoch_s = 1.0e-3;

int index_of(const std::vector<int>& keys, int key) {
  const auto it = std::find(keys.begin(), keys.end(), key);
  return it == keys.end() ? -1 : static_cast<int>(it - keys.begin());
}

}  // namespace

Eigen::Matrix<double, 2, kStateSize> WnsGpsFilter::clone_rows(double lever_s) {
  Eigen::Matrix<double, 2, kStateSize> s = Eigen::Matrix<double, 2, kStateSize>::Zero();
  s(0, kDn) = 1.0;
  s(1, kDe) = 1.0;
  s(0, kVn) = lever_s;
  s(1, kVe) = lever_s;
  return s;
}

std::vector<AugmentedReset> WnsGpsFilter::reset_clone() {
  const int cn = index_of(mp_key_, kCloneNorthKey);
  const int ce = index_of(mp_key_, kCloneEastKey);
  if (cn < 0 || ce < 0 || std::isnan(pending_clone_t_s_)) return {};
  const Eigen::Matrix<double, 2, kStateSize> s = clone_rows(pending_clone_lever_s_);
  // c <- S x: the clone's estimate, and its rows of the covariance from the WNS states'.
  const Vec2 c = moved_at(pending_clone_lever_s_);
  mp_m_(cn) = c.x();
  mp_m_(ce) = c.y();
  const Eigen::MatrixXd s_bm = s * p_bm_;  // 2 x K
  const Eigen::Matrix2d s_p_s = s * p_ * s.transpose();
  const Eigen::Matrix<double, kStateSize, 2> p_s = p_ * s.transpose();
  p_mm_.row(cn) = s_bm.row(0);
  p_mm_.row(ce) = s_bm.row(1);
  p_mm_.col(cn) = s_bm.row(0).transpose();
  p_mm_.col(ce) = s_bm.row(1).transpose();
  p_mm_(cn, cn) = s_p_s(0, 0);
  p_mm_(cn, ce) = s_p_s(0, 1);
  p_mm_(ce, cn) = s_p_s(1, 0);
  p_mm_(ce, ce) = s_p_s(1, 1);
  p_bm_.col(cn) = p_s.col(0);
  p_bm_.col(ce) = p_s.col(1);
  clone_t_s_ = pending_clone_t_s_;
  pending_clone_t_s_ = std::numeric_limits<double>::quiet_NaN();
  return {AugmentedReset{cn, s.row(0)}, AugmentedReset{ce, s.row(1)}};
}

void WnsGpsFilter::apply_phase_differences(const GnssEpoch& epoch, double dt_move_s, double dt_clock_s,
                                           UpdateReport& report) {
  const std::vector<PhaseDifference>& given = epoch.phase.satellites;
  if (!options_.use_phase_differences) return;
  const int cn = index_of(mp_key_, kCloneNorthKey);
  const int ce = index_of(mp_key_, kCloneEastKey);
  if (cn < 0 && given.empty()) return;  // no phase yet: no clone
  const auto m = static_cast<Eigen::Index>(given.size());
  const bool against_clone = cn >= 0 && std::abs(epoch.phase.t_before_s - clone_t_s_) <= kSameEpoch_s;
  const bool same_node = std::abs(epoch.phase.t_before_s - pending_clone_t_s_) <= kSameEpoch_s;
  if ((against_clone || same_node) && m >= 3) {
    const EpochPoint point = epoch_point(frame_, nominal_, dt_move_s, dt_clock_s);
    const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(frame_.geodetic_from_moved(point.d_ne_m));
    const Eigen::Matrix<double, 2, kStateSize> s_before = clone_rows(pending_clone_lever_s_);
    const ClonePoint clone =
        clone_point(frame_, against_clone ? Vec2(mp_m_(cn), mp_m_(ce)) : moved_at(pending_clone_lever_s_));
    const Eigen::Index n = kStateSize + mp_m_.size();
    Eigen::MatrixXd hf = Eigen::MatrixXd::Zero(m, n);
    Eigen::VectorXd z(m);
    Eigen::MatrixXd los_ned(m, 3);
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(m, m);
    const double dt_s = epoch.t_s - epoch.phase.t_before_s;
    for (Eigen::Index i = 0; i < m; ++i) {
      const PhaseDifference& d = given[static_cast<std::size_t>(i)];
      const PhaseDifferenceRow row = phase_difference_measurement(point, clone, d);
      hf.block<1, kStateSize>(i, 0) = row.h;
      if (against_clone) {
        hf(i, kStateSize + cn) = row.h_clone(0);
        hf(i, kStateSize + ce) = row.h_clone(1);
      } else {
        hf.block<1, kStateSize>(i, 0) += row.h_clone * s_before;
      }
      z(i) = row.predicted - d.delta_m;  // as (29): predicted minus measured
      // (P2), the row's own part.
      r(i, i) = phase_difference_variance(d, dt_s, options_.phase_sigma_a_m, options_.phase_sigma_b_m,
                                          options_.phase_delay_rate_sigma_mps);
      los_ned.row(i) = (ned * row.los_sat_to_user_ecef).transpose();
    }
    // (P2) the motion the step model leaves out, common to the rows.
    const Eigen::Vector3d sigma2(std::pow(options_.phase_motion_horizontal_sigma_m, 2),
                                 std::pow(options_.phase_motion_horizontal_sigma_m, 2),
                                 std::pow(options_.phase_motion_vertical_sigma_m, 2));
    r.noalias() += los_ned * sigma2.asDiagonal() * los_ned.transpose();
    gate_and_update_phase(hf, z, r, report);
  } else {
    report.phase_skipped += static_cast<int>(m);
  }
  // The epoch cloned: now when the clone is new, else at the next step.
  pending_clone_t_s_ = epoch.t_s;
  pending_clone_lever_s_ = dt_move_s;
  if (cn >= 0) return;
  augmented_index(kCloneNorthKey, 0.0);
  augmented_index(kCloneEastKey, 0.0);
  reset_clone();
}

void WnsGpsFilter::gate_and_update_phase(const Eigen::MatrixXd& hf, const Eigen::VectorXd& z, const Eigen::MatrixXd& r,
                                         UpdateReport& report) {
  const auto m = static_cast<int>(z.size());
  // (P3) gated together, the clock's change eliminated; then differenced against one row.
  Eigen::MatrixXd p = full_covariance();
  const Eigen::MatrixXd pht = covariance_times_transpose(p, hf);
  Eigen::MatrixXd s = hf.lazyProduct(pht);
  s += r;
  const std::vector<int> keep = consistent_rows(s, z, options_.gate_alpha);
  if (keep.empty()) {
    report.phase_rejected += m;
    return;
  }
  // P (D H)^T, D z and D S D^T (D = [-1 | I] over the kept rows) from the undifferenced ones.
  const DifferencedRows d = difference_rows(s, z, r.diagonal(), keep);
  Eigen::MatrixXd pht_d = differenced_columns(pht, d);
  double nis = 0.0;
  // (P4)
  if (!dense_update(p, pht_d, d.s, d.nu, nis)) {
    report.phase_rejected += m;
    return;
  }
  report.phase_used += static_cast<int>(keep.size());
  report.phase_rejected += m - static_cast<int>(keep.size());
}

}  // namespace wns::nav
