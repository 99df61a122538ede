// Scenario structure (sim/scenarios.hpp, sim/motion.hpp): labels in order, poses read +-g on the
// right axis, rate-test holds at -+1 rad/s about the up axis, heading-steps go 0..360 deg in
// 10 deg steps, transitions are smooth, and the dynamic motion's RK4 attitude matches a closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "model/earth.hpp"
#include "sim/motion.hpp"
#include "sim/simulate.hpp"
#include "sim_runs.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

using sim_test::labelled_runs;
using sim_test::options;
using sim_test::Run;

namespace {

Eigen::Vector3d truth_w(const Recording& r, std::size_t k) {
  return {r.col("true_gx")[k], r.col("true_gy")[k], r.col("true_gz")[k]};
}
Eigen::Vector3d truth_f(const Recording& r, std::size_t k) {
  return {r.col("true_ax")[k], r.col("true_ay")[k], r.col("true_az")[k]};
}

const double kOmega = kEarthRateRadPerS;

}  // namespace

TEST_CASE("scenario names", "[sim][scenario]") {
  CHECK(scenario_names() == std::vector<std::string>{"six-position", "rate-test", "step-rates", "dynamic",
                                                     "heading-steps", "static", "ferraris"});
}

TEST_CASE("ferraris: six poses, each label one run, and after each +axis pose a -360 deg turn about it",
          "[sim][scenario]") {
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "ferraris", 1, options(0.5));
  const auto runs = labelled_runs(rec);
  const std::vector<std::string> order = {"z_up",   "rot_z", "z_down", "x_up",  "rot_x",
                                          "x_down", "y_up",  "rot_y",  "y_down"};
  REQUIRE(runs.size() == order.size());
  const double g = spec.gravity(), dt = 1.0 / spec.rate_hz;
  for (std::size_t i = 0; i < order.size(); ++i) {
    INFO(runs[i].label);
    CHECK(runs[i].label == order[i]);
    const bool turn = order[i].rfind("rot_", 0) == 0;
    CHECK(runs[i].end - runs[i].begin == (turn ? 2000u : 3000u));  // 10 s; 30 s * 0.5 at 200 Hz
    const int axis = (turn ? order[i][4] : order[i][0]) - 'x';
    Eigen::Vector3d angle = Eigen::Vector3d::Zero();
    for (std::size_t k = runs[i].begin; k < runs[i].end; ++k) {
      const Eigen::Vector3d f = truth_f(rec, k);
      REQUIRE(std::abs(f(axis)) == Approx(g).margin(1e-9));  // the turn axis stays vertical
      angle += truth_w(rec, k) * dt;
    }
    if (turn) {  // -2 pi about the axis, plus the Earth's vertical rate over the 10 s
      CHECK(angle(axis) == Approx(-2.0 * kPi + 10.0 * kOmega * std::sin(48.08 * kDegToRad)).margin(1e-9));
      CHECK(std::abs(angle((axis + 1) % 3)) < 5e-4);  // the horizontal Earth rate, 10 s of it at most
    }
  }
}

TEST_CASE("six-position: poses in order, +-g on the labelled axis, smooth tips, heading unchanged",
          "[sim][scenario]") {
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "six-position", 1, options(0.05));
  const auto runs = labelled_runs(rec);
  REQUIRE(runs.size() == 6);
  const std::vector<std::string> order = {"z_up", "z_down", "x_up", "x_down", "y_up", "y_down"};
  const double g = spec.gravity();
  for (std::size_t i = 0; i < 6; ++i) {
    INFO(runs[i].label);
    CHECK(runs[i].label == order[i]);
    CHECK(runs[i].end - runs[i].begin == 1200);  // 120 s * 0.05 at 200 Hz
    const int axis = order[i][0] - 'x';
    const double sign = order[i].find("up") != std::string::npos ? 1.0 : -1.0;
    for (std::size_t k = runs[i].begin; k < runs[i].end; k += 97) {
      const Eigen::Vector3d f = truth_f(rec, k);
      REQUIRE(f(axis) == Approx(sign * g).margin(1e-12));
      REQUIRE(f.norm() == Approx(g).margin(1e-12));
      // At rest the rate is the Earth rate, its vertical part Omega sin(lat) along the up axis.
      const Eigen::Vector3d w = truth_w(rec, k);
      REQUIRE(w.norm() == Approx(kOmega).margin(1e-15));
      REQUIRE(sign * w(axis) == Approx(kOmega * std::sin(48.08 * kDegToRad)).margin(1e-15));
    }
  }
  // Transitions are real rotations, not jumps: small per-sample changes, a peak rate of ~1 rad/s.
  double max_rate = 0.0, max_df = 0.0, max_dw = 0.0;
  for (std::size_t k = 1; k < rec.rows(); ++k) {
    max_rate = std::max(max_rate, truth_w(rec, k).norm());
    max_df = std::max(max_df, (truth_f(rec, k) - truth_f(rec, k - 1)).norm());
    max_dw = std::max(max_dw, (truth_w(rec, k) - truth_w(rec, k - 1)).norm());
    REQUIRE(rec.col("true_heading")[k] == Approx(30.0 * kDegToRad).margin(1e-12));
  }
  CHECK(max_rate > 0.5);
  CHECK(max_rate < 1.1);
  CHECK(max_df < 0.06);   // m/s^2 per sample
  CHECK(max_dw < 0.004);  // rad/s per sample
}

