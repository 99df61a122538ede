// The Ferraris 1-sigma (calib/ferraris_sigma.hpp) and the Earth's rate (calib/ferraris_earth_rate.hpp):
//   - white noise alone: the propagated sigmas equal the closed form's own (M_a and G: the +-g pair's
//     difference over 2 g; b_a its half sum; b_g the static mean; M_g through the turn's mean, b_g
//     and G), so the Jacobian is right;
//   - Monte Carlo on the simulator's ferraris session (full noise model), errors about the
//     noise-free session's answer: with the flicker floor given (the preset's (2 ln2 / pi) B^2, as
//     --noise-from gives it) the scatter over the median sigma is 0.75-1.3 in every group; from the
//     session alone (the level unresolved under white noise) the sigma is never too small (<= 1.3);
//   - with a latitude, the noise-free session's G has no Earth rate on its diagonal; without, Omega_v / g.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "calib/ferraris.hpp"
#include "calib/ferraris_sigma.hpp"
#include "model/earth.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

FerrarisSections white_sections() {
  FerrarisSections s;
  for (int j = 0; j < kFerrarisSections; ++j) {
    s.samples[std::size_t(j)] = 1000.0 + 100.0 * j;
    s.t_start[std::size_t(j)] = 40.0 * j;
    s.t_end[std::size_t(j)] = 40.0 * j + 10.0;
  }
  for (int ax = 0; ax < 3; ++ax) {
    s.mean(ax, 2 * ax) = 9.81 * 1.01;
    s.mean(ax, 2 * ax + 1) = -9.81 * 0.99;
    s.mean(ax, 6 + ax) = 9.81;
    s.mean(3 + ax, 6 + ax) = -2.0 * M_PI * 100.0 / s.samples[std::size_t(6 + ax)];
  }
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double sd(const std::vector<double>& v) {
  double m = 0.0, q = 0.0;
  for (double x : v) m += x / double(v.size());
  for (double x : v) q += (x - m) * (x - m);
  return std::sqrt(q / double(v.size() - 1));
}

// Errors and sigmas per group over seeds, about the noise-free answer.
struct Scatter {
  std::map<std::string, std::vector<double>> err, sigma;
};

void collect(Scatter& sc, const Calibration& c, const Calibration& c0) {
  const auto& gs = c.quality["gyro"]["sigma"];
  const auto& as = c.quality["accel"]["sigma"];
  for (int i = 0; i < 3; ++i) {
    sc.err["gyro bias"].push_back(c.gyro.bias(i) - c0.gyro.bias(i));
    sc.sigma["gyro bias"].push_back(gs["bias"][i].get<double>());
    sc.err["accel bias"].push_back(c.accel.bias(i) - c0.accel.bias(i));
    sc.sigma["accel bias"].push_back(as["bias"][i].get<double>());
    for (int j = 0; j < 3; ++j) {  // the entries of one kind share a scale: pooled as z would be
      const std::string part = i == j ? " scale" : " misalignment";
      sc.err["gyro" + part].push_back(c.gyro.matrix(i, j) - c0.gyro.matrix(i, j));
      sc.sigma["gyro" + part].push_back(gs["matrix"][i][j].get<double>());
      sc.err["accel" + part].push_back(c.accel.matrix(i, j) - c0.accel.matrix(i, j));
      sc.sigma["accel" + part].push_back(as["matrix"][i][j].get<double>());
      sc.err["gyro g-sensitivity"].push_back(c.g_sensitivity(i, j) - c0.g_sensitivity(i, j));
      sc.sigma["gyro g-sensitivity"].push_back(gs["g_sensitivity"][i][j].get<double>());
    }
  }
}

}  // namespace

TEST_CASE("ferraris sigma: white noise alone gives the closed form's own variances", "[ferraris][sigma]") {
  const FerrarisSections s = white_sections();
  FerrarisNoise n{};
  for (auto& ch : n) ch.white = 4e-4;
  const FerrarisSigma sg = ferraris_sigma(s, n, 100.0, 9.81, -2.0 * M_PI);
  double n_static = 0.0;
  for (int j = 0; j < 6; ++j) n_static += s.samples[std::size_t(j)];
  for (int ax = 0; ax < 3; ++ax) {
    const double np = s.samples[std::size_t(2 * ax)], na = s.samples[std::size_t(2 * ax + 1)];
    const double diff = std::sqrt(4e-4 / np + 4e-4 / na);
    for (int i = 0; i < 3; ++i) {
      CHECK(sg.sigma(3 * i + ax) == Approx(diff / (2.0 * 9.81)).epsilon(1e-6));       // M_a(i, ax)
      CHECK(sg.sigma(15 + 3 * i + ax) == Approx(diff / (2.0 * 9.81)).epsilon(1e-6));  // G(i, ax)
    }
    CHECK(sg.sigma(9 + ax) == Approx(diff / 2.0).epsilon(1e-6));                   // b_a
    CHECK(sg.sigma(12 + ax) == Approx(std::sqrt(4e-4 / n_static)).epsilon(1e-6));  // b_g
  }
  // M_g(i, a) = (n_r / (rate theta)) (ybar_i - b_g,i - (G fbar)_i): with G = 0 the gyro channel i
  // alone, through the turn's mean, b_g (weights n_j / N) and G's row (weights +-fbar_k / 2 g on
  // the +-g sections of axis k); fbar = M_a^-1 (ubar - b_a) of the turn.
  const FerrarisParams p = ferraris_closed_form(s, 100.0, 9.81, -2.0 * M_PI);
  REQUIRE(p.g_sensitivity.isZero());
  for (int a = 0; a < 3; ++a) {
    const double nr = s.samples[std::size_t(6 + a)], scale = nr / (100.0 * -2.0 * M_PI);
    const Eigen::Vector3d fbar = p.accel_matrix.inverse() * (s.mean.block<3, 1>(0, 6 + a) - p.accel_bias);
    double var = scale * scale / nr;
    for (int j = 0; j < 6; ++j) {
      const double w = scale * (s.samples[std::size_t(j)] / n_static +
                                (j % 2 == 0 ? 1.0 : -1.0) * fbar(j / 2) / (2.0 * 9.81));
      var += w * w / s.samples[std::size_t(j)];
    }
    for (int i = 0; i < 3; ++i) {
      INFO("M_g(" << i << ", " << a << ")");
      CHECK(sg.sigma(24 + 3 * i + a) == Approx(std::sqrt(4e-4 * var)).epsilon(1e-6));
    }
  }
  CHECK(sg.sigma == sg.sigma_white);
}

