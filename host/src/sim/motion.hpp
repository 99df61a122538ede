// Rig motion and the true inertial signals it produces, sample by sample (t_k = k / rate).
// Frames: n = local ENU (East, North, Up), b = IMU body; q_nb rotates body vectors into n
// (v_n = q_nb v_b), R_bn = R(q_nb)^T. The IMU sits at the rotation centre (no lever arm).
//   true rate           w_ib^b = w_nb^b + R_bn w_ie^n,   w_ie^n = Omega [0, cos lat, sin lat]
//   true specific force f^b    = R_bn ([0, 0, g] + a^n)   (a^n: linear acceleration, ENU)
//   heading                    = heading_0 + integral of Up . w_nb^n dt   (rad, unwrapped; for a
//                                z-up rig it is the yaw, right-handed about Up = ccw from above)
// Poses (z up at heading 0 = body x East, y North): z_up = I, z_down = Rx(180), x_up = Ry(-90),
// x_down = Ry(90), y_up = Rx(90), y_down = Rx(-90), each then yawed by the rig heading:
// q_nb = Rz(heading) q_pose. "x_up": the body x axis points up, the accelerometer x reads +g.
// Motions whose rotation axis is fixed in n are evaluated in closed form (q = Rot(axis, theta(t))
// q_0); the dynamic motion (body rates given as functions of time) is integrated with classical
// RK4 on the quaternion, several sub-steps per sample.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace imucal::host::sim {

enum class Pose { kZUp, kZDown, kXUp, kXDown, kYUp, kYDown };
Eigen::Quaterniond pose_quaternion(Pose p);  // q_pose (heading 0)
std::string pose_label(Pose p);              // "z_up", ...

// Per-sample truth, column-wise (what the recording's true_* columns hold).
struct TruthTrack {
  std::vector<double> wx, wy, wz;  // w_ib^b, rad/s
  std::vector<double> fx, fy, fz;  // f^b, m/s^2
  std::vector<double> heading;     // rad
  std::vector<std::string> label;
  std::size_t size() const { return wx.size(); }
};

// One sample of the truth, as a sink receives it (MotionEngine::set_sink): the row of TruthTrack.
struct TruthSample {
  double w[3];               // w_ib^b, rad/s
  double f[3];               // f^b, m/s^2
  double heading;            // rad
  const std::string* label;  // valid during the call only
};
using TruthSink = std::function<void(const TruthSample&)>;

// a(t) = sum_i amp_i sin(2 pi freq_i t + phase_i)
struct Sinusoid {
  double amp, freq_hz, phase_rad;
};
struct DynamicMotion {
  std::vector<Sinusoid> rate_b[3];   // body rates w_nb^b per axis, rad/s
  std::vector<Sinusoid> accel_n[3];  // linear acceleration per ENU axis, m/s^2
  double envelope_s = 5.0;           // smooth fade-in/out of all terms
  int substeps = 8;                  // RK4 steps per sample
};

class MotionEngine {
 public:
  MotionEngine(double rate_hz, double gravity, const Eigen::Vector3d& earth_rate_n, double heading_rad,
               Pose start);

  // Each call appends round(seconds * rate) samples (at least 1); the next call starts where it ended.
  void hold(double seconds, const std::string& label);
  // Tips about horizontal rig axes to `p` at the rig heading; smooth (zero rate at both ends),
  // 2 s + 4 s per 180 deg. Label empty. With set_tilt_rate(w > 0) each tip is instead a slow
  // trapezoid: 1 s smooth ramp to |w|, constant |w|, 1 s ramp down (the angle exact: w is
  // adjusted by the rounding of the constant part to whole samples).
  void move_to(Pose p);
  void set_tilt_rate(double rad_s) { tilt_rate_ = rad_s; }
  // Rate about the body axis `axis` (0 x, 1 y, 2 z) as it points now, fixed in n (a table whose
  // axis is that direction, e.g. horizontal), going smoothly from w0 to w1 (rad/s) in `seconds`.
  void spin_about_body(int axis, double w0, double w1, double seconds, const std::string& label);
  // Rotation about Up by `angle` (rad) with zero rate at both ends, in `seconds`. Label empty
  // unless given (a Ferraris rotation section).
  void turn(double angle, double seconds, const std::string& label = "");
  // Rate about Up going smoothly from w0 to w1 (rad/s) in `seconds`.
  void ramp_rate(double w0, double w1, double seconds, const std::string& label);
  // A hold at rate w about Up (or, axis >= 0, about that body axis as spin_about_body) whose
  // servo dithers: rate w (1 + d sq(f t)), sq a square wave of +-1 starting at +1 (t from the hold's
  // start), i.e. the rate alternates between w (1 + d) and w (1 - d) every 1 / (2 f) s.
  void dithered_hold(double w, double seconds, const std::string& label, double d, double f_hz,
                     int axis = -1);
  void dynamic(const DynamicMotion& m, double seconds, const std::string& label);

  // With a sink, every sample goes to it as it is made and track() stays empty (memory bounded
  // whatever the duration); without one (the default) samples are appended to track().
  void set_sink(TruthSink sink) { sink_ = std::move(sink); }
  // Count only: no sample is made or kept, samples() counts them (each motion's count is exact; the
  // attitude after dynamic() is left where it started, which changes no later count in scenarios.hpp).
  void set_count_only() { count_only_ = true; }
  std::size_t samples() const { return samples_; }
  TruthTrack& track() { return track_; }
  const Eigen::Quaterniond& attitude() const { return q_; }
  double heading() const { return heading_; }
  double rig_heading() const { return rig_heading_; }

 private:
  enum class Profile { kBump, kRamp };
  // Rotation about a fixed n-frame axis: kBump turns by a = angle with rate (a/T)(1 - cos 2 pi u);
  // kRamp has rate a + (b - a) s(u), s(u) = u - sin(2 pi u) / (2 pi), u = t / T.
  // dither d, f_hz (kRamp with a == b only): rate a (1 + d sq(f t)), angle a t + a d tri(f t) / f.
  void rotate_about(const Eigen::Vector3d& axis_n, Profile profile, double a, double b, double seconds,
                    const std::string& label, double dither = 0.0, double dither_hz = 0.0);
  void slow_tip(const Eigen::Vector3d& axis_n, double angle);
  void emit(const Eigen::Quaterniond& q, const Eigen::Vector3d& w_nb_b, const Eigen::Vector3d& a_n,
            double heading, const std::string& label);
  std::size_t count(double seconds) const;

  double rate_hz_, gravity_;
  Eigen::Vector3d earth_n_;
  double rig_heading_;
  Eigen::Quaterniond q_;
  double heading_;
  double tilt_rate_ = 0.0;
  TruthTrack track_;
  TruthSink sink_;
  bool count_only_ = false;
  std::size_t samples_ = 0;
};

}  // namespace imucal::host::sim
