// The filter's error state: named indices and fixed-size types (model.md, eq. 16).
//
// Sign convention: every state is "nominal (WNS) minus truth", so that the
// pseudorange innovation z = rho_WNS - rho_GPS = H x + v (eq. 29) and a
// correction subtracts the estimate from the nominal. The gyro bias state is
// the residual bias the WNS has not compensated yet (true bias minus the
// compensated one), so that dpsi' = eps_z (eq. 9); its correction adds.
#pragma once

#include <Eigen/Core>

namespace wns::nav {

enum Idx : int {
  kDn = 0,   ///< moved-distance error north, m
  kDe = 1,   ///< moved-distance error east, m
  kVn = 2,   ///< velocity error north, m/s
  kVe = 3,   ///< velocity error east, m/s
  kPsi = 4,  ///< heading error, rad
  kL = 5,    ///< step length error, m
  kEps = 6,  ///< residual gyro z bias, rad/s
  kCb = 7,   ///< receiver clock bias error, m
  kCd = 8,   ///< receiver clock drift error, m/s
  kStateSize = 9
};

constexpr int kMaxSatellites = 32;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec9 = Eigen::Matrix<double, kStateSize, 1>;
using Mat9 = Eigen::Matrix<double, kStateSize, kStateSize>;
using Mat2 = Eigen::Matrix2d;
/// A row-per-measurement Jacobian that never allocates beyond kMaxSatellites rows.
using MatH = Eigen::Matrix<double, Eigen::Dynamic, kStateSize, Eigen::RowMajor, kMaxSatellites, kStateSize>;
using VecZ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSatellites, 1>;
using MatZ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSatellites, kMaxSatellites>;
using MatK = Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kMaxSatellites>;

}  // namespace wns::nav
