// The lsq fit's flicker (calib/linear_fit.hpp): when the rows give their segments' windows and the
// recordings' excess c, a scale or cross-axis term's 1-sigma takes the flicker from where the
// segments lie (calib/flicker_kernel.hpp), as the two-point slopes of six-position / rate-test do.
//   1. An orthogonal design in one recording (poses +-w e_j, equal samples, two rests at 0) makes
//      column j's estimate the two-point slope (y_+ - y_-) / (2 w): its variance is then exactly
//      (var / n_+ + var / n_-) / (2 w)^2 + c F / (2 w)^2, F = flicker_difference_factor of the two
//      poses, here the rate test's interleaved reversals (cw 45 s, ccw 90, cw 90, ccw 90, cw 45).
//   2. The bias keeps the larger of the independent and the common excess (the rows without
//      windows give the same bias 1-sigma); c = 0 leaves white noise alone.
//   3. With the band's end (flicker_tau_max, noise/flicker_band_kernel.hpp) the bias of this
//      balanced design is the sample-weighted mean of every window: its variance is then
//      var / N + h sum_j sum_l m_j m_l k_band(j, l), m_j = n_j / N, h = c / (2 ln 2); with c's
//      1-sigma s given, + U^2 s^2 / (W + (c + s) U) (W the white part, U the flicker per unit c).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "calib/flicker_kernel.hpp"
#include "calib/linear_fit.hpp"
#include "noise/flicker_band_kernel.hpp"

using namespace imucal::host;

namespace {

constexpr double kRate = 100.0;  // samples per s
constexpr double kW = 1.0;       // rad/s
constexpr double kVar = 4e-6;    // per-sample variance, (rad/s)^2
constexpr double kC = 1e-9;      // the recording's excess c, (rad/s)^2

struct PoseSpec {
  Eigen::Vector3d x;
  std::vector<std::pair<double, double>> windows;  // s
};

calib::FitRow row_of(const PoseSpec& p, int axis, std::size_t index) {
  calib::FitRow r;
  r.x = p.x;
  r.y = p.x(axis);
  r.var = kVar;
  r.pose = index;
  for (const auto& w : p.windows) {
    r.windows.push_back({0, w.first, w.second, (w.second - w.first) * kRate});
    r.n += (w.second - w.first) * kRate;
  }
  double sum2 = 0.0;
  for (const auto& w : r.windows) sum2 += w.samples * w.samples;
  r.excess = kC * sum2 / (r.n * r.n);  // correlated_noise.hpp's pooled pose
  r.file_share = {{0, 1.0}};
  r.flicker_c = kC;
  return r;
}

calib::Pose pose_of(const PoseSpec& p) {
  calib::Pose q;
  for (const auto& w : p.windows) q.windows.push_back({0, w.first, w.second, (w.second - w.first) * kRate});
  return q;
}

// Axis 0 turns cw / ccw interleaved from t = 0; axes 1 and 2 and the rests after it, 180 s each.
std::vector<PoseSpec> design() {
  std::vector<PoseSpec> p;
  p.push_back({kW * Eigen::Vector3d::UnitX(), {{45, 135}, {225, 315}}});
  p.push_back({-kW * Eigen::Vector3d::UnitX(), {{0, 45}, {135, 225}, {315, 360}}});
  double t = 400.0;
  for (int j = 1; j < 3; ++j) {
    for (double s : {1.0, -1.0}) {
      p.push_back({s * kW * Eigen::Vector3d::Unit(j), {{t, t + 180.0}}});
      t += 200.0;
    }
  }
  p.push_back({Eigen::Vector3d::Zero(), {{t, t + 180.0}}});
  p.push_back({Eigen::Vector3d::Zero(), {{t + 200.0, t + 380.0}}});
  return p;
}

calib::SensorRows rows_of(const std::vector<PoseSpec>& poses) {
  calib::SensorRows rows;
  for (int i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < poses.size(); ++k) rows[std::size_t(i)].push_back(row_of(poses[k], i, k));
  return rows;
}

}  // namespace

TEST_CASE("lsq: a two-point column's 1-sigma is the two-point slope's with the flicker kernel",
          "[sigma][coverage]") {
  const std::vector<PoseSpec> poses = design();
  const calib::SensorEstimate est = calib::fit_rows(rows_of(poses));
  const double n = 180.0 * kRate;
  const double f = calib::flicker_difference_factor(pose_of(poses[0]), pose_of(poses[1]));
  REQUIRE(f > 0.3);
  REQUIRE(f < 1.0);  // the interleaved reversals cancel the shared wander (independent: 2 x 0.44)
  const double expect = std::sqrt(2.0 * kVar / n + kC * f) / (2.0 * kW);
  for (int i = 0; i < 3; ++i) {
    INFO("output " << i);
    CHECK(est.matrix_sigma(i, 0) == Approx(expect).epsilon(1e-9));
    CHECK(est.matrix_sigma_white(i, 0) == Approx(std::sqrt(2.0 * kVar / n) / (2.0 * kW)).epsilon(1e-9));
  }
  // Adjacent holds of equal length (axes 1, 2 are 20 s apart): F a little above 2.
  const double f1 = calib::flicker_difference_factor(pose_of(poses[2]), pose_of(poses[3]));
  REQUIRE(f1 > 2.0);
  CHECK(est.matrix_sigma(0, 1) == Approx(std::sqrt(2.0 * kVar / n + kC * f1) / (2.0 * kW)).epsilon(1e-9));
}

