#include "protocol/pose_attitude.hpp"

#include <cmath>

#include "io/units.hpp"
#include "model/earth.hpp"

namespace imucal::host::protocol {

Eigen::Quaterniond pose_attitude(const calib::SegmentLabel& pose, double heading_rad) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const double s = double(pose.sign);
  if (pose.axis == 2 && pose.sign < 0) q = Eigen::Quaterniond(AngleAxisd(kPi, Vector3d::UnitX()));
  if (pose.axis == 0) q = Eigen::Quaterniond(AngleAxisd(-s * kPi / 2, Vector3d::UnitY()));
  if (pose.axis == 1) q = Eigen::Quaterniond(AngleAxisd(s * kPi / 2, Vector3d::UnitX()));
  return Eigen::Quaterniond(AngleAxisd(heading_rad, Vector3d::UnitZ())) * q;
}

Eigen::Vector3d earth_rate_enu(double latitude_deg) {
  const double lat = latitude_deg * kDegToRad;
  return kEarthRateRadPerS * Eigen::Vector3d(0.0, std::cos(lat), std::sin(lat));
}

}  // namespace imucal::host::protocol
