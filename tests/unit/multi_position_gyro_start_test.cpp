// The gyro start-value scan (calib/multi_position_gyro_start.hpp) picks exactly the candidate the
// full scan picks: every candidate's motion_cost (multi_position_motions.hpp) computed, the least
// kept, the first on a tie, never a NaN or an infinite one (then C_g = identity). Motions built
// from known truth: C_g = s D (s = 2e-4 rad/s per unit, each of the 8 sign patterns D), constant
// rates about random axes over 20-60 samples at 100 Hz with jittered dt, raw y = C_g^-1 w + b0 plus
// a little noise; u_end = R^T u_start.
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "calib/multi_position_gyro_start.hpp"
#include "calib/multi_position_motions.hpp"
#include "draw_zyx.hpp"

// multi_position_motions.hpp brings ceres/rotation.h and with it glog's CHECK (abort, not counted):
// Catch's CHECK instead.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;
using calib::Motion;

namespace {

using imucal::testing::draw_zyx;  // draw_zyx.hpp: one draw a statement

// The full scan as the fit did it before the bounds (every candidate, strict <).
Eigen::Matrix3d full_scan(const std::vector<Motion>& motions, const Eigen::Vector3d& b0) {
  Eigen::Matrix3d best_c = Eigen::Matrix3d::Identity();
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Matrix3d& c : calib::gyro_start_candidates()) {
    const double cost = calib::motion_cost(motions, c, b0);
    if (cost < best) {
      best = cost;
      best_c = c;
    }
  }
  return best_c;
}

std::vector<Motion> simulated_motions(const Eigen::Matrix3d& c_true, const Eigen::Vector3d& b0,
                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Matrix3d c_inv = c_true.inverse();
  std::vector<Motion> out;
  Eigen::Vector3d g = draw_zyx(n, rng).normalized();
  for (int i = 0; i < 8; ++i) {
    Motion m;
    const Eigen::Vector3d axis = draw_zyx(n, rng).normalized();
    const int steps = 20 + int(40 * u(rng));
    const double speed = 0.5 + 2.0 * u(rng);  // rad/s; drawn before the sign, as gcc did
    const double rate = speed * (u(rng) < 0.5 ? -1 : 1);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int k = 0; k <= steps; ++k) {
      m.y.push_back(c_inv * (rate * axis) + b0 + 0.5 * draw_zyx(n, rng));
      if (k < steps) {
        const double dt = 0.01 * (1.0 + 0.02 * n(rng));
        m.dt.push_back(dt);
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(rate * dt, axis));
      }
    }
    m.u_start = g;
    m.u_end = q.toRotationMatrix().transpose() * g;
    g = m.u_end;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

TEST_CASE("gyro start scan: the same candidate as the full scan for every sign pattern",
          "[multi_position][gyro_start]") {
  const Eigen::Vector3d b0(32768.0, 32466.0, 32485.0);  // counts, like the Xsens MTi
  for (int signs = 0; signs < 8; ++signs) {
    const Eigen::Vector3d d(signs & 1 ? -1 : 1, signs & 2 ? -1 : 1, signs & 4 ? -1 : 1);
    const Eigen::Matrix3d c_true = 2e-4 * d.asDiagonal().toDenseMatrix();
    const std::vector<Motion> motions = simulated_motions(c_true, b0, 7u + unsigned(signs));
    const Eigen::Matrix3d fast = calib::gyro_scale_and_sign_start(motions, b0);
    const Eigen::Matrix3d full = full_scan(motions, b0);
    INFO("signs " << signs << "\nfast\n" << fast << "\nfull\n" << full);
    CHECK(fast == full);  // bit for bit
    // and it is the truth's sign pattern, at the truth's scale within one grid step (10^0.05)
    for (int i = 0; i < 3; ++i) {
      CHECK(fast(i, i) * d(i) > 0);
      CHECK(std::abs(std::log10(std::abs(fast(i, i)) / 2e-4)) <= 0.05);
    }
  }
}

TEST_CASE("gyro start scan: the same candidate as the full scan on motions that fit no candidate",
          "[multi_position][gyro_start]") {
  // Raw rates of pure noise and unrelated gravity directions: a rugged cost over the candidates,
  // many of them close, so that stopping the search early would pick a different one.
  const Eigen::Vector3d b0(100.0, -50.0, 20.0);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<Motion> motions = simulated_motions(Eigen::Matrix3d::Identity() * 1e-3, b0, seed);
    for (auto& m : motions) {
      for (auto& y : m.y) y = b0 + 300.0 * draw_zyx(n, rng);
      m.u_end = draw_zyx(n, rng).normalized();
    }
    const Eigen::Matrix3d fast = calib::gyro_scale_and_sign_start(motions, b0);
    const Eigen::Matrix3d full = full_scan(motions, b0);
    INFO("seed " << seed << "\nfast\n" << fast << "\nfull\n" << full);
    CHECK(fast == full);
  }
}

TEST_CASE("gyro start scan: ties keep the first candidate, NaN or no motion as the full scan",
          "[multi_position][gyro_start]") {
  const Eigen::Vector3d b0(1.0, -2.0, 3.0);
  std::vector<Motion> motions = simulated_motions(Eigen::Matrix3d::Identity() * 1e-2, b0, 3u);
  // No rotation at all: every candidate costs the same; the scan keeps its first (e = -9, D = I).
  std::vector<Motion> still = motions;
  for (auto& m : still)
    for (auto& y : m.y) y = b0;
  const Eigen::Matrix3d first = calib::gyro_start_candidates().front();
  CHECK(calib::gyro_scale_and_sign_start(still, b0) == first);
  CHECK(full_scan(still, b0) == first);
  // A NaN sample: every cost is NaN, nothing is below infinity, C_g stays the identity.
  std::vector<Motion> bad = motions;
  bad[3].y[5](1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(calib::gyro_scale_and_sign_start(bad, b0) == Eigen::Matrix3d::Identity());
  CHECK(full_scan(bad, b0) == Eigen::Matrix3d::Identity());
  // No motions: every cost is 0, the first candidate.
  CHECK(calib::gyro_scale_and_sign_start({}, b0) == first);
  CHECK(full_scan({}, b0) == first);
  CHECK(calib::gyro_start_candidates().size() == 8 * 241);
}
