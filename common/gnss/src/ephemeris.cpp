#include "wns/gnss/ephemeris.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

struct SystemConstants {
  double mu_m3ps2;
  double omega_e_radps;
  double f_s_per_sqrtm;  ///< relativistic constant F = -2 sqrt(mu) / c^2
};

SystemConstants constants_of(char system) {
  switch (system) {
    case 'E': return {3.986004418e14, 7.2921151467e-5, -4.442807309e-10};  // Galileo OS SIS ICD 5.1.1
    case 'C': return {3.986004418e14, 7.2921150e-5, -4.442807309e-10};     // BeiDou ICD (CGCS2000)
    default: return {3.986005e14, 7.2921151467e-5, -4.442807633e-10};      // IS-GPS-200 20.3.3.4.3
  }
}

bool is_beidou_geo(const Ephemeris& eph) {
  return eph.system == 'C' && (eph.prn <= 5 || (eph.prn >= 59 && eph.prn <= 63));
}

// Eccentric anomaly from Kepler's equation M = E - e sin E (Newton iterations).
double eccentric_anomaly(double m, double e) {
  double ek = m;
  for (int i = 0; i < 30; ++i) {
    const double d = (ek - e * std::sin(ek) - m) / (1.0 - e * std::cos(ek));
    ek -= d;
    if (std::abs(d) < 1e-14) break;
  }
  return ek;
}

struct OrbitPoint {
  Eigen::Vector3d r;
  Eigen::Vector3d v;
  double ek;
};

// IS-GPS-200 Table 20-IV; CNAV-type records (Table 30-II, BDS-SIS-ICD-B1C-1.0
// Table 7-11) add A_k = A0 + Adot tk and n_A = n0 + Delta n0 + 1/2 Delta n0 dot tk.
struct Anomaly {
  double tk;      ///< time from the ephemeris epoch, s
  double a;       ///< semi-major axis at t, m
  double ek;      ///< eccentric anomaly, rad
  double m_rate;  ///< dM/dt = n0 + Delta n + Delta n dot tk, rad/s
};

Anomaly anomaly_at(const Ephemeris& eph, const GpsTime& t) {
  const SystemConstants k = constants_of(eph.system);
  const double a0 = eph.sqrt_a_sqrtm * eph.sqrt_a_sqrtm;                        // semi-major axis at toe
  const double n0 = std::sqrt(k.mu_m3ps2 / (a0 * a0 * a0));                     // computed mean motion
  const double tk = seconds_between(t, eph.toe);                                // time from ephemeris epoch
  const double a = a0 + eph.a_dot_mps * tk;                                     // semi-major axis at t
  const double n = n0 + eph.delta_n_radps + 0.5 * eph.delta_n_dot_radps2 * tk;  // corrected mean motion
  const double mk = eph.m0_rad + n * tk;                                        // mean anomaly
  return {tk, a, eccentric_anomaly(mk, eph.e), n0 + eph.delta_n_radps + eph.delta_n_dot_radps2 * tk};
}

// IS-GPS-200 20.3.3.3.3.1: dt_sv = af0 + af1 (t - toc) + af2 (t - toc)^2 + dt_r, dt_r = F e sqrt(A) sin E.
double relativistic_s(const Ephemeris& eph, double ek) {
  return constants_of(eph.system).f_s_per_sqrtm * eph.e * eph.sqrt_a_sqrtm * std::sin(ek);
}
double clock_s(const Ephemeris& eph, const GpsTime& t, double ek) {
  const double dt = seconds_between(t, eph.toc);
  return eph.af0_s + eph.af1_sps * dt + eph.af2_sps2 * dt * dt + relativistic_s(eph, ek);
}

