#include "wns/gnss/gnss_filter_run.hpp"

#include "run_over_file.hpp"

#include <wns/nav/geodesy.hpp>

#include <cmath>
#include <cstdio>

namespace wns::gnss {

namespace {

double continuous_s(const GpsTime& t) { return t.week * kSecondsPerWeek_s + t.tow_s; }

// The filter's ionosphere states as the single point's priors (spp_fde.hpp),
// each free to change by its prior sigma in an hour.
wns::nav::GnssOnlyOptions with_ionosphere(wns::nav::GnssOnlyOptions f, const SppFdeOptions& o,
                                          const KlobucharParameters& klob) {
  if (!o.ionosphere) return f;
  f.iono_init_sigma = wns::nav::IonoVector(klob.valid ? o.iono_scale_sigma : o.iono_vertical_sigma_without_model_m,
                                           o.iono_gradient_sigma_m_per_km, o.iono_gradient_sigma_m_per_km);
  f.iono_psd = f.iono_init_sigma.array().square() / 3600.0;
  return f;
}

std::string at(const GpsTime& t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "week %d tow %.3f s: ", t.week, t.tow_s);
  return buf;
}

}  // namespace

GnssFilterRunner::GnssFilterRunner(const NavFile& nav, const GnssFilterRunOptions& options,
                                   const Eigen::Vector3d& first_guess_ecef_m)
    : nav_(nav),
      options_(options),
      guess_(first_guess_ecef_m),
      filter_(with_ionosphere(options.filter, options.start, nav.klobuchar_gps)),
      tracker_(options.phase) {
  options_.measurements.systems = options.filter.systems;
  if (options_.smooth) filter_.record_for_smoothing(&records_);
}

bool GnssFilterRunner::start(const ObsEpoch& epoch, const CandidateSet& cs) {
  const SppFdeResult r = solve_spp_fde(cs, nav_.klobuchar_gps, guess_, options_.start);
  // As single point accepts: the chi-square test passed, or no redundancy to test it.
  if (!r.ok || (!r.chi2_passed && r.chi2_threshold > 0.0)) return false;
  // The single point covariance of the clocks is the sigma of the first one.
  const double bias_sigma = std::sqrt(std::max(r.covariance(3, 3), 1.0));
  filter_.start(continuous_s(epoch.time), r.r_ecef_m, r.covariance.block<3, 3>(0, 0), r.clock_systems, r.clock_bias_m,
                bias_sigma);
  guess_ = r.r_ecef_m;
  ++summary_.starts;
  record(epoch.time, r.satellites_used, true);
  return true;
}

void GnssFilterRunner::record(const GpsTime& t, int used, bool started_here) {
  GnssFilterSolution s;
  s.time = t;
  s.r_ecef_m = filter_.position_ecef_m();
  s.v_ecef_mps = filter_.velocity_ecef_mps();
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(wns::nav::geodetic_from_ecef(s.r_ecef_m));
  s.covariance_ned_m2 = ned * filter_.position_covariance_ecef_m2() * ned.transpose();
  s.satellites_used = used;
  s.started_here = started_here;
  ++summary_.solved;
  if (options_.smooth) {
    // A stretch starts at its first solution: the records before it led to a node that was given up.
    if (!stretch_open_) {
      records_.clear();
      stretch_open_ = true;
      stretch_first_ = summary_.solutions.size();
    }
    last_x_ = filter_.state();
    last_p_ = filter_.covariance();
  }
  summary_.solutions.push_back(s);
}

void GnssFilterRunner::close_stretch() {
  if (!stretch_open_) return;
  stretch_open_ = false;
  summary_.smoothed.resize(summary_.solutions.size());
  const wns::nav::SmootherRun run =
      wns::nav::smooth_vector(records_, last_x_, last_p_, [&](const wns::nav::VectorSmoothedNode& n) {
        GnssFilterSolution& out = summary_.smoothed[stretch_first_ + n.index];
        out = summary_.solutions[stretch_first_ + n.index];
        out.r_ecef_m = n.x.segment<3>(wns::nav::GnssOnlyFilter::kRx);
        out.v_ecef_mps = n.x.segment<3>(wns::nav::GnssOnlyFilter::kVx);
        const Eigen::Matrix3d ned =
            wns::nav::LocalFrame::ned_from_ecef_rotation(wns::nav::geodetic_from_ecef(out.r_ecef_m));
        out.covariance_ned_m2 = ned *
                                n.covariance.block<3, 3>(wns::nav::GnssOnlyFilter::kRx, wns::nav::GnssOnlyFilter::kRx) *
                                ned.transpose();
      });
  if (!run.ok) summary_.warnings.push_back("smoothing: " + run.error);
  records_.clear();
}

void GnssFilterRunner::finish() {
  if (!options_.smooth) return;
  close_stretch();
  summary_.smoothed.resize(summary_.solutions.size());
}

GnssFilterSummary GnssFilterRunner::take_summary() {
  finish();
  return std::move(summary_);
}

static bool single_frequency(const CandidateSet& cs) {
  for (const Candidate& c : cs.satellites) {
    if (!c.other_signals.empty()) return false;
  }
  return true;
}

// A single-frequency epoch without carrier phase keeps the broadcast-model
// path: the modelled atmosphere in extra_delay_m and the filter's own code
// sigma (measured: the point solver's C/N0 weights on the Android phone's
// code give 4.69 m median against 3.34 m with this path).
wns::nav::GnssOnlyReport GnssFilterRunner::single_frequency_update(const ObsEpoch& epoch, const CandidateSet& cs) {
  const wns::nav::Geodetic user = wns::nav::geodetic_from_ecef(filter_.position_ecef_m());
  FilterEpochResult fe = filter_epoch(cs, user, nav_.klobuchar_gps, nullptr, options_.epoch);
  fe.epoch.clock_reset = epoch.receiver_clock_reset;
  return filter_.on_epoch(continuous_s(epoch.time), fe.epoch);
}

