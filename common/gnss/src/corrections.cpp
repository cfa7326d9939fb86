#include "wns/gnss/corrections.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double klobuchar_obliquity(double elevation_rad) {
  // IS-GPS-200 Figure 20-4: F = 1 + 16 (0.53 - E)^3, E in semicircles.
  const double e = elevation_rad / kPi;
  const double d = 0.53 - e;
  return 1.0 + 16.0 * d * d * d;
}

double klobuchar_earth_angle_sc(double elevation_rad) {
  // IS-GPS-200 Figure 20-4: psi = 0.0137 / (E + 0.11) - 0.022 semicircles, E in semicircles.
  return 0.0137 / (elevation_rad / kPi + 0.11) - 0.022;
}

PiercePointOffset klobuchar_pierce_offset(double azimuth_rad, double elevation_rad) {
  // The arc psi on a sphere of the Earth's mean radius, along the azimuth.
  constexpr double kMeanRadius_km = 6371.0;
  const double d_km = klobuchar_earth_angle_sc(elevation_rad) * kPi * kMeanRadius_km;
  return PiercePointOffset{d_km * std::cos(azimuth_rad), d_km * std::sin(azimuth_rad)};
}

double klobuchar_delay_m(const KlobucharParameters& p, const wns::nav::Geodetic& user, double azimuth_rad,
                         double elevation_rad, double gps_tow_s) {
  // Angles in semicircles as in IS-GPS-200 Figure 20-4.
  const double phi_u = user.lat_rad / kPi;
  const double lambda_u = user.lon_rad / kPi;
  const double psi = klobuchar_earth_angle_sc(elevation_rad);  // Earth-centred angle
  double phi_i = phi_u + psi * std::cos(azimuth_rad);          // sub-ionospheric latitude
  if (phi_i > 0.416) phi_i = 0.416;
  if (phi_i < -0.416) phi_i = -0.416;
  const double lambda_i = lambda_u + psi * std::sin(azimuth_rad) / std::cos(phi_i * kPi);
  const double phi_m = phi_i + 0.064 * std::cos((lambda_i - 1.617) * kPi);  // geomagnetic latitude
  double t = 4.32e4 * lambda_i + gps_tow_s;                                 // local time
  t = std::fmod(t, 86400.0);
  if (t < 0.0) t += 86400.0;
  const double f = klobuchar_obliquity(elevation_rad);
  // AMP = sum alpha_n phi_m^n and PER = sum beta_n phi_m^n, in Horner's form.
  double amp = p.alpha[3];
  double per = p.beta[3];
  for (int n = 2; n >= 0; --n) {
    amp = amp * phi_m + p.alpha[static_cast<std::size_t>(n)];
    per = per * phi_m + p.beta[static_cast<std::size_t>(n)];
  }
  if (amp < 0.0) amp = 0.0;
  if (per < 72000.0) per = 72000.0;
  const double x = 2.0 * kPi * (t - 50400.0) / per;  // phase, rad
  const double t_iono = std::abs(x) < 1.57 ? f * (5e-9 + amp * (1.0 - x * x / 2.0 + x * x * x * x / 24.0)) : f * 5e-9;
  return nav::kSpeedOfLight_mps * t_iono;
}

Atmosphere standard_atmosphere(double height_m, double relative_humidity) {
  Atmosphere a;
  a.pressure_hpa = 1013.25 * std::pow(1.0 - 2.2557e-5 * height_m, 5.2568);
  a.temperature_k = 15.0 - 6.5e-3 * height_m + 273.15;
  // Saturation vapour pressure (Magnus-type form over water), hPa.
  const double t_c = a.temperature_k - 273.15;
  a.water_vapour_hpa = relative_humidity * 6.108 * std::exp(17.15 * t_c / (t_c + 234.7));
  return a;
}

ZenithDelay saastamoinen_zenith_m(const Atmosphere& a, double lat_rad, double height_m) {
  // Saastamoinen (1972): ZHD = 0.0022768 P / (1 - 0.00266 cos 2phi - 0.00028 H_km),
  // ZWD = 0.002277 (1255 / T + 0.05) e.
  ZenithDelay z;
  z.hydrostatic_m = 0.0022768 * a.pressure_hpa / (1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * height_m / 1e3);
  z.wet_m = 0.002277 * (1255.0 / a.temperature_k + 0.05) * a.water_vapour_hpa;
  return z;
}

double tropo_mapping(double elevation_rad) {
  const double s = std::sin(elevation_rad);
  return 1.001 / std::sqrt(0.002001 + s * s);
}

double troposphere_delay_m(const wns::nav::Geodetic& user, double elevation_rad) {
  if (user.height_m < -500.0 || user.height_m > 11000.0 || elevation_rad <= 0.0) return 0.0;
  const ZenithDelay z = saastamoinen_zenith_m(standard_atmosphere(user.height_m), user.lat_rad, user.height_m);
  return (z.hydrostatic_m + z.wet_m) * tropo_mapping(elevation_rad);
}

double pseudorange_variance_m2(const WeightModel& w, char system, double elevation_rad, double cn0_dbhz, double ura_m,
                               double iono_m, double tropo_mapping_value) {
  const double s = std::sin(elevation_rad);
  const double a2 = w.code_sigma_zenith_m * w.code_sigma_zenith_m;
  double var = a2 + a2 / (s * s);
  if (cn0_dbhz > 0.0 && cn0_dbhz < w.cn0_reference_dbhz)
    var *= std::pow(10.0, (w.cn0_reference_dbhz - cn0_dbhz) / 10.0);
  const double f = system == 'E' ? w.system_factor_gal : system == 'C' ? w.system_factor_bds : 1.0;
  var *= f * f;
  var += ura_m * ura_m;
  var += (w.iono_fraction * iono_m) * (w.iono_fraction * iono_m);
  const double tv = w.tropo_sigma_zenith_m * tropo_mapping_value;
  var += tv * tv;
  return var;
}

}  // namespace wns::gnss
