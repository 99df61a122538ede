// The flicker (1/f) kernel of calib/flicker_kernel.hpp: the variance of the difference of two pose
// means from where their segments lie, c F (c the block Allan excess of correlated_noise.hpp).
//   1. Two adjacent holds of equal length: F = 2 exactly (the Allan variance's definition); a gap
//      makes it larger.
//   2. Measured on the simulator's flicker (sim/noise.hpp, the mpu6050 class's B and band, white
//      noise off) in the rate test's pattern (cw 45 s, ccw 90, cw 90, ccw 90, cw 45): over 400
//      records E[(mean_ccw - mean_cw)^2] / (c F) within 0.8..1.25, c the block_excess of a 120 s
//      hold recorded after the pattern (what correlated_noise estimates). Counting the two poses'
//      excesses as independent, c (1/2 + 6/16) = 0.875 c, overstates it (F ~ 0.6): the
//      interleaved reversals cancel the slow wander the poses share.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "calib/block_excess.hpp"
#include "calib/flicker_kernel.hpp"
#include "sim/imu_spec.hpp"
#include "sim/noise.hpp"

using namespace imucal::host;

namespace {

calib::Pose pose_of(const std::vector<std::pair<double, double>>& windows, double rate) {
  calib::Pose p;
  for (const auto& w : windows) p.windows.push_back({0, w.first, w.second, (w.second - w.first) * rate});
  return p;
}

}  // namespace

TEST_CASE("flicker kernel: adjacent holds give the Allan variance's F = 2", "[sigma][coverage]") {
  const calib::Pose a = pose_of({{0.0, 120.0}}, 100.0), b = pose_of({{120.0, 240.0}}, 100.0);
  REQUIRE(std::abs(calib::flicker_difference_factor(a, b) - 2.0) < 1e-9);
  const calib::Pose gap = pose_of({{125.0, 245.0}}, 100.0);
  REQUIRE(calib::flicker_difference_factor(a, gap) > 2.0);
  calib::Pose other = gap;
  other.windows.front().file = 1;  // another recording: not known
  REQUIRE(std::isnan(calib::flicker_difference_factor(a, other)));
}

TEST_CASE("flicker kernel: the rate test's interleaved reversals, measured on the simulator's flicker",
          "[sigma][coverage]") {
  const double rate = 20.0;  // Hz: the flicker's poles are slower than 0.1 s
  const std::vector<std::pair<double, double>> cw = {{0.0, 45.0}, {135.0, 225.0}, {315.0, 360.0}};
  const std::vector<std::pair<double, double>> ccw = {{45.0, 135.0}, {225.0, 315.0}};
  const double f = calib::flicker_difference_factor(pose_of(ccw, rate), pose_of(cw, rate));
  sim::AxisNoiseParams p = sim::imu_preset("mpu6050-class").gyro.noise();
  p.white_density = 0.0;
  p.rate_random_walk = 0.0;
  const std::size_t n = std::size_t(480.0 * rate);  // the pattern, then a 120 s hold
  std::vector<double> x(n);
  double sum_d2 = 0.0, sum_c = 0.0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    sim::AxisNoise noise(p, rate, std::uint64_t(1000 + t), 7);
    for (auto& v : x) v = noise.next();
    auto mean_of = [&](const std::vector<std::pair<double, double>>& ws) {
      double s = 0.0, m = 0.0;
      for (const auto& w : ws) {
        for (auto k = std::size_t(w.first * rate); k < std::size_t(w.second * rate); ++k) s += x[k];
        m += (w.second - w.first) * rate;
      }
      return s / m;
    };
    const double d = mean_of(ccw) - mean_of(cw);
    sum_d2 += d * d;
    sum_c += calib::block_excess(x, std::size_t(360.0 * rate), n);
  }
  const double c = sum_c / trials, measured = sum_d2 / trials;
  INFO("F " << f << ", E[d^2] " << measured << ", c F " << c * f << ", independent 0.875 c " << 0.875 * c);
  REQUIRE(f < 1.0);
  REQUIRE(measured / (c * f) > 0.8);
  REQUIRE(measured / (c * f) < 1.25);
}
