// Atmosphere corrections and measurement weights for single-frequency code.
#pragma once

#include "wns/gnss/rinex_nav.hpp"

#include <wns/nav/geodesy.hpp>

namespace wns::gnss {

/// Klobuchar ionosphere delay on GPS L1 (IS-GPS-200 20.3.3.5.2.5), metres.
/// gps_tow_s: receiver time of week; azimuth from north toward east.
/// Scale by (f_L1 / f)^2 for other frequencies.
double klobuchar_delay_m(const KlobucharParameters& p, const wns::nav::Geodetic& user, double azimuth_rad,
                         double elevation_rad, double gps_tow_s);

/// The thin-shell obliquity factor of the Klobuchar model (IS-GPS-200 Figure
/// 20-4), slant over vertical delay at an elevation.
double klobuchar_obliquity(double elevation_rad);

/// The Earth-centred angle between the user and the ionospheric pierce point
/// of the Klobuchar model (IS-GPS-200 Figure 20-4), semicircles.
double klobuchar_earth_angle_sc(double elevation_rad);

/// Where the Klobuchar model's pierce point lies from the user, on the ground, km.
struct PiercePointOffset {
  double north_km = 0.0;
  double east_km = 0.0;
};
PiercePointOffset klobuchar_pierce_offset(double azimuth_rad, double elevation_rad);

/// Standard atmosphere at a height (Berg 1948, as used with Saastamoinen).
struct Atmosphere {
  double pressure_hpa = 1013.25;
  double temperature_k = 288.15;
  double water_vapour_hpa = 11.7;  ///< partial pressure of water vapour
};
/// relative_humidity in [0, 1]; the model holds from -500 m to 11 km.
Atmosphere standard_atmosphere(double height_m, double relative_humidity = 0.7);

/// Saastamoinen zenith delays (hydrostatic and wet), metres.
struct ZenithDelay {
  double hydrostatic_m = 0.0;
  double wet_m = 0.0;
};
ZenithDelay saastamoinen_zenith_m(const Atmosphere& a, double lat_rad, double height_m);

/// Black and Eisner (1984) mapping, m(el) = 1.001 / sqrt(0.002001 + sin^2 el) (RTCA DO-229).
double tropo_mapping(double elevation_rad);

/// Slant troposphere delay with the standard atmosphere at the user's height;
/// 0 outside the model's heights (-500 m to 11 km), where it is not defined.
double troposphere_delay_m(const wns::nav::Geodetic& user, double elevation_rad);

/// Code measurement variance model.
struct WeightModel {
  double code_sigma_zenith_m = 0.3;   ///< a and b of sigma^2 = a^2 + b^2 / sin^2(el)
  double cn0_reference_dbhz = 45.0;   ///< no C/N0 penalty at or above this
  double iono_fraction = 0.5;         ///< sigma of the broadcast ionosphere model as a fraction of its delay
  double tropo_sigma_zenith_m = 0.1;  ///< times the mapping function
  double system_factor_gal = 1.0;
  double system_factor_bds = 1.0;
};

/// sigma^2 of one pseudorange: elevation term, times 10^((cn0_ref - cn0)/10)
/// when C/N0 is known and below the reference, plus ephemeris (URA) and
/// atmosphere model variances.
double pseudorange_variance_m2(const WeightModel& w, char system, double elevation_rad, double cn0_dbhz, double ura_m,
                               double iono_m, double tropo_mapping_value);

}  // namespace wns::gnss