TEST_CASE("ferraris sigma: Monte Carlo on the simulated session, about the noise-free answer",
          "[ferraris][sigma][mc]") {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  sim::ScenarioOptions quiet;
  quiet.noise = false;
  const Recording clean = sim::simulate(spec, "ferraris", 1, quiet);
  FerrarisOptions fo;
  fo.gravity = spec.gravity();
  const Calibration c0 = calibrate_ferraris(clean, sections_from_labels(clean), fo);
  FerrarisOptions given = fo;  // the preset's flicker floor, as --noise-from gives it
  const double k = 2.0 * std::log(2.0) / M_PI;
  given.gyro_flicker_floor.setConstant(k * spec.gyro.bias_instability * spec.gyro.bias_instability);
  given.accel_flicker_floor.setConstant(k * spec.accel.bias_instability * spec.accel.bias_instability);
  Scatter alone, floors;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const Recording rec = sim::simulate(spec, "ferraris", seed);
    collect(alone, calibrate_ferraris(rec, sections_from_labels(rec), fo), c0);
    collect(floors, calibrate_ferraris(rec, sections_from_labels(rec), given), c0);
  }
  for (const auto& [group, err] : floors.err) {
    const double ratio = sd(err) / median(floors.sigma[group]);
    const double ratio_alone = sd(alone.err[group]) / median(alone.sigma[group]);
    INFO(group << ": scatter / sigma " << ratio << " with the floor, " << ratio_alone << " alone");
    CHECK(ratio > 0.75);
    CHECK(ratio < 1.3);
    CHECK(ratio_alone < 1.3);
    CHECK(ratio_alone > 0.4);
  }
}

TEST_CASE("ferraris with a latitude removes the Earth's vertical rate from G", "[ferraris][earth]") {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710");
  sim::ScenarioOptions quiet;
  quiet.noise = false;
  const Recording rec = sim::simulate(spec, "ferraris", 1, quiet);
  const Calibration truth = spec.truth();
  FerrarisOptions fo;
  fo.gravity = spec.gravity();
  const Calibration ignored = calibrate_ferraris(rec, sections_from_labels(rec), fo);
  fo.latitude_deg = spec.site.latitude_deg;
  const Calibration removed = calibrate_ferraris(rec, sections_from_labels(rec), fo);
  const double omega_v = earth_rate_vertical(spec.site.latitude_deg);
  for (int a = 0; a < 3; ++a) {
    INFO("axis " << a);
    // M_g's column a: (Omega_v e_a) is what G takes without the latitude, Omega_v / g per unit M_g
    CHECK(ignored.g_sensitivity(a, a) - truth.g_sensitivity(a, a) ==
          Approx(omega_v * truth.gyro.matrix(a, a) / spec.gravity()).epsilon(0.02));
    CHECK(std::abs(removed.g_sensitivity(a, a) - truth.g_sensitivity(a, a)) < 2e-8);
    CHECK(std::abs(removed.gyro.matrix(a, a) - truth.gyro.matrix(a, a)) < 5e-5);
    for (int j = 0; j < 3; ++j) CHECK(std::abs(removed.accel.matrix(a, j) - truth.accel.matrix(a, j)) < 1e-9);
  }
  CHECK(removed.quality["latitude_deg"] == spec.site.latitude_deg);
  CHECK(ignored.quality["latitude_deg"].is_null());
}

TEST_CASE("ferraris with a latitude refuses a turn axis far from vertical", "[ferraris][earth]") {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  sim::ScenarioOptions quiet;
  quiet.noise = false;
  Recording rec = sim::simulate(spec, "ferraris", 1, quiet);
  // y_rot moved onto the end of the z_down hold: "turning" about y while y lies horizontal
  std::vector<std::string>& label = rec.text.at("label");
  std::size_t last_down = 0;
  for (std::size_t k = 0; k < label.size(); ++k) {
    if (label[k] == "rot_y") label[k] = "";
    if (label[k] == "z_down") last_down = k;
  }
  for (std::size_t k = last_down - 199; k <= last_down; ++k) label[k] = "rot_y";
  FerrarisOptions fo;
  fo.gravity = spec.gravity();
  // The peer's form takes it and gives a y scale of ~0; the SI scale check refuses that.
  CHECK_THROWS_WITH(calibrate_ferraris(rec, sections_from_labels(rec), fo),
                    Catch::Contains("the gyro matrix diagonal is") && Catch::Contains("--rotation-deg"));
  fo.latitude_deg = spec.site.latitude_deg;
  CHECK_THROWS_WITH(calibrate_ferraris(rec, sections_from_labels(rec), fo),
                    Catch::Contains("the y_rot section's turn axis is 90 deg from vertical"));
}
