// The attitude of a static pose at a rig heading, in the simulator's convention (sim/motion.hpp):
//   q_nb = Rz(heading) q_pose, n = ENU, heading right-handed about Up (ccw from above);
//   q_pose: z_up = I, z_down = Rx(180), x_up = Ry(-90), x_down = Ry(90), y_up = Rx(90), y_down = Rx(-90)
// (at heading 0, z_up has body x East and y North). The truth of a pose (rad/s, m/s^2):
//   w_ib^b = R_bn Omega [0, cos lat, sin lat]     f^b = R_bn [0, 0, g]      R_bn = R(q_nb)^T
#pragma once

#include <Eigen/Geometry>

#include "calib/segments.hpp"

namespace imucal::host::protocol {

Eigen::Quaterniond pose_attitude(const calib::SegmentLabel& pose, double heading_rad);
// Omega [0, cos lat, sin lat], rad/s.
Eigen::Vector3d earth_rate_enu(double latitude_deg);

}  // namespace imucal::host::protocol
