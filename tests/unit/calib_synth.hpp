// Synthetic calibration recordings for the calib tests, built in the test (no simulator):
// holds (x_up .. z_down, static) and turntable rotations (rot_a_ccw / rot_a_cw at +-K about body
// axis a, held vertical), separated by transitions (a ramp plus a tumble bump, label empty).
// True inputs: f = g u_b, w = r K e_a + Omega (sin(lat) u_b + cos(lat) n_b(t)), u_b / n_b the up /
// north directions in the body frame (north rotating during a rotation). Measured = M x + b + noise.
// Units: s, rad/s, m/s^2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "calib/segments.hpp"
#include "io/recording.hpp"
#include "model/earth.hpp"

namespace calib_synth {

using imucal::host::Recording;

struct Truth {
  Eigen::Matrix3d gyro_m, accel_m;
  Eigen::Vector3d gyro_b, accel_b;
};

// Roughly the Xsens MTi-G-710 budget of thesis Table 5.1 (700 deg/h, 5000 ug, 0.15 % / 1 %) plus
// non-orthogonality of a few mrad.
inline Truth default_truth() {
  Truth t;
  t.gyro_m << 1.0015, 0.0021, -0.0013, -0.0017, 0.9988, 0.0024, 0.0011, -0.0019, 1.0012;
  t.accel_m << 1.0100, -0.0032, 0.0018, 0.0027, 0.9905, -0.0021, -0.0014, 0.0030, 1.0060;
  t.gyro_b << 3.39e-3, -2.1e-3, 1.7e-3;
  t.accel_b << 0.049, -0.031, 0.042;
  return t;
}

struct Options {
  double rate_hz = 100.0;
  double hold_s = 20.0;
  double transition_s = 3.0;
  double latitude_deg = 90.0;  // pole: the Earth rate is all vertical
  bool earth = true;           // include the Earth's rate in the truth
  double gravity = imucal::host::normal_gravity(90.0);
  double rate_ref = 1.0;     // K, rad/s
  double rate_actual = 1.0;  // what the table really turns at
  double gyro_noise = 0.0;   // per-sample std, rad/s
  double accel_noise = 0.0;  // m/s^2
  double heading_rad = 0.4;
  int rot_up_sign[3] = {1, -1, 1};  // which way each rotation axis points (x up, y down, z up)
  bool labels = true;
  std::vector<std::string> poses = {"x_up",      "x_down",   "y_up",      "y_down",
                                    "z_up",      "z_down",   "rot_x_ccw", "rot_x_cw",
                                    "rot_y_ccw", "rot_y_cw", "rot_z_ccw", "rot_z_cw"};
  unsigned seed = 1;
};

struct Input {
  Eigen::Vector3d w, f;
};

// True input at time tau into a hold of the given label.
inline Input hold_input(const imucal::host::calib::SegmentLabel& l, double tau, const Options& o) {
  using imucal::host::calib::Motion;
  const int a = l.axis;
  const int s = l.motion == Motion::kStatic ? l.sign : o.rot_up_sign[a];
  const Eigen::Vector3d up = s * Eigen::Vector3d::Unit(a);
  const Eigen::Vector3d p = Eigen::Vector3d::Unit((a + 1) % 3);
  double theta = o.heading_rad;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (l.motion == Motion::kRate) {
    w = l.sign * o.rate_actual * Eigen::Vector3d::Unit(a);
    theta -= l.sign * o.rate_actual * tau * s;  // north seen from the turning body
  }
  const Eigen::Vector3d north = Eigen::AngleAxisd(theta, up) * p;
  if (o.earth) {
    const double lat = o.latitude_deg * imucal::host::kDegToRad;
    w += imucal::host::kEarthRateRadPerS * (std::sin(lat) * up + std::cos(lat) * north);
  }
  return {w, o.gravity * up};
}

inline Recording make_recording(const Truth& tr, const Options& o,
                                const std::string& source = "synthetic.csv") {
  Recording rec;
  rec.source = source;
  rec.column_order = {"t", "gx", "gy", "gz", "ax", "ay", "az"};
  if (o.labels) rec.column_order.push_back("label");
  std::vector<double> cols[7];
  std::vector<std::string> labels;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double dt = 1.0 / o.rate_hz;
  const auto n_hold = static_cast<std::size_t>(std::lround(o.hold_s * o.rate_hz));
  const auto n_tr = static_cast<std::size_t>(std::lround(o.transition_s * o.rate_hz));
  std::size_t k = 0;
  auto emit = [&](const Input& in, const std::string& label) {
    const Eigen::Vector3d g = tr.gyro_m * in.w + tr.gyro_b;
    const Eigen::Vector3d f = tr.accel_m * in.f + tr.accel_b;
    cols[0].push_back(double(k) * dt);
    for (int i = 0; i < 3; ++i) cols[1 + i].push_back(g(i) + o.gyro_noise * gauss(rng));
    for (int i = 0; i < 3; ++i) cols[4 + i].push_back(f(i) + o.accel_noise * gauss(rng));
    labels.push_back(label);
    rec.line.push_back(k + 2);
    ++k;
  };
  Input prev{Eigen::Vector3d::Zero(), o.gravity * Eigen::Vector3d::UnitZ()};
  for (std::size_t p = 0; p < o.poses.size(); ++p) {
    const auto label = *imucal::host::calib::parse_label(o.poses[p]);
    const Input start = hold_input(label, 0.0, o);
    for (std::size_t i = 0; i < n_tr; ++i) {  // transition: ramp + tumble bump
      const double u = double(i) / double(n_tr);
      const double bump = std::sin(imucal::host::kPi * u);
      Input in{(1 - u) * prev.w + u * start.w + 0.8 * bump * Eigen::Vector3d(1.0, -0.7, 0.5),
               (1 - u) * prev.f + u * start.f + 0.5 * o.gravity * bump * Eigen::Vector3d(0.6, 0.8, -0.3)};
      emit(in, "");
    }
    for (std::size_t i = 0; i < n_hold; ++i) emit(hold_input(label, double(i) * dt, o), o.poses[p]);
    prev = hold_input(label, double(n_hold) * dt, o);
  }
  const char* names[7] = {"t", "gx", "gy", "gz", "ax", "ay", "az"};
  for (int c = 0; c < 7; ++c) rec.numeric[names[c]] = cols[c];
  if (o.labels) rec.text["label"] = labels;
  return rec;
}

}  // namespace calib_synth