TEST_CASE("rate-test: each axis up, cw = -1 rad/s and ccw = +1 rad/s about it, reversing, rests between",
          "[sim][scenario]") {
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "rate-test", 1, options(0.05));
  const auto runs = labelled_runs(rec);
  std::vector<std::string> order;
  std::vector<std::size_t> length;  // samples at 200 Hz with holds scaled by 0.05
  for (const char* a : {"x", "y", "z"}) {
    const std::string up = std::string(a) + "_up", cw = std::string("rot_") + a + "_cw",
                      ccw = std::string("rot_") + a + "_ccw";
    for (const auto& l : {up, cw, ccw, cw, ccw, cw, up}) order.push_back(l);
    for (std::size_t n : {600u, 450u, 900u, 900u, 900u, 450u, 600u}) length.push_back(n);
  }
  REQUIRE(runs.size() == order.size());
  const double sin_lat = std::sin(48.08 * kDegToRad);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    INFO(runs[i].label);
    REQUIRE(runs[i].label == order[i]);
    const bool spin = order[i].rfind("rot_", 0) == 0;
    const int axis = spin ? order[i][4] - 'x' : order[i][0] - 'x';
    const double rate = !spin ? 0.0 : (order[i].find("ccw") != std::string::npos ? 1.0 : -1.0);
    CHECK(runs[i].end - runs[i].begin == length[i]);
    for (std::size_t k = runs[i].begin; k < runs[i].end; k += 31) {
      const Eigen::Vector3d w = truth_w(rec, k);
      REQUIRE(w(axis) == Approx(rate + kOmega * sin_lat).margin(1e-12));  // the up axis
      const Eigen::Vector3d f = truth_f(rec, k);
      REQUIRE(f(axis) == Approx(spec.gravity()).margin(1e-12));
      Eigen::Vector3d horizontal = w;
      horizontal(axis) = 0;
      REQUIRE(horizontal.norm() == Approx(kOmega * std::cos(48.08 * kDegToRad)).margin(1e-12));
    }
  }
  // The holds cancel (180 s each way); the 5 s spin-up and spin-down of each axis, both towards
  // cw, turn it by -2.5 rad each: the heading ends 3 x -5 rad from the rig heading.
  CHECK(rec.col("true_heading").back() == Approx(30.0 * kDegToRad - 15.0).margin(1e-6));
}

TEST_CASE("heading-steps: z up, heading = rig heading + 0, 10, ..., 360 deg", "[sim][scenario]") {
  const Recording rec = simulate(xsens_mti_g710(), "heading-steps", 1, options(0.02));
  const auto runs = labelled_runs(rec);
  REQUIRE(runs.size() == 37);
  const auto& h = rec.col("true_heading");
  const double h0 = 30.0 * kDegToRad;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(runs[i].label == "z_up");
    for (std::size_t k = runs[i].begin; k < runs[i].end; ++k) {
      REQUIRE(h[k] == Approx(h0 + i * 10.0 * kDegToRad).margin(1e-12));
    }
  }
  CHECK(h.back() - h.front() == Approx(2 * kDegToRad * 180).margin(1e-12));
  // The heading is the integral of the vertical rate: rectangle-rule sum of true_gz minus Earth rate.
  double integral = h.front();
  double max_err = 0.0;
  const double wz_earth = kOmega * std::sin(48.08 * kDegToRad);
  for (std::size_t k = 1; k < h.size(); ++k) {
    integral += 0.5 * ((rec.col("true_gz")[k - 1] - wz_earth) + (rec.col("true_gz")[k] - wz_earth)) / 200.0;
    max_err = std::max(max_err, std::abs(integral - h[k]));
  }
  CHECK(max_err < 1e-5);
}

