// The fit on holds (calib/hold_fit.hpp) with a six-position recording among its inputs: a rate
// table with each axis up in turn (issue 11's training set) sees row i's bias and g-sensitivity only
// as b_i + G_i . f at three f (four unknowns), so G is left at 0 and named; the six-position's static
// holds (each axis up and down, truth columns) make G observable jointly with the rate holds. Round
// trips on the nonlinear preset (known G, 10..45 deg/h per g) noise-free and noisy: G comes back
// (noisy: within its 1-sigma scatter), and the correction scores better on unseen dynamic motion
// than the fit without the six-position, whose unmodelled G shows up as an attitude-dependent bias.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "calib/hold_fit.hpp"
#include "eval/evaluation.hpp"
#include "model/blob_file.hpp"
#include "model/calibration.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

constexpr double kDegHPerG = 180.0 / M_PI * 3600.0 * 9.80665;  // rad/s per m/s^2 -> deg/h per g

sim::ImuSpec spec_at(double start_c, double ramp_c, double ramp_s) {
  sim::ImuSpec s = sim::xsens_mti_g710_nonlinear();  // G on: 40 10 -15 / -12 35 8 / 9 -11 45 deg/h per g
  s.temperature.start_c = start_c;
  s.temperature.warmup_delta_c = 0.0;
  s.temperature.swing_c = 0.0;
  s.temperature.ramp_delta_c = ramp_c;
  s.temperature.ramp_duration_s = ramp_s;
  return s;
}

// Each axis up in turn, levels swept both ways (-1 -> +1 -> -1 rad/s, 12 s holds), 7 K of drift each.
std::vector<Recording> table_steps(bool noise) {
  std::vector<Recording> recs;
  double start = 20.0;
  std::uint64_t seed = 300;
  const std::vector<double> levels = {-1.0, -0.5, 0.0, 0.5, 1.0, 0.5, 0.0, -0.5, -1.0};
  for (char up : {'x', 'y', 'z'}) {
    sim::ScenarioOptions o;
    o.noise = noise;
    o.duration_scale = 0.1;
    o.step_rates = levels;
    o.up_axis = up;
    recs.push_back(sim::simulate(spec_at(start, 7.0, 130.0), "step-rates", ++seed, o));
    start += 7.0;
  }
  return recs;
}

Recording six_position(bool noise, double duration_scale) {
  sim::ScenarioOptions o;
  o.noise = noise;
  o.duration_scale = duration_scale;
  return sim::simulate(spec_at(30.0, 0.0, 1.0), "six-position", 399, o);
}

// RMS of the 1 s window means of the gyro error over the three axes, deg/h, on unseen dynamic motion.
double dynamic_score(const Calibration& cal, bool noise) {
  sim::ScenarioOptions o;
  o.noise = noise;
  o.duration_scale = 0.25;
  const Recording test = sim::simulate(spec_at(32.0, -6.0, 110.0), "dynamic", 402, o);
  eval::EvaluateOptions e;
  e.oracle = e.raw = false;
  const eval::TestEvaluation ev =
      eval::evaluate_recording(test, {{"fit", encode_blob(calibration_to_model(cal)), "fit"}}, e);
  return ev.find("fit")->error.gyro.all.rms_window;
}

Calibration accel_truth() {  // the simulator's accelerometer, as a six-position test gives it
  const sim::ImuSpec s = spec_at(30.0, 0.0, 1.0);
  Calibration c;
  c.accel.matrix = s.accel.matrix();
  c.accel.bias = s.accel.bias;
  return c;
}

}  // namespace

