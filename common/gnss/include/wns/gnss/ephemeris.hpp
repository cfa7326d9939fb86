// Broadcast Keplerian ephemerides (GPS LNAV and CNAV, Galileo I/NAV and
// F/NAV, BeiDou D1/D2 and B-CNAV1, QZSS) and the satellite state they give.
//
// Satellite position and clock at a GPS time (IS-GPS-200 20.3.3.3.3.1 and
// Table 20-IV; for CNAV-type records with a_dot and delta_n_dot, IS-GPS-200
// Table 30-II and BDS-SIS-ICD-B1C-1.0 7.8.2; Galileo OS SIS ICD 5.1.1 and
// 5.1.4; BeiDou ICD 5.2.4, with the GEO rotation), the relativistic clock
// term F e sqrt(A) sin E, the group delays, and the transmission time from a
// pseudorange.
#pragma once

#include "wns/gnss/gnss_time.hpp"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace wns::gnss {

/// The broadcast message a record was decoded from (kRinex: read from a RINEX file).
enum class NavMessage { kRinex, kGpsLnav, kGpsCnav, kGalInav, kGalFnav, kBdsD1, kBdsD2, kBdsCnav1 };

/// Inter-signal corrections of GPS CNAV message type 30 (IS-GPS-200 30.3.3.3.1.1), by signal.
enum IscIndex { kIscL1Ca, kIscL2C, kIscL5I5, kIscL5Q5, kIscCount };

struct Ephemeris {
  char system = 'G';  ///< G, E, C, J
  int prn = 0;
  long line = 0;  ///< where the record starts in its file (decoded messages: byte offset of the completing frame)
  NavMessage message = NavMessage::kRinex;

  GpsTime toc;             ///< clock reference time, GPS time scale
  GpsTime toe;             ///< ephemeris reference time, GPS time scale
  double toe_sow_s = 0.0;  ///< toe as broadcast, seconds of the system's week
  int week = 0;            ///< week as broadcast (GPS continuous, GAL = GPS week, BDT week)
  double af0_s = 0.0;
  double af1_sps = 0.0;
  double af2_sps2 = 0.0;

  double iode = 0.0;  ///< IODE (GPS), IODnav (Galileo), AODE (BeiDou)
  double crs_m = 0.0;
  double delta_n_radps = 0.0;
  double m0_rad = 0.0;
  double cuc_rad = 0.0;
  double e = 0.0;
  double cus_rad = 0.0;
  double sqrt_a_sqrtm = 0.0;
  double cic_rad = 0.0;
  double omega0_rad = 0.0;
  double cis_rad = 0.0;
  double i0_rad = 0.0;
  double crc_m = 0.0;
  double omega_rad = 0.0;
  double omega_dot_radps = 0.0;
  double idot_radps = 0.0;

  double accuracy_m = 0.0;  ///< URA (GPS), SISA (Galileo), URA (BeiDou)
  int health = 0;           ///< as broadcast (Galileo: the RINEX bit field)
  double tgd_s = 0.0;       ///< GPS TGD; Galileo BGD E5a/E1; BeiDou TGD1 (B1I/B3I)
  double tgd2_s = 0.0;      ///< Galileo BGD E5b/E1; BeiDou TGD2 (B2I/B3I)
  double iodc = 0.0;
  double transmission_sow_s = 0.0;
  double fit_interval_h = 0.0;  ///< GPS fit interval, 0 when not given
  int data_sources = 0;         ///< Galileo: bit 0 I/NAV E1-B, bit 1 F/NAV, bit 2 I/NAV E5b, bits 8/9 clock pair

  // CNAV-type orbits (GPS CNAV, BeiDou B-CNAV1); 0 for LNAV-type records.
  double a_dot_mps = 0.0;           ///< A(tk) = A0 + a_dot tk, A0 = sqrt_a_sqrtm^2
  double delta_n_dot_radps2 = 0.0;  ///< n(tk) = n0 + delta_n + delta_n_dot tk / 2
  /// GPS CNAV: the ISCs of message type 30, 0 where not broadcast; BeiDou
  /// B-CNAV1: [kIscL1Ca] holds ISC_B1Cd (tgd_s is TGD_B1Cp, tgd2_s TGD_B2ap).
  std::array<double, kIscCount> isc_s{};
};

