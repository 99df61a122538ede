#include "sim/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/errors.hpp"

namespace imucal::host::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
const Eigen::Vector3d kUp(0.0, 0.0, 1.0);

Eigen::Quaterniond rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

double wrap_pi(double a) {  // (-pi, pi]
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

double sum_sines(const std::vector<Sinusoid>& terms, double t) {
  double v = 0.0;
  for (const auto& s : terms) v += s.amp * std::sin(kTwoPi * s.freq_hz * t + s.phase_rad);
  return v;
}

// Smooth 0 -> 1 -> 1 -> 0 envelope with zero slope at the ends of each fade.
double envelope(double t, double total, double fade) {
  if (fade <= 0.0) return 1.0;
  auto s = [](double u) { return u - std::sin(kTwoPi * u) / kTwoPi; };
  if (t < fade) return s(t / fade);
  if (t > total - fade) return s(std::max(0.0, total - t) / fade);
  return 1.0;
}

struct Tip {
  int axis;  // 0: rig x, 1: rig y
  double angle;
};

// q_rel (rig frame) as one to three tips about the rig's horizontal x / y axes, fewest degrees.
std::vector<Tip> horizontal_tips(const Eigen::Quaterniond& q_rel) {
  const Eigen::Matrix3d r = q_rel.toRotationMatrix();
  std::vector<std::vector<Tip>> candidates;
  for (int first : {0, 1}) {
    const int second = 1 - first;
    const Eigen::Vector3d e = r.eulerAngles(first, second, first);  // R = R_f(e0) R_s(e1) R_f(e2)
    std::vector<Tip> tips;
    for (const Tip& t : {Tip{first, wrap_pi(e(2))}, Tip{second, wrap_pi(e(1))}, Tip{first, wrap_pi(e(0))}}) {
      if (std::abs(t.angle) > 1e-12) tips.push_back(t);
    }
    Eigen::Quaterniond check = Eigen::Quaterniond::Identity();
    for (const Tip& t : tips) check = rot(t.angle, Eigen::Vector3d::Unit(t.axis)) * check;
    if (check.angularDistance(q_rel) < 1e-9) candidates.push_back(tips);
  }
  if (candidates.empty())
    throw std::logic_error("simulator: no horizontal-tip decomposition of a pose change");
  std::size_t best = 0;
  double best_cost = 1e300;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    double cost = 0.0;
    for (const Tip& t : candidates[i]) cost += std::abs(t.angle);
    if (cost < best_cost - 1e-12) {
      best_cost = cost;
      best = i;
    }
  }
  return candidates[best];
}

}  // namespace

Eigen::Quaterniond pose_quaternion(Pose p) {
  switch (p) {
    case Pose::kZUp: return Eigen::Quaterniond::Identity();
    case Pose::kZDown: return rot(kPi, Eigen::Vector3d::UnitX());
    case Pose::kXUp: return rot(-kPi / 2, Eigen::Vector3d::UnitY());
    case Pose::kXDown: return rot(kPi / 2, Eigen::Vector3d::UnitY());
    case Pose::kYUp: return rot(kPi / 2, Eigen::Vector3d::UnitX());
    case Pose::kYDown: return rot(-kPi / 2, Eigen::Vector3d::UnitX());
  }
  return Eigen::Quaterniond::Identity();
}

std::string pose_label(Pose p) {
  static const char* names[] = {"z_up", "z_down", "x_up", "x_down", "y_up", "y_down"};
  return names[static_cast<int>(p)];
}

MotionEngine::MotionEngine(double rate_hz, double gravity, const Eigen::Vector3d& earth_rate_n,
                           double heading_rad, Pose start)
    : rate_hz_(rate_hz),
      gravity_(gravity),
      earth_n_(earth_rate_n),
      rig_heading_(heading_rad),
      q_(rot(heading_rad, kUp) * pose_quaternion(start)),
      heading_(heading_rad) {}

std::size_t MotionEngine::count(double seconds) const {
  if (!(seconds * rate_hz_ < 1e15)) {  // also NaN; llround would overflow beyond 9.2e18
    char what[96];
    std::snprintf(what, sizeof what, "%g s at %g Hz", seconds, rate_hz_);
    throw InputError(std::string("simulate: a motion of ") + what +
                     " has more than 1e15 samples: shorten --duration or --duration-scale");
  }
  const double n = std::llround(seconds * rate_hz_);
  return n < 1 ? 1 : static_cast<std::size_t>(n);
}