wns::nav::GnssOnlyReport GnssFilterRunner::multi_frequency_update(const ObsEpoch& epoch, const CandidateSet& cs,
                                                                  const wns::nav::PhaseDifferences* phase) {
  wns::nav::MultiFrequencyEpoch e = multi_frequency_epoch(cs);
  e.clock_reset = epoch.receiver_clock_reset;
  return filter_.on_epoch(continuous_s(epoch.time), e, phase);
}

std::optional<wns::nav::PhaseDifferences> GnssFilterRunner::phase_of(const CandidateSet& cs,
                                                                     const std::vector<PhaseStep>& steps) const {
  const std::optional<GpsTime> before = tracker_.previous_time();
  if (steps.empty() || !before || !options_.filter.use_phase_differences) return std::nullopt;
  const wns::nav::Geodetic user = wns::nav::geodetic_from_ecef(filter_.position_ecef_m());
  return phase_differences(cs, steps, *before, continuous_s(*before), user, nav_.klobuchar_gps, options_.epoch);
}

// The candidates in the point solver's model seen from the filter's
// position; the gradients of q enter only when the epoch can observe them
// (spp_fde.hpp), and the mask is the filter epoch's.
wns::nav::MultiFrequencyEpoch GnssFilterRunner::multi_frequency_epoch(const CandidateSet& cs) const {
  wns::nav::MultiFrequencyEpoch e;
  e.satellites = point_satellites(cs);
  e.models.reserve(cs.satellites.size());
  e.rates.reserve(cs.satellites.size());
  const Eigen::Vector3d r = filter_.position_ecef_m();
  const wns::nav::Geodetic user = wns::nav::geodetic_from_ecef(r);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(user);
  const bool gradients = iono_parameter_sigma(cs, nav_.klobuchar_gps, options_.start)(1) > 0.0;
  SppFdeOptions o = options_.start;
  o.elevation_mask_rad = options_.epoch.elevation_mask_rad;
  o.ionosphere = options_.epoch.ionosphere;
  o.troposphere = options_.epoch.troposphere;
  for (std::size_t i = 0; i < cs.satellites.size(); ++i) {
    const Candidate& c = cs.satellites[i];
    const wns::nav::LookAngle look = wns::nav::look_angle(c.state.r_ecef_m, r, ned);
    wns::nav::PathModel m = point_path_model(c, cs, nav_.klobuchar_gps, o, user, look);
    if (!gradients) m.iono_shape.tail<2>().setZero();
    if (m.usable && c.has_doppler) e.rates.push_back(satellite_measurement(c, look.elevation_rad, 0.0));
    e.models.push_back(std::move(m));
  }
  return e;
}

void GnssFilterRunner::add(const ObsEpoch& epoch) {
  ++summary_.epochs;
  const CandidateSet cs = build_candidates(epoch, nav_.ephemerides, options_.measurements);
  const std::vector<PhaseStep> steps = tracker_.update(cs);  // every epoch, for the next one's differences
  summary_.phase_tracker = tracker_.counters();
  if (!filter_.started()) {
    if (!start(epoch, cs)) ++summary_.no_solution;
    return;
  }
  const std::size_t records_before = records_.size();
  // The phase differences go with the point solver's model, where each satellite's persistent range errors
  // are states (gnss_only_filter.hpp (S5)): on the broadcast-model path they are white, and a filter the
  // differences hold still averages them away (Nagoya GPS L1 there: position NEES 323). So an epoch with
  // differences of at least 3 satellites takes that model whatever its bands (Nagoya GPS L1: 1.90 m RMS,
  // NEES 1.9, against 3.22 m and 4.4 without the phase), and a single-frequency one without keeps the
  // broadcast-model path.
  const std::optional<wns::nav::PhaseDifferences> phase = phase_of(cs, steps);
  const bool with_phase = phase && phase->satellites.size() >= 3;
  const wns::nav::GnssOnlyReport rep = single_frequency(cs) && !with_phase
                                           ? single_frequency_update(epoch, cs)
                                           : multi_frequency_update(epoch, cs, with_phase ? &*phase : nullptr);
  summary_.pseudoranges_rejected += rep.pseudoranges_rejected;
  summary_.rates_used += rep.rates_used;
  if (rep.clock_jump) ++summary_.clock_jumps;
  if (rep.clock_reset) ++summary_.clock_resets;
  if (rep.drift_step) ++summary_.drift_steps;
  summary_.rates_rejected += rep.rates_rejected;
  if (rep.restart_needed) {
    for (const std::string& w : rep.warnings) summary_.warnings.push_back(at(epoch.time) + w + "; restarted");
    if (options_.smooth) {
      records_.resize(records_before);  // this epoch's node is given up
      close_stretch();
    }
    if (!start(epoch, cs)) ++summary_.no_solution;
    return;
  }
  summary_.pseudoranges_used += rep.pseudoranges_used;
  summary_.code_noise_scale = rep.code_noise_scale;
  summary_.rate_noise_scale = rep.rate_noise_scale;
  summary_.phase_used += rep.phase_used;
  summary_.phase_rejected += rep.phase_rejected;
  guess_ = filter_.position_ecef_m();
  record(epoch.time, rep.pseudoranges_used, false);
}

GnssFilterSummary run_gnss_filter(const ObsFile& obs, const NavFile& nav, const GnssFilterRunOptions& options) {
  return run_over_file<GnssFilterRunner>(obs, nav, options);
}

}  // namespace wns::gnss
