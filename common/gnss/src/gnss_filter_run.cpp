#include "wns/gnss/gnss_filter_run.hpp"

#include <wns/nav/geodesy.hpp>

#include <cmath>
#include <cstdio>

namespace wns::gnss {

namespace {

double continuous_s(const GpsTime& t) { return t.week * 604800.0 + t.tow_s; }

std::string at(const GpsTime& t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "week %d tow %.3f s: ", t.week, t.tow_s);
  return buf;
}

}  // namespace

GnssFilterRunner::GnssFilterRunner(const NavFile& nav, const GnssFilterRunOptions& options,
                                   const Eigen::Vector3d& first_guess_ecef_m)
    : nav_(nav), options_(options), guess_(first_guess_ecef_m), filter_(options.filter) {
  options_.measurements.systems = options.filter.systems;
}

bool GnssFilterRunner::start(const ObsEpoch& epoch, const CandidateSet& cs) {
  const SppFdeResult r = solve_spp_fde(cs, nav_.klobuchar_gps, guess_, options_.start);
  // As single point accepts: the chi-square test passed, or no redundancy to test it.
  if (!r.ok || (!r.chi2_passed && r.chi2_threshold > 0.0)) return false;
  // The single point covariance of the clocks is the sigma of the first one.
  const double bias_sigma = std::sqrt(std::max(r.covariance(3, 3), 1.0));
  filter_.start(continuous_s(epoch.time), r.r_ecef_m, r.covariance.block<3, 3>(0, 0), r.clock_systems,
                r.clock_bias_m, bias_sigma);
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
  const Eigen::Matrix3d ned =
      wns::nav::LocalFrame::ned_from_ecef_rotation(wns::nav::geodetic_from_ecef(s.r_ecef_m));
  s.covariance_ned_m2 = ned * filter_.position_covariance_ecef_m2() * ned.transpose();
  s.satellites_used = used;
  s.started_here = started_here;
  ++summary_.solved;
  summary_.solutions.push_back(s);
}

void GnssFilterRunner::add(const ObsEpoch& epoch) {
  ++summary_.epochs;
  const CandidateSet cs = build_candidates(epoch, nav_.ephemerides, options_.measurements);
  if (!filter_.started()) {
    if (!start(epoch, cs)) ++summary_.no_solution;
    return;
  }
  const wns::nav::Geodetic user = wns::nav::geodetic_from_ecef(filter_.position_ecef_m());
  const FilterEpochResult fe = filter_epoch(cs, user, nav_.klobuchar_gps, nullptr, options_.epoch);
  const wns::nav::GnssOnlyReport rep = filter_.on_epoch(continuous_s(epoch.time), fe.epoch);
  summary_.pseudoranges_rejected += rep.pseudoranges_rejected;
  summary_.rates_used += rep.rates_used;
  if (rep.clock_jump) ++summary_.clock_jumps;
  summary_.rates_rejected += rep.rates_rejected;
  if (rep.restart_needed) {
    for (const std::string& w : rep.warnings) summary_.warnings.push_back(at(epoch.time) + w + "; restarted");
    if (!start(epoch, cs)) ++summary_.no_solution;
    return;
  }
  summary_.pseudoranges_used += rep.pseudoranges_used;
  guess_ = filter_.position_ecef_m();
  record(epoch.time, rep.pseudoranges_used, false);
}

GnssFilterSummary run_gnss_filter(const ObsFile& obs, const NavFile& nav, const GnssFilterRunOptions& options) {
  GnssFilterRunner runner(nav, options,
                          obs.header.has_approx_position ? obs.header.approx_position_ecef_m : Eigen::Vector3d::Zero());
  for (const ObsEpoch& epoch : obs.epochs) runner.add(epoch);
  return runner.take_summary();
}

}  // namespace wns::gnss