TEST_CASE("lsq: the bias keeps the larger of the independent and common excess; c = 0 is white",
          "[sigma][coverage]") {
  const std::vector<PoseSpec> poses = design();
  calib::SensorRows with = rows_of(poses), without = with, white = with;
  for (auto& axis : without)
    for (auto& r : axis) r.windows.clear();
  for (auto& axis : white)
    for (auto& r : axis) {
      r.flicker_c = 0.0;
      r.excess = 0.0;
    }
  const calib::SensorEstimate a = calib::fit_rows(with), b = calib::fit_rows(without),
                              w = calib::fit_rows(white);
  for (int i = 0; i < 3; ++i) {
    CHECK(a.bias_sigma(i) == Approx(b.bias_sigma(i)).epsilon(1e-12));
    CHECK(a.bias(i) == Approx(b.bias(i)).margin(1e-15));
    for (int j = 0; j < 3; ++j) {
      CHECK(w.matrix_sigma(i, j) == Approx(w.matrix_sigma_white(i, j)).epsilon(1e-12));
      CHECK(a.matrix_sigma(i, j) > a.matrix_sigma_white(i, j));
    }
  }
  // The interleaved column is narrower than counting the two poses' excesses as independent.
  CHECK(a.matrix_sigma(0, 0) < b.matrix_sigma(0, 0));
}

TEST_CASE("lsq: with the flicker band's end the bias 1-sigma is the banded mean's", "[sigma][coverage]") {
  const std::vector<PoseSpec> poses = design();
  constexpr double kTauMax = 300.0;  // s
  calib::SensorRows rows = rows_of(poses), unbounded = rows;
  for (auto& axis : rows)
    for (auto& r : axis) r.flicker_tau_max = kTauMax;
  const calib::SensorEstimate est = calib::fit_rows(rows), old = calib::fit_rows(unbounded);
  // Every window of the design with its share of all samples.
  std::vector<std::pair<double, double>> all;
  double total = 0.0;
  for (const auto& p : poses)
    for (const auto& w : p.windows) {
      all.push_back(w);
      total += w.second - w.first;
    }
  double flicker = 0.0;
  for (const auto& a : all)
    for (const auto& b : all)
      flicker += (a.second - a.first) / total * (b.second - b.first) / total *
                 noise::flicker_band_window_kernel(a.first, a.second, b.first, b.second, kTauMax);
  const double expect = std::sqrt(kVar / (total * kRate) + kC / (2.0 * std::log(2.0)) * flicker);
  for (int i = 0; i < 3; ++i) {
    INFO("output " << i);
    CHECK(est.bias(i) == Approx(old.bias(i)).margin(1e-15));  // the estimate is the same
    CHECK(est.bias_sigma(i) == Approx(expect).epsilon(1e-9));
    CHECK(est.bias_sigma(i) != Approx(old.bias_sigma(i)).epsilon(1e-3));
    CHECK(est.bias_sigma_white(i) == Approx(old.bias_sigma_white(i)).epsilon(1e-12));
  }
  // Differences of poses 100 s apart, against a band ending at 300 s: narrower than 1/f to zero.
  CHECK(est.matrix_sigma(0, 1) < old.matrix_sigma(0, 1));
  CHECK(est.matrix_sigma(0, 1) > est.matrix_sigma_white(0, 1));
  // c known to +-50 %: the bias pays for it.
  const double sc = 0.5 * kC;
  for (auto& axis : rows)
    for (auto& r : axis) r.flicker_c_sigma = sc;
  const calib::SensorEstimate unsure = calib::fit_rows(rows);
  const double w = kVar / (total * kRate), u = flicker / (2.0 * std::log(2.0));
  const double expect_unsure = std::sqrt(w + kC * u + u * u * sc * sc / (w + (kC + sc) * u));
  for (int i = 0; i < 3; ++i) CHECK(unsure.bias_sigma(i) == Approx(expect_unsure).epsilon(1e-9));
  CHECK(unsure.bias_sigma(0) > 1.05 * est.bias_sigma(0));
}