// The orbit's position (IS-GPS-200 Table 20-IV) and its time derivative, term by term (the velocity
// equations of IS-GPS-200 Table 20-IV and BDS-SIS-ICD 5.2.4.12): with E' = M' / (1 - e cos E) and
// nu' = E' sqrt(1 - e^2) / (1 - e cos E), each harmonic correction C_s sin 2 phi + C_c cos 2 phi
// changes at 2 (C_s cos 2 phi - C_c sin 2 phi) nu'.
OrbitPoint orbit_position(const Ephemeris& eph, const GpsTime& t) {
  const SystemConstants k = constants_of(eph.system);
  const auto [tk, a, ek, m_rate] = anomaly_at(eph, t);
  const double sin_e = std::sin(ek);
  const double cos_e = std::cos(ek);
  const double one_minus_ecos = 1.0 - eph.e * cos_e;
  const double root = std::sqrt(1.0 - eph.e * eph.e);
  const double vk = std::atan2(root * sin_e, cos_e - eph.e);  // true anomaly
  const double phik = vk + eph.omega_rad;                     // argument of latitude
  const double s2 = std::sin(2.0 * phik);
  const double c2 = std::cos(2.0 * phik);
  const double uk = phik + eph.cus_rad * s2 + eph.cuc_rad * c2;            // corrected argument of latitude
  const double rk = a * one_minus_ecos + eph.crs_m * s2 + eph.crc_m * c2;  // corrected radius
  const double ik = eph.i0_rad + eph.idot_radps * tk + eph.cis_rad * s2 + eph.cic_rad * c2;  // corrected inclination
  const double e_rate = m_rate / one_minus_ecos;
  const double nu_rate = e_rate * root / one_minus_ecos;
  const double u_rate = nu_rate * (1.0 + 2.0 * (eph.cus_rad * c2 - eph.cuc_rad * s2));
  const double r_rate = eph.a_dot_mps * one_minus_ecos + a * eph.e * sin_e * e_rate +
                        2.0 * (eph.crs_m * c2 - eph.crc_m * s2) * nu_rate;
  const double i_rate = eph.idot_radps + 2.0 * (eph.cis_rad * c2 - eph.cic_rad * s2) * nu_rate;
  const double cu = std::cos(uk);
  const double su = std::sin(uk);
  const double xp = rk * cu;  // position in the orbital plane, and its rate
  const double yp = rk * su;
  const double xp_rate = r_rate * cu - rk * u_rate * su;
  const double yp_rate = r_rate * su + rk * u_rate * cu;
  const bool geo = is_beidou_geo(eph);
  // Longitude of the ascending node: inertial-like for a BeiDou GEO (BDS-SIS-ICD 5.2.4.12), else corrected.
  const double om_rate = geo ? eph.omega_dot_radps : eph.omega_dot_radps - k.omega_e_radps;
  const double om = eph.omega0_rad + om_rate * tk - k.omega_e_radps * eph.toe_sow_s;
  const double co = std::cos(om);
  const double so = std::sin(om);
  const double ci = std::cos(ik);
  const double si = std::sin(ik);
  const Eigen::Vector3d g(xp * co - yp * ci * so, xp * so + yp * ci * co, yp * si);
  const Eigen::Vector3d g_rate(xp_rate * co - yp_rate * ci * so + yp * si * i_rate * so - g.y() * om_rate,
                               xp_rate * so + yp_rate * ci * co - yp * si * i_rate * co + g.x() * om_rate,
                               yp_rate * si + yp * ci * i_rate);
  OrbitPoint out;
  out.ek = ek;
  if (!geo) {
    out.r = g;
    out.v = g_rate;
    return out;
  }
  // BeiDou GEO: then R_Z(we tk) R_X(-5 deg).
  const double phi = -5.0 * 3.14159265358979323846 / 180.0;
  const auto rot_x = [&](const Eigen::Vector3d& w) {
    return Eigen::Vector3d(w.x(), std::cos(phi) * w.y() + std::sin(phi) * w.z(),
                           -std::sin(phi) * w.y() + std::cos(phi) * w.z());
  };
  const Eigen::Vector3d rx = rot_x(g);
  const Eigen::Vector3d rx_rate = rot_x(g_rate);
  const double z = k.omega_e_radps * tk;
  const double cz = std::cos(z);
  const double sz = std::sin(z);
  out.r = Eigen::Vector3d(cz * rx.x() + sz * rx.y(), -sz * rx.x() + cz * rx.y(), rx.z());
  out.v = Eigen::Vector3d(cz * rx_rate.x() + sz * rx_rate.y() + k.omega_e_radps * (-sz * rx.x() + cz * rx.y()),
                          -sz * rx_rate.x() + cz * rx_rate.y() - k.omega_e_radps * (cz * rx.x() + sz * rx.y()),
                          rx_rate.z());
  return out;
}

}  // namespace

SatelliteState satellite_state(const Ephemeris& eph, const GpsTime& t) {
  SatelliteState s;
  const OrbitPoint p = orbit_position(eph, t);
  s.r_ecef_m = p.r;
  s.v_ecef_mps = p.v;
  s.relativistic_s = relativistic_s(eph, p.ek);
  s.clock_s = clock_s(eph, t, p.ek);
  s.clock_drift_sps = eph.af1_sps + 2.0 * eph.af2_sps2 * seconds_between(t, eph.toc);
  return s;
}

double l1_group_delay_s(const Ephemeris& eph) {
  if (eph.system == 'E') return (eph.data_sources & 0x2) != 0 && (eph.data_sources & 0x5) == 0 ? eph.tgd_s : eph.tgd2_s;
  // IS-GPS-200 30.3.3.3.1.1.1: dt_sv(L1 C/A) = dt_sv - TGD + ISC_L1C/A.
  if (eph.message == NavMessage::kGpsCnav) return eph.tgd_s - eph.isc_s[kIscL1Ca];
  return eph.tgd_s;
}

SatelliteState state_at_transmission(const Ephemeris& eph, const GpsTime& t_rx, double pseudorange_m,
                                     GpsTime* t_tx_out) {
  GpsTime t_tx = add_seconds(t_rx, -pseudorange_m / nav::kSpeedOfLight_mps);
  // The clock alone: the orbit is needed only at the final time. The relativistic term takes E at the
  // first guess: over the clock's at most a millisecond E moves 1.5e-7 rad, the term a few 1e-15 s.
  const double ek = anomaly_at(eph, t_tx).ek;
  for (int i = 0; i < 2; ++i) {
    t_tx = add_seconds(t_rx, -pseudorange_m / nav::kSpeedOfLight_mps - clock_s(eph, t_tx, ek));
  }
  if (t_tx_out) *t_tx_out = t_tx;
  return satellite_state(eph, t_tx);
}

