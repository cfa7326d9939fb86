// A receiver clock step in the WNS/GPS filter.
//
// (C1) A receiver that resets its clock by a millisecond (300 km), or a first
// epoch whose clock lies beyond the clock state's prior, moves every
// pseudorange by one common offset J, and each one's gate (the per-satellite
// chi-square test of apply_epoch) then rejects it. Rejecting every epoch from
// then on would leave the walk to dead reckoning for good. When more than half
// of at least two pseudoranges are outside their gates, their median offset
// from the prediction is taken as J:
//   J = median_i (rho_i - h_i(x) - augmented terms_i) = -median_i z_i,
// as the GNSS-only filter does (common_clock_step(), clock_step.hpp).
// (C2) J goes into the clock bias and J^2 onto its variance, so that the gates
// then test each pseudorange against the moved clock and this epoch's update
// finds the bias. A second offset at the very next epoch is not a second step
// but an error of the clock's rate beyond the drift's prior, J over the
// interval dt between the two: then (J / dt)^2 goes onto the drift's variance
// too, and the next epoch finds the rate:
//   c_b <- c_b + J,  P_cb,cb <- P_cb,cb + J^2  [,  P_cd,cd <- P_cd,cd + (J / dt)^2].
// With a smoother store the step is a node of its own: an identity transition
// whose noise is (C2)'s, so the backward pass does not carry
// the clock's value after the step back before it.
#include "clock_step.hpp"
#include "wns/nav/filter.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wns::nav {

void WnsGpsFilter::absorb_clock_jump(double t_s, std::vector<PseudorangeRow>& rows, EpochPoint& point,
                                     UpdateReport& report) {
  if (!options_.absorb_clock_jumps) return;
  std::vector<double> offsets;
  std::vector<double> variances;
  for (const PseudorangeRow& row : rows) {
    double s_prior = 0.0;
    offsets.push_back(-prior_innovation(row.pr, row.sat->pseudorange_m, row.ar, s_prior));
    variances.push_back(s_prior + row.variance_m2);
  }
  const std::optional<double> step = common_clock_step(offsets, variances, pseudorange_gate_);
  if (!step) return;
  const double jump = *step;
  const SmootherNode before = smoother_store_ ? node() : SmootherNode();
  // (C2); the rows' predictions carry the clock bias with coefficient 1.
  nominal_.clock_bias_m += jump;
  p_(kCb, kCb) += jump * jump;
  const double dt = t_s - last_epoch_t_s_;
  if (last_epoch_stepped_ && dt > 0.0) p_(kCd, kCd) += (jump / dt) * (jump / dt);
  point.clock_bias_m += jump;
  for (PseudorangeRow& row : rows) row.pr.predicted += jump;
  report.clock_jump = true;
  report.clock_jump_m = jump;
  report.warnings.push_back("receiver clock step of " + std::to_string(jump) +
                            " m taken into the clock bias (most of the epoch's " + std::to_string(rows.size()) +
                            " pseudoranges outside their gates)");
  if (smoother_store_) {
    const Eigen::VectorXd a = Eigen::VectorXd::Ones(mp_m_.size());
    const std::string error = smoother_store_->push(transition_record(before, Mat9::Identity(), a, node(), {}));
    if (!error.empty()) report.warnings.push_back("clock step: " + error);
  }
}

}  // namespace wns::nav
