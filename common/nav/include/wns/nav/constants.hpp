// Physical constants, the one place they are defined.
#pragma once

namespace wns::nav {

constexpr double kSpeedOfLight_mps = 299792458.0;
constexpr double kEarthRotation_radps = 7.2921151467e-5;  ///< WGS-84 / IS-GPS-200
/// pi as the GNSS interface documents define it for their semicircle fields
/// (IS-GPS-200 20.3.3.4.3.1 and 30.3.3.1.3, Galileo OS SIS ICD 5.1.1,
/// BDS-SIS-ICD 5.2.4.10): the value the satellites' parameters were scaled with.
constexpr double kGnssIcdPi = 3.1415926535898;

}  // namespace wns::nav