struct SatelliteState {
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();    ///< antenna phase centre, ECEF at time t
  Eigen::Vector3d v_ecef_mps = Eigen::Vector3d::Zero();  ///< ECEF velocity
  double clock_s = 0.0;  ///< satellite clock offset incl. the relativistic term, no group delay
  double clock_drift_sps = 0.0;
  double relativistic_s = 0.0;  ///< the relativistic part of clock_s
};

/// Position, velocity (the analytic derivative of the orbit formulas) and clock at GPS time t.
SatelliteState satellite_state(const Ephemeris& eph, const GpsTime& t);

/// Group delay of the single-frequency signal the clock must be corrected
/// with: GPS/QZSS L1 C/A: TGD, with a CNAV record TGD - ISC_L1C/A
/// (IS-GPS-200 30.3.3.3.1.1.1); Galileo E1 with an I/NAV record: BGD(E1,E5b),
/// with an F/NAV record: BGD(E1,E5a); BeiDou B1I: TGD1 (a B-CNAV1 record:
/// TGD_B1Cp, the B1C pilot's). Seconds, subtracted from the clock.
double l1_group_delay_s(const Ephemeris& eph);

/// Satellite state at the transmission time of a pseudorange received at
/// t_rx: t_tx = t_rx - P / c - dt_sv(t_tx), two fixed-point iterations.
SatelliteState state_at_transmission(const Ephemeris& eph, const GpsTime& t_rx, double pseudorange_m,
                                     GpsTime* t_tx_out = nullptr);

struct EphemerisSelection {
  double max_age_gps_s = 7200.0;   ///< |t - toe| allowed, GPS and QZSS (half the 4 h fit interval)
  double max_age_gal_s = 14400.0;  ///< Galileo
  double max_age_bds_s = 21600.0;  ///< BeiDou
  bool galileo_inav = true;        ///< Galileo: use I/NAV records (E1/E5b clock) rather than F/NAV
  /// Galileo: when no record of the preferred message is within its age, the
  /// other message's (its clock and BGD go with it, see l1_group_delay_s).
  bool galileo_other_message = true;
  /// BeiDou: B-CNAV1 records too (their group delays are B1C's, not B1I's:
  /// off for the B1I pseudoranges the single point run takes).
  bool beidou_bcnav = false;
  /// GPS: CNAV records too. Off by default: on the Longmont walk the three
  /// satellites that only CNAV completes (G08, G18, G24) make the fused track
  /// worse (GPS only 9.05 m against 8.14 m RMS), and the dual-frequency
  /// ionosphere with their inter-signal corrections fits the data better with
  /// the opposite sign of the ISC term than IS-GPS-200 30.3.3.3.1.1 gives;
  /// until that is understood they stay out of the default solution.
  bool gps_cnav = false;
};

/// The healthy ephemeris of the satellite whose toe is nearest t within its
/// age limit, or nullptr.
const Ephemeris* select_ephemeris(const std::vector<Ephemeris>& ephemerides, char system, int prn, const GpsTime& t,
                                  const EphemerisSelection& options = EphemerisSelection());

/// The satellite's record that fits (a message kind, a health rule: the caller's) whose toe is nearest t, within
/// max_age_s, or nullptr; for the checks that need one message's clock or group delays.
const Ephemeris* nearest_record(const std::vector<Ephemeris>& ephemerides, char system, int prn, const GpsTime& t,
                                double max_age_s, const std::function<bool(const Ephemeris&)>& fits);

/// Why a record decoded from a broadcast message cannot be an orbit, or
/// nullptr: sqrt(A) outside [4000, 7000] m^1/2 (GPS 5153, Galileo 5440,
/// BeiDou MEO 5282, IGSO/GEO 6493), eccentricity outside [0, 0.5), toe or
/// transmission time not a time of week, a value not finite.
const char* broadcast_record_problem(const Ephemeris& eph);

/// True when the broadcast health allows use of the single-frequency signal
/// (GPS/QZSS/BeiDou: 0; GPS CNAV: the L1 health bit 0; Galileo: E1-B data
/// validity and signal health bits 0, F/NAV-only records: the E5a bits).
bool is_healthy(const Ephemeris& eph);

}  // namespace wns::gnss
