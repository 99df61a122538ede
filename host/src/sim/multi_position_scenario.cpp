#include "sim/multi_position_scenario.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "io/channels.hpp"
#include "sim/deterministic_errors.hpp"
#include "sim/gaussian_rng.hpp"
#include "sim/noise.hpp"

namespace imucal::host::sim {
namespace {

double quantise(double v, double lsb, double range) {
  if (lsb > 0) v = std::round(v / lsb) * lsb;
  if (range > 0) v = std::max(-range, std::min(range, v));
  return v;
}

// Orientations: body up-vector directions (cardinal, then random), each with a random yaw.
std::vector<Eigen::Quaterniond> orientations(int n, std::uint64_t seed) {
  GaussianRng rng(seed, 7);
  std::vector<Eigen::Quaterniond> q;
  const Eigen::Vector3d up_n(0, 0, 1);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d up_b;
    if (i < 6) {
      up_b = Eigen::Vector3d::Zero();
      up_b(i / 2) = i % 2 ? -1.0 : 1.0;
    } else {
      // One draw a statement: the order of a call's arguments is unspecified (gcc evaluated the
      // former Vector3d(rng.normal(), rng.normal(), rng.normal()) right to left, clang left to
      // right: one seed, two pose sets). z, y, x is gcc's order, so its realisations are unchanged.
      const double z = rng.normal();
      const double y = rng.normal();
      const double x = rng.normal();
      up_b = Eigen::Vector3d(x, y, z).normalized();
    }
    // q_nb maps body to nav: q_nb * up_b = up_n, then a yaw about Up.
    const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(up_b, up_n);
    const double yaw = 2 * M_PI * rng.uniform_open();
    q.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, up_n)) * tilt);
  }
  return q;
}

}  // namespace

Recording simulate_multi_position(const ImuSpec& spec, std::uint64_t seed, const MultiPositionScenario& opt) {
  const double rate = spec.rate_hz, g = spec.gravity();
  std::vector<Eigen::Vector3d> w_true, f_true;
  auto emit = [&](const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& w_b) {
    w_true.push_back(w_b);
    f_true.push_back(q_nb.conjugate() * Eigen::Vector3d(0, 0, g));
  };
  const auto qs = orientations(opt.poses + 1, seed);
  Eigen::Quaterniond q = qs[0];
  for (long k = 0; k < std::lround(opt.init_static_s * rate); ++k) emit(q, Eigen::Vector3d::Zero());
  for (std::size_t i = 1; i < qs.size(); ++i) {
    const Eigen::AngleAxisd d(q.conjugate() * qs[i]);  // body-frame rotation from pose i-1 to i
    const long m = std::lround(opt.turn_s * rate);
    const double big_t = opt.turn_s;
    const double angle = d.angle() + 2 * M_PI * opt.extra_turns;
    for (long k = 0; k < m; ++k) {
      const double t = double(k) / rate;
      const double theta = angle / big_t * (t - big_t / (2 * M_PI) * std::sin(2 * M_PI * t / big_t));
      const double rate_now = angle / big_t * (1 - std::cos(2 * M_PI * t / big_t));
      emit(q * Eigen::Quaterniond(Eigen::AngleAxisd(theta, d.axis())), d.axis() * rate_now);
    }
    q = qs[i];
    for (long k = 0; k < std::lround(opt.hold_s * rate); ++k) emit(q, Eigen::Vector3d::Zero());
  }
  const std::size_t n = w_true.size();
  std::vector<AxisNoise> gn, an;
  for (int i = 0; i < 3; ++i) {
    gn.emplace_back(spec.gyro.noise(), rate, seed, 300 + 10 * i);
    an.emplace_back(spec.accel.noise(), rate, seed, 400 + 10 * i);
  }
  // M w + G f + b, and the temperature and quadratic terms when the spec has them (deterministic_errors.hpp).
  const DeterministicErrors model(spec);
  Recording rec;
  rec.source = "simulate:multi-position";
  rec.column_order = time_and_sensor_columns();
  for (const char* c : kTruthColumns) rec.column_order.push_back(c);
  for (const auto& c : rec.column_order) rec.numeric[c].reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    rec.numeric["t"].push_back(double(k) / rate);
    double yg[3], ya[3];
    model.output(w_true[k].data(), f_true[k].data(), spec.temperature.at(double(k) / rate), yg, ya);
    for (int i = 0; i < 3; ++i) {
      if (opt.noise) {
        yg[i] = quantise(yg[i] + gn[i].next(), spec.gyro.lsb(), spec.gyro.range);
        ya[i] = quantise(ya[i] + an[i].next(), spec.accel.lsb(), spec.accel.range);
      }
      rec.numeric[kSensorColumns[i]].push_back(yg[i]);
      rec.numeric[kSensorColumns[3 + i]].push_back(ya[i]);
      rec.numeric[kTruthColumns[i]].push_back(w_true[k](i));
      rec.numeric[kTruthColumns[3 + i]].push_back(f_true[k](i));
    }
    rec.line.push_back(k + 1);
  }
  rec.metadata["scenario"] = "multi-position";
  rec.metadata["init_static_s"] = format_number(opt.init_static_s);
  rec.metadata["gravity_m_s2"] = format_number(g);
  rec.metadata["sensor_id"] = spec.sensor_id;
  rec.metadata["gyro_units"] = "rad/s";
  rec.metadata["accel_units"] = "m/s2";
  return rec;
}

}  // namespace imucal::host::sim