TEST_CASE("step-rates: 60 rates from -1 to +1 rad/s about z up", "[sim][scenario]") {
  const Recording rec = simulate(xsens_mti_g710(), "step-rates", 1, options(0.01));
  auto runs = labelled_runs(rec);
  REQUIRE(runs.size() == 62);  // z_up rest, 60 holds, z_up rest
  CHECK(runs.front().label == "z_up");
  CHECK(runs.back().label == "z_up");
  const std::vector<double> levels = step_rate_levels();
  REQUIRE(levels.size() == 60);
  CHECK(levels.front() == -1.0);
  CHECK(levels.back() == 1.0);
  const double wz_earth = kOmega * std::sin(48.08 * kDegToRad);
  for (std::size_t i = 0; i < 60; ++i) {
    const Run& r = runs[i + 1];
    CHECK(r.label == (levels[i] < 0 ? "rot_z_cw" : "rot_z_ccw"));
    CHECK(r.end - r.begin == 240u);
    CHECK(rec.col("true_gz")[r.begin] == Approx(levels[i] + wz_earth).margin(1e-12));
    CHECK(rec.col("true_gz")[r.end - 1] == Approx(levels[i] + wz_earth).margin(1e-12));
  }
}

TEST_CASE("dynamic: all axes move, specific force includes linear acceleration", "[sim][scenario]") {
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "dynamic", 1, options(0.5));
  Eigen::Vector3d peak_w = Eigen::Vector3d::Zero();
  double min_f = 1e9, max_f = 0;
  for (std::size_t k = 0; k < rec.rows(); ++k) {
    peak_w = peak_w.cwiseMax(truth_w(rec, k).cwiseAbs());
    min_f = std::min(min_f, truth_f(rec, k).norm());
    max_f = std::max(max_f, truth_f(rec, k).norm());
  }
  CHECK(peak_w.minCoeff() > 0.5);
  CHECK(peak_w.maxCoeff() < 3.0);
  CHECK(min_f < spec.gravity() - 0.5);
  CHECK(max_f > spec.gravity() + 0.5);
  CHECK(rec.rows() == static_cast<std::size_t>((5 + 210 + 5) * 200));
  CHECK(rec.text.at("label").front() == "z_up");
  CHECK(rec.text.at("label").back().empty());
}

TEST_CASE("dynamic integration matches the closed form of a single-axis sinusoid", "[sim][scenario]") {
  // Body rate w_x = A sin(2 pi f t) from z up at heading h: theta = A (1 - cos(2 pi f t)) / (2 pi f)
  // about the body (= rig) x axis, so f_b = g (0, sin theta, cos theta).
  const double A = 1.3, fr = 0.37, g = 9.8, h = 0.4;
  DynamicMotion m;
  m.rate_b[0] = {{A, fr, 0.0}};
  m.envelope_s = 0.0;
  MotionEngine e(200.0, g, Eigen::Vector3d::Zero(), h, Pose::kZUp);
  e.dynamic(m, 60.0, "");
  const TruthTrack& tr = e.track();
  double max_err = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double t = k / 200.0;
    const double theta = A * (1.0 - std::cos(2 * M_PI * fr * t)) / (2 * M_PI * fr);
    max_err = std::max({max_err, std::abs(tr.fy[k] - g * std::sin(theta)),
                        std::abs(tr.fz[k] - g * std::cos(theta)), std::abs(tr.fx[k])});
    REQUIRE(tr.heading[k] == Approx(h).margin(1e-12));  // rotation about a horizontal axis
  }
  CHECK(max_err < 1e-9);
}

TEST_CASE("duration scale shortens holds, not transitions; static honours the duration", "[sim][scenario]") {
  ScenarioOptions o = options(1.0);
  o.duration_s = 12.5;
  CHECK(simulate(xsens_mti_g710(), "static", 1, o).rows() == 2500);
  const auto a = simulate(xsens_mti_g710(), "six-position", 1, options(0.01)).rows();
  const auto b = simulate(xsens_mti_g710(), "six-position", 1, options(0.02)).rows();
  CHECK(b - a == 6 * 240u);
}
