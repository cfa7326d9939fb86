// The slant ionosphere of each satellite from the code and carrier of its
// first two bands a and b, carrier-levelled over the continuous arc:
//
//   (L1) code:    G_P = (P_b + sc_b) - (P_a + sc_a) = (k_b - k_a) I + B_r + e_P
//   (L2) carrier: G_L = Phi_a - Phi_b = (k_b - k_a) I + lambda_a N_a - lambda_b N_b
//   (L3) L = (G_L + mean over the arc of (G_P - G_L)) / (k_b - k_a)
//          = I + B_r / (k_b - k_a) + levelling error
//
// sc_j = c (dt_sv - group delay of signal j) (so the satellite's
// inter-frequency bias is removed by its broadcast group delays), k_j =
// (1575.42 MHz / f_j)^2, I the slant delay on 1575.42 MHz, B_r the
// receiver's inter-frequency bias of the pair (left in: the point solver
// estimates it, point_solver.hpp (S3)), N the carrier ambiguities, constant
// while the receiver keeps lock. The carrier carries the ionosphere's
// changes with millimetre noise, the code its level; the level's noise
// falls as 1 / sqrt(n) over the n epochs of the arc:
//
//   sigma_L^2 = sigma_GP^2 / (n (k_b - k_a)^2) + floor^2
//
// (the floor stands for the multipath the arc's mean does not average out).
// An arc ends at a loss-of-lock flag on either carrier, a gap longer than
// max_gap_s, a change of the band pair, or a step of G_L since the last
// epoch larger than slip_threshold_m (a cycle slip the receiver did not flag).
#pragma once

#include "wns/gnss/measurements.hpp"

#include <map>
#include <utility>

namespace wns::gnss {

struct LevellingOptions {
  double max_gap_s = 60.0;
  double slip_threshold_m = 0.5;  ///< largest G_L step between epochs taken as ionosphere
  double code_gf_sigma_m = 1.0;   ///< sigma_GP of one epoch's G_P
  double floor_m = 0.1;
};

/// Empty when usable, else what is wrong, naming the field.
std::string validate(const LevellingOptions& o);

class IonosphereLevelling {
 public:
  explicit IonosphereLevelling(const LevellingOptions& options = LevellingOptions()) : o_(options) {}

  /// Updates the arcs with the epoch (epochs in time order) and sets each
  /// candidate's levelled ionosphere when its first two bands have carrier.
  void apply(CandidateSet& cs);

  int arcs_started() const { return arcs_started_; }
  int slips() const { return slips_; }  ///< arcs ended by a flag or a step of G_L

 private:
  struct Arc {
    Band a = Band::kGpsL1;
    Band b = Band::kGpsL2;
    GpsTime last;
    double last_gl_m = 0.0;
    double sum_m = 0.0;  ///< sum over the arc of G_P - G_L
    int n = 0;
  };
  LevellingOptions o_;
  std::map<std::pair<char, int>, Arc> arcs_;
  int arcs_started_ = 0;
  int slips_ = 0;
};

}  // namespace wns::gnss
