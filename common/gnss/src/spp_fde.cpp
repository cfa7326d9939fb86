#include "wns/gnss/spp_fde.hpp"

#include "wns/gnss/filter_epoch.hpp"
#include "wns/gnss/group_delay.hpp"

#include <wns/nav/chi2.hpp>

#include <cmath>

namespace wns::gnss {

namespace {

int dual_frequency_satellites(const CandidateSet& cs) {
  int n = 0;
  for (const Candidate& c : cs.satellites) n += c.other_signals.empty() ? 0 : 1;
  return n;
}

wns::nav::PointCode code_of(double pseudorange_m, double frequency_hz, double sat_clock_m, Band band) {
  return wns::nav::PointCode{pseudorange_m, frequency_hz, sat_clock_m, static_cast<int>(band), band_info(band).rank};
}

}  // namespace

std::vector<wns::nav::PointSatellite> point_satellites(const CandidateSet& cs) {
  std::vector<wns::nav::PointSatellite> out;
  out.reserve(cs.satellites.size());
  for (const Candidate& c : cs.satellites) {
    wns::nav::PointSatellite s;
    s.system = c.system;
    s.prn = c.prn;
    s.r_sat_ecef_m = c.state.r_ecef_m;
    s.codes.reserve(c.other_signals.size() + 2);
    s.codes.push_back(code_of(c.pseudorange_m, c.frequency_hz, c.sat_clock_m, c.band));
    for (const SignalMeasurement& m : c.other_signals)
      s.codes.push_back(code_of(m.pseudorange_m, m.frequency_hz, m.sat_clock_m, m.band));
    if (c.has_levelled_iono) {
      // (S3), the pair's bias one unknown per system: band identifiers past the table's.
      wns::nav::PointCode l;
      l.pseudorange_m = c.levelled_iono_m;
      l.band = 1000 + static_cast<int>(c.other_signals.front().band);
      l.band_rank = 1000;
      l.ionosphere_only = true;
      s.codes.push_back(l);
    }
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

// sigma_ij of one code: noise and multipath from elevation and C/N0, and the
// inter-signal bias a broadcast group delay leaves when it is not the signal's own.
double code_bias_sigma_m(const Candidate& c, const SignalMeasurement& m, const SppFdeOptions& o) {
  return c.ephemeris && !group_delay_broadcast(*c.ephemeris, m.band, m.attribute) ? o.inter_signal_bias_sigma_m : 0.0;
}

double code_sigma_m(const Candidate& c, const SignalMeasurement& m, double el, const SppFdeOptions& o) {
  const double bias = code_bias_sigma_m(c, m, o);
  return std::sqrt(pseudorange_variance_m2(o.weights, c.system, el, m.cn0_dbhz, 0.0, 0.0, 0.0) + bias * bias);
}

}  // namespace

wns::nav::PathModel point_path_model(const Candidate& c, const CandidateSet& cs, const KlobucharParameters& klob,
                                     const SppFdeOptions& o, const wns::nav::Geodetic& user,
                                     const wns::nav::LookAngle& look) {
  wns::nav::PathModel p;
  const std::size_t n = 1 + c.other_signals.size() + (c.has_levelled_iono ? 1 : 0);
  if (!look.located) {
    p.code_sigma_m.assign(n, 10.0);
    return p;
  }
  const double el = look.elevation_rad;
  if (el < o.elevation_mask_rad) {
    p.usable = false;
    return p;
  }
  double mapping = 0.0;
  if (o.troposphere) {
    p.tropo_m = troposphere_delay_m(user, el);
    mapping = tropo_mapping(el);
  }
  if (o.ionosphere) {
    // (S4): I = K + K q_0 + F (d_N q_N + d_E q_E) + r with the broadcast model K,
    //       I = F (q_0 + d_N q_N + d_E q_E) + r without one (q_0 the vertical delay).
    const double f = klobuchar_obliquity(el);
    const PiercePointOffset d = klobuchar_pierce_offset(look.azimuth_rad, el);
    if (klob.valid) p.iono_ref_m = klobuchar_delay_m(klob, user, look.azimuth_rad, el, cs.time.tow_s);
    p.iono_shape << (klob.valid ? p.iono_ref_m : f), f * d.north_km, f * d.east_km;
    p.iono_sigma_m = klob.valid ? o.iono_residual_fraction * p.iono_ref_m
                                : o.iono_vertical_residual_without_model_m * f;
  }
  const double ura = c.ephemeris ? c.ephemeris->accuracy_m : 0.0;
  const double tropo_sigma = o.weights.tropo_sigma_zenith_m * mapping;
  p.common_sigma_m = std::sqrt(ura * ura + tropo_sigma * tropo_sigma);
  p.code_sigma_m.reserve(c.other_signals.size() + 2);
  p.code_bias_sigma_m.reserve(c.other_signals.size() + 2);
  p.code_sigma_m.push_back(code_sigma_m(c, c.first, el, o));
  p.code_bias_sigma_m.push_back(code_bias_sigma_m(c, c.first, o));
  for (const SignalMeasurement& m : c.other_signals) {
    p.code_sigma_m.push_back(code_sigma_m(c, m, el, o));
    p.code_bias_sigma_m.push_back(code_bias_sigma_m(c, m, o));
  }
  if (c.has_levelled_iono) {
    p.code_sigma_m.push_back(c.levelled_iono_sigma_m);
    p.code_bias_sigma_m.push_back(0.0);
  }
  return p;
}

wns::nav::IonoVector iono_parameter_sigma(const CandidateSet& cs, const KlobucharParameters& klob,
                                          const SppFdeOptions& o) {
  if (!o.ionosphere) return wns::nav::IonoVector::Zero();
  const double gradient =
      dual_frequency_satellites(cs) >= o.min_dual_frequency_for_gradients ? o.iono_gradient_sigma_m_per_km : 0.0;
  return wns::nav::IonoVector(klob.valid ? o.iono_scale_sigma : o.iono_vertical_sigma_without_model_m, gradient,
                              gradient);
}

namespace {

wns::nav::PointSolverOptions point_options(const SppFdeOptions& o) {
  wns::nav::PointSolverOptions po;
  po.false_alarm = o.false_alarm;
  po.max_exclusions = o.max_exclusions;
  po.max_iterations = o.max_iterations;
  po.convergence_m = o.convergence_m;
  po.max_gdop = o.max_gdop;
  return po;
}

// The candidates as the solver takes them: (S3) rows only when asked for.
CandidateSet chosen_signals(const CandidateSet& cs, const SppFdeOptions& o) {
  CandidateSet out = cs;
  if (o.levelled_rows) return out;
  for (Candidate& c : out.satellites) c.has_levelled_iono = false;
  return out;
}

}  // namespace

std::string validate(const SppFdeOptions& o) {
  if (!(o.elevation_mask_rad >= 0.0 && o.elevation_mask_rad < 1.5707963267948966))
    return "elevation_mask_rad: must be in [0, pi/2)";
  if (!(o.inter_signal_bias_sigma_m >= 0.0)) return "inter_signal_bias_sigma_m: must be >= 0";
  if (!(o.iono_scale_sigma > 0.0)) return "iono_scale_sigma: must be > 0";
  if (!(o.iono_residual_fraction >= 0.0)) return "iono_residual_fraction: must be >= 0";
  if (!(o.iono_gradient_sigma_m_per_km >= 0.0)) return "iono_gradient_sigma_m_per_km: must be >= 0";
  if (o.min_dual_frequency_for_gradients < 4) return "min_dual_frequency_for_gradients: must be >= 4";
  if (!(o.iono_vertical_sigma_without_model_m > 0.0)) return "iono_vertical_sigma_without_model_m: must be > 0";
  if (!(o.iono_vertical_residual_without_model_m >= 0.0)) return "iono_vertical_residual_without_model_m: must be >= 0";
  return wns::nav::validate(point_options(o));
}

SppFdeResult solve_spp_fde(const CandidateSet& cs, const KlobucharParameters& klob, const Eigen::Vector3d& r_guess,
                           const SppFdeOptions& o) {
  SppFdeResult out;
  wns::nav::PointSolverOptions po = point_options(o);
  po.iono_parameter_sigma = iono_parameter_sigma(cs, klob, o);
  const CandidateSet used = chosen_signals(cs, o);
  const wns::nav::PathModelFn model = [&](std::size_t i, const wns::nav::Geodetic& user,
                                          const wns::nav::LookAngle& look) {
    return point_path_model(used.satellites[i], used, klob, o, user, look);
  };
  const wns::nav::PointSolution p = wns::nav::solve_point(point_satellites(used), model, r_guess, po);
  out.error = p.error;
  if (p.satellites.empty()) return out;  // no solution to report
  out.r_ecef_m = p.r_ecef_m;
  out.clock_systems = p.clock_systems;
  out.clock_bias_m = p.clock_bias_m;
  out.covariance = p.covariance;
  out.covariance_ned_m2 = p.covariance_ned_m2;
  out.band_biases = p.band_biases;
  out.iono_parameter = p.iono_parameter;
  out.iono_parameter_sigma = p.iono_parameter_sigma;
  out.satellites_used = p.satellites_used;
  out.codes_used = p.codes_used;
  out.gdop = p.gdop;
  out.chi2 = p.chi2;
  out.chi2_threshold = p.chi2_threshold;
  out.chi2_passed = p.chi2_passed;
  out.epoch.t_s = cs.time.tow_s;
  for (std::size_t i = 0; i < cs.satellites.size(); ++i) {
    const Candidate& c = cs.satellites[i];
    const wns::nav::PointSatelliteResult& ps = p.satellites[i];
    SatelliteResidual r;
    r.system = c.system;
    r.prn = c.prn;
    r.elevation_rad = ps.look.elevation_rad;
    r.azimuth_rad = ps.look.azimuth_rad;
    r.used = ps.used;
    r.status = ps.status;
    if (ps.used) {
      const double k = (wns::nav::kIonoReference_hz / c.frequency_hz) * (wns::nav::kIonoReference_hz / c.frequency_hz);
      r.iono_m = k * ps.iono_ref_m;
      r.tropo_m = ps.tropo_m;
      r.residual_m = ps.residual_m.front();
      r.sigma_m = ps.sigma_m.front();
      r.codes = static_cast<int>(ps.residual_m.size());
      out.epoch.satellites.push_back(satellite_measurement(c, r.elevation_rad, r.iono_m + r.tropo_m));
    }
    out.residuals.push_back(r);
  }
  out.ok = p.ok;
  return out;
}

}  // namespace wns::gnss