TEST_CASE("holds + six-position: G observed jointly, and the dynamic score improves (noise-free)",
          "[holds][calib][g-sensitivity]") {
  const sim::ImuSpec truth = spec_at(30.0, 0.0, 1.0);
  std::vector<Recording> recs = table_steps(false);
  HoldFitOptions o;
  o.degree = 1;
  const Calibration accel = accel_truth();
  o.accel_from = &accel;
  const HoldFitResult up_only = fit_on_holds(recs, o);
  CHECK_FALSE(up_only.calibration.has_g_sensitivity);  // not observable: left at 0, and said
  CHECK(up_only.summary.find("G_x, G_y, G_z") != std::string::npos);
  CHECK(up_only.summary.find("six-position") != std::string::npos);
  Calibration accel_and_g = accel;  // --accel-from brings the accelerometer only, and says so
  accel_and_g.g_sensitivity = truth.g_sensitivity;
  accel_and_g.has_g_sensitivity = true;
  o.accel_from = &accel_and_g;
  const HoldFitResult with_other_g = fit_on_holds(recs, o);
  CHECK_FALSE(with_other_g.calibration.has_g_sensitivity);
  CHECK(with_other_g.summary.find("not taken") != std::string::npos);

  recs.push_back(six_position(false, 0.1));
  o.accel_from = nullptr;  // each axis up and down: the accelerometer is observable too
  const HoldFitResult joint = fit_on_holds(recs, o);
  const Calibration& c = joint.calibration;
  REQUIRE(c.has_g_sensitivity);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      INFO("G(" << i << ", " << j << ") " << c.g_sensitivity(i, j) * kDegHPerG << " deg/h per g, truth "
                << truth.g_sensitivity(i, j) * kDegHPerG);
      CHECK(c.g_sensitivity(i, j) * kDegHPerG == Approx(truth.g_sensitivity(i, j) * kDegHPerG).margin(0.5));
    }
    // b(T_ref) = b(reference) + dT * tempco, m/s^2 (1e-4: ~10 ug)
    const double dT = c.temperature.t_ref - truth.temperature.reference_c;
    CHECK(c.accel.bias(i) == Approx(truth.accel.bias(i) + dT * truth.accel.bias_tempco(i)).margin(1e-4));
  }
  // the blob carries G (the runtime applies it): a silently dropped G fails here and below
  const imucal::Model m = calibration_to_model(c);
  CHECK(m.gyro_g_sensitivity[0] != 0.0f);
  CHECK(joint.summary.find("G fitted") != std::string::npos);
  CHECK(c.quality["gyro"]["not_fitted"].empty());

  const double without = dynamic_score(up_only.calibration, false);
  const double with = dynamic_score(c, false);
  INFO("dynamic RMS of 1 s means: " << without << " deg/h without the six-position, " << with << " with it");
  CHECK(with < 0.3 * without);
}

TEST_CASE("holds + six-position: noisy G within its sigma, dynamic score better",
          "[holds][calib][g-sensitivity]") {
  const sim::ImuSpec truth = spec_at(30.0, 0.0, 1.0);
  std::vector<Recording> recs = table_steps(true);
  HoldFitOptions o;
  o.degree = 1;
  const Calibration accel = accel_truth();
  o.accel_from = &accel;
  const HoldFitResult up_only = fit_on_holds(recs, o);
  recs.push_back(six_position(true, 0.5));  // 60 s poses
  const HoldFitResult joint = fit_on_holds(recs, o);
  const Calibration& c = joint.calibration;
  REQUIRE(c.has_g_sensitivity);
  const auto& sigma = c.quality["gyro"]["g_sensitivity_sigma"];
  for (int i = 0; i < 3; ++i) {
    const double s = sigma[std::size_t(i)][std::size_t(i)].get<double>();
    INFO("G(" << i << ", " << i << ") " << c.g_sensitivity(i, i) * kDegHPerG << " +- " << s * kDegHPerG
              << " deg/h per g, truth " << truth.g_sensitivity(i, i) * kDegHPerG);
    CHECK(s * kDegHPerG > 0.5);  // a sigma that says something
    CHECK(s * kDegHPerG < 10.0);
    CHECK(std::abs(c.g_sensitivity(i, i) - truth.g_sensitivity(i, i)) < 4.0 * s);
  }
  const double without = dynamic_score(up_only.calibration, true);
  const double with = dynamic_score(c, true);
  INFO("dynamic RMS of 1 s means: " << without << " deg/h without the six-position, " << with << " with it");
  CHECK(with < without);
}
