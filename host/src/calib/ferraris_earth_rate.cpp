#include "calib/ferraris_earth_rate.hpp"

#include <Eigen/LU>
#include <cmath>

#include "io/errors.hpp"
#include "model/earth.hpp"

namespace imucal::host::calib {

FerrarisParams ferraris_without_earth_rate(FerrarisSections s, double rate_hz, double gravity,
                                           double rotation_rad, double latitude_deg,
                                           const std::string& where) {
  const double omega_v = earth_rate_vertical(latitude_deg);
  FerrarisParams p = ferraris_closed_form(s, rate_hz, gravity, rotation_rad);
  const Eigen::Matrix3d ainv = p.accel_matrix.inverse();
  Eigen::Vector3d turn = Eigen::Vector3d::Constant(rotation_rad);
  for (int ax = 0; ax < 3; ++ax) {
    const int j = 6 + ax;
    const Eigen::Vector3d f = ainv * (s.mean.block<3, 1>(0, j) - p.accel_bias);
    const double along = f(ax) / f.norm();
    if (!(std::abs(along) >= std::cos(30.0 * kDegToRad))) {
      throw InputError(
          where + ": ferraris with a latitude: the " + std::string(1, "xyz"[ax]) +
          "_rot section's turn axis is " +
          std::to_string(int(std::lround(std::acos(std::min(1.0, std::abs(along))) / kDegToRad))) +
          " deg from vertical, so its Earth rate depends on the unknown heading: drop --latitude "
          "(the Earth's rate is then ignored, as the peer does) or turn about a vertical axis");
    }
    turn(ax) = rotation_rad + (along > 0 ? 1.0 : -1.0) * omega_v * section_duration(s, j, rate_hz);
  }
  const FerrarisSections measured = s;
  for (int pass = 0; pass < 2; ++pass) {
    s = measured;
    for (int j = 0; j < 6; ++j) {
      const double sign = j % 2 == 0 ? 1.0 : -1.0;
      s.mean.block<3, 1>(3, j) -= sign * omega_v * p.gyro_matrix.col(j / 2);
    }
    p = ferraris_closed_form(s, rate_hz, gravity, 1.0);  // M_g = W: divided per column below
    for (int ax = 0; ax < 3; ++ax) p.gyro_matrix.col(ax) /= turn(ax);
  }
  return p;
}

}  // namespace imucal::host::calib