void MotionEngine::emit(const Eigen::Quaterniond& q, const Eigen::Vector3d& w_nb_b,
                        const Eigen::Vector3d& a_n, double heading, const std::string& label) {
  const Eigen::Matrix3d r_bn = q.toRotationMatrix().transpose();
  const Eigen::Vector3d w = w_nb_b + r_bn * earth_n_;
  const Eigen::Vector3d f = r_bn * (Eigen::Vector3d(0.0, 0.0, gravity_) + a_n);
  if (sink_) {
    sink_(TruthSample{{w(0), w(1), w(2)}, {f(0), f(1), f(2)}, heading, &label});
    return;
  }
  track_.wx.push_back(w(0));
  track_.wy.push_back(w(1));
  track_.wz.push_back(w(2));
  track_.fx.push_back(f(0));
  track_.fy.push_back(f(1));
  track_.fz.push_back(f(2));
  track_.heading.push_back(heading);
  track_.label.push_back(label);
}

void MotionEngine::rotate_about(const Eigen::Vector3d& axis_n, Profile profile, double a, double b,
                                double seconds, const std::string& label, double dither, double dither_hz) {
  const std::size_t n = count(seconds);
  const double T = static_cast<double>(n) / rate_hz_;
  const double up = axis_n.dot(kUp);
  auto angle_rate = [&](double t, double& angle, double& rate) {
    const double u = t / T;
    const double c = std::cos(kTwoPi * u), s = std::sin(kTwoPi * u);
    if (profile == Profile::kBump) {
      angle = a * (u - s / kTwoPi);
      rate = a / T * (1.0 - c);
    } else {
      angle = a * t + (b - a) * T * (0.5 * u * u + (c - 1.0) / (kTwoPi * kTwoPi));
      rate = a + (b - a) * (u - s / kTwoPi);
    }
    if (dither != 0.0) {  // square wave +-1 and its integral, a triangle of peak 1 / (2 f)
      const double phase = t * dither_hz - std::floor(t * dither_hz);
      rate += a * dither * (phase < 0.5 ? 1.0 : -1.0);
      angle += a * dither * (phase < 0.5 ? phase : 1.0 - phase) / dither_hz;
    }
  };
  const Eigen::Quaterniond q0 = q_;
  const double h0 = heading_;
  samples_ += n;
  for (std::size_t i = 0; i < n && !count_only_; ++i) {
    const double t = static_cast<double>(i) / rate_hz_;
    double angle, rate;
    angle_rate(t, angle, rate);
    const Eigen::Quaterniond q = rot(angle, axis_n) * q0;
    emit(q, q.conjugate() * (axis_n * rate), Eigen::Vector3d::Zero(), h0 + angle * up, label);
  }
  double total = profile == Profile::kBump ? a : 0.5 * (a + b) * T;
  if (dither != 0.0) {
    double rate;
    angle_rate(T, total, rate);
  }
  q_ = (rot(total, axis_n) * q0).normalized();
  heading_ = h0 + total * up;
}

void MotionEngine::hold(double seconds, const std::string& label) {
  rotate_about(kUp, Profile::kRamp, 0.0, 0.0, seconds, label);
}

void MotionEngine::turn(double angle, double seconds, const std::string& label) {
  rotate_about(kUp, Profile::kBump, angle, 0.0, seconds, label);
}

void MotionEngine::ramp_rate(double w0, double w1, double seconds, const std::string& label) {
  rotate_about(kUp, Profile::kRamp, w0, w1, seconds, label);
}

void MotionEngine::dithered_hold(double w, double seconds, const std::string& label, double d, double f_hz,
                                 int axis) {
  const Eigen::Vector3d axis_n = axis < 0 ? kUp : Eigen::Vector3d(q_ * Eigen::Vector3d::Unit(axis));
  rotate_about(axis_n, Profile::kRamp, w, w, seconds, label, d, f_hz);
}

void MotionEngine::spin_about_body(int axis, double w0, double w1, double seconds, const std::string& label) {
  const Eigen::Vector3d axis_n = q_ * Eigen::Vector3d::Unit(axis);
  rotate_about(axis_n, Profile::kRamp, w0, w1, seconds, label);
}