const char* broadcast_record_problem(const Ephemeris& eph) {
  const double values[] = {eph.af0_s,      eph.af1_sps, eph.af2_sps2, eph.crs_m,     eph.delta_n_radps,
                           eph.m0_rad,     eph.cuc_rad, eph.cus_rad,  eph.cic_rad,   eph.omega0_rad,
                           eph.cis_rad,    eph.i0_rad,  eph.crc_m,    eph.omega_rad, eph.omega_dot_radps,
                           eph.idot_radps, eph.tgd_s,   eph.tgd2_s,   eph.a_dot_mps, eph.delta_n_dot_radps2};
  for (double v : values) {
    if (!std::isfinite(v)) return "a value is not finite";
  }
  if (!(eph.sqrt_a_sqrtm >= 4000.0 && eph.sqrt_a_sqrtm <= 7000.0))
    return "sqrt(A) is not that of a navigation satellite";
  if (!(eph.e >= 0.0 && eph.e < 0.5)) return "eccentricity is not that of a navigation satellite";
  if (!(eph.toe_sow_s >= 0.0 && eph.toe_sow_s < kSecondsPerWeek_s)) return "toe is not a time of week";
  if (!(eph.transmission_sow_s >= 0.0 && eph.transmission_sow_s < kSecondsPerWeek_s))
    return "transmission time is not a time of week";
  return nullptr;
}

bool is_healthy(const Ephemeris& eph) {
  if (eph.system == 'E') {
    const bool fnav_only = (eph.data_sources & 0x2) != 0 && (eph.data_sources & 0x5) == 0;
    return fnav_only ? (eph.health & 0x38) == 0 : (eph.health & 0x7) == 0;
  }
  // GPS CNAV: the L1 bit of the L1/L2/L5 health (IS-GPS-200 30.3.3.1.1.2); the
  // single point run takes L1 C/A. (L5 is still flagged unhealthy in 2025.)
  if (eph.message == NavMessage::kGpsCnav) return (eph.health & 0x4) == 0;
  return eph.health == 0;
}

namespace {

// Which records of a system a selection pass takes: Galileo by message
// (the preferred one, or the other), BeiDou B-CNAV1 and GPS CNAV only when asked for.
bool message_taken(const Ephemeris& e, const EphemerisSelection& options, bool preferred_pass) {
  if (e.system == 'C') return e.message != NavMessage::kBdsCnav1 || options.beidou_bcnav;
  if (e.system == 'G') return e.message != NavMessage::kGpsCnav || options.gps_cnav;
  if (e.system != 'E') return true;
  const bool inav = (e.data_sources & 0x5) != 0;
  const bool fnav = (e.data_sources & 0x2) != 0;
  const bool want_inav = options.galileo_inav == preferred_pass;
  return want_inav ? inav : fnav;
}

const Ephemeris* nearest_toe(const std::vector<Ephemeris>& ephemerides, char system, int prn, const GpsTime& t,
                             const EphemerisSelection& options, bool preferred_pass) {
  const double max_age = system == 'E'   ? options.max_age_gal_s
                         : system == 'C' ? options.max_age_bds_s
                                         : options.max_age_gps_s;
  const Ephemeris* best = nullptr;
  double best_age = 0.0;
  for (const Ephemeris& e : ephemerides) {
    if (e.system != system || e.prn != prn || !is_healthy(e)) continue;
    if (!message_taken(e, options, preferred_pass)) continue;
    const double age = std::abs(seconds_between(t, e.toe));
    if (age > max_age) continue;
    if (!best || age < best_age) {
      best = &e;
      best_age = age;
    }
  }
  return best;
}

}  // namespace

const Ephemeris* nearest_record(const std::vector<Ephemeris>& ephemerides, char system, int prn, const GpsTime& t,
                                double max_age_s, const std::function<bool(const Ephemeris&)>& fits) {
  const Ephemeris* best = nullptr;
  double best_age_s = max_age_s;
  for (const Ephemeris& e : ephemerides) {
    if (e.system != system || e.prn != prn || !fits(e)) continue;
    const double age_s = std::abs(seconds_between(e.toe, t));
    if (age_s <= best_age_s) {
      best_age_s = age_s;
      best = &e;
    }
  }
  return best;
}

const Ephemeris* select_ephemeris(const std::vector<Ephemeris>& ephemerides, char system, int prn, const GpsTime& t,
                                  const EphemerisSelection& options) {
  const Ephemeris* best = nearest_toe(ephemerides, system, prn, t, options, true);
  if (!best && system == 'E' && options.galileo_other_message)
    best = nearest_toe(ephemerides, system, prn, t, options, false);
  return best;
}

}  // namespace wns::gnss