void MotionEngine::slow_tip(const Eigen::Vector3d& axis_n, double angle) {
  const double ramp_s = 1.0;
  const std::size_t n_ramp = count(ramp_s);
  const double t_ramp = static_cast<double>(n_ramp) / rate_hz_;
  const double t_const_wanted = std::max(0.0, std::abs(angle) / tilt_rate_ - t_ramp);
  const auto n_const = static_cast<std::size_t>(std::llround(t_const_wanted * rate_hz_));
  const double t_const = static_cast<double>(n_const) / rate_hz_;
  const double w = angle / (t_const + t_ramp);  // the two ramps turn 0.5 w t_ramp each
  rotate_about(axis_n, Profile::kRamp, 0.0, w, t_ramp, "");
  if (n_const > 0) rotate_about(axis_n, Profile::kRamp, w, w, t_const, "");
  rotate_about(axis_n, Profile::kRamp, w, 0.0, t_ramp, "");
}

void MotionEngine::move_to(Pose p) {
  const Eigen::Quaterniond yaw = rot(rig_heading_, kUp);
  const Eigen::Quaterniond target = yaw * pose_quaternion(p);
  const Eigen::Quaterniond rel_rig = yaw.conjugate() * (target * q_.conjugate()) * yaw;
  if (rel_rig.angularDistance(Eigen::Quaterniond::Identity()) < 1e-12) {
    q_ = target;
    return;
  }
  for (const Tip& tip : horizontal_tips(rel_rig)) {
    const Eigen::Vector3d axis_n = yaw * Eigen::Vector3d::Unit(tip.axis);
    if (tilt_rate_ > 0.0) {
      slow_tip(axis_n, tip.angle);
    } else {
      rotate_about(axis_n, Profile::kBump, tip.angle, 0.0, 2.0 + 4.0 * std::abs(tip.angle) / kPi, "");
    }
  }
  q_ = target;  // removes rounding; the tips end there to ~1e-15 rad
}

void MotionEngine::dynamic(const DynamicMotion& m, double seconds, const std::string& label) {
  const std::size_t n = count(seconds);
  samples_ += n;
  if (count_only_) return;
  const double T = static_cast<double>(n) / rate_hz_;
  auto w_at = [&](double t) {
    const double e = envelope(t, T, m.envelope_s);
    return Eigen::Vector3d(e * sum_sines(m.rate_b[0], t), e * sum_sines(m.rate_b[1], t),
                           e * sum_sines(m.rate_b[2], t));
  };
  auto a_at = [&](double t) {
    const double e = envelope(t, T, m.envelope_s);
    return Eigen::Vector3d(e * sum_sines(m.accel_n[0], t), e * sum_sines(m.accel_n[1], t),
                           e * sum_sines(m.accel_n[2], t));
  };
  // State x = (q_nb coefficients, heading); x' = (q (x) [0, w] / 2, Up . (q w q*)).
  using State = Eigen::Matrix<double, 5, 1>;
  auto deriv = [&](const State& x, double t) {
    const Eigen::Quaterniond q(x(3), x(0), x(1), x(2));
    const Eigen::Vector3d w = w_at(t);
    const Eigen::Quaterniond dq = q * Eigen::Quaterniond(0.0, w(0), w(1), w(2));
    State d;
    d << 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z(), 0.5 * dq.w(), kUp.dot(q.normalized() * w);
    return d;
  };
  State x;
  x << q_.x(), q_.y(), q_.z(), q_.w(), heading_;
  const double dt = 1.0 / rate_hz_;
  const double h = dt / m.substeps;
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Eigen::Quaterniond q = Eigen::Quaterniond(x(3), x(0), x(1), x(2)).normalized();
    if (i == n) {
      q_ = q;
      heading_ = x(4);
      break;
    }
    emit(q, w_at(t), a_at(t), x(4), label);
    for (int s = 0; s < m.substeps; ++s) {
      const double ts = t + s * h;
      const State k1 = deriv(x, ts);
      const State k2 = deriv(x + 0.5 * h * k1, ts + 0.5 * h);
      const State k3 = deriv(x + 0.5 * h * k2, ts + 0.5 * h);
      const State k4 = deriv(x + h * k3, ts + h);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      x.head<4>().normalize();
    }
  }
}

}  // namespace imucal::host::sim
