// The evaluation behind `imucal evaluate` (docs/evaluation.md): the error figures on a
// recording with known errors, the oracle (the simulator's deterministic errors removed exactly:
// noise-free it leaves nothing, noisy it leaves the white noise of the spec), and a truth-calibration
// blob through the runtime matching the oracle on a sensor with linear errors only.
#include <catch2/catch.hpp>

#include <cmath>

#include "eval/correction_error.hpp"
#include "eval/evaluation.hpp"
#include "eval/oracle.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
using Catch::Matchers::Contains;

namespace {

// Error on gx: bias + alternating +-a (so every window of an even number of samples averages to
// the bias); other channels exact.
Recording known_error(double bias, double a, std::size_t n, double fs) {
  Recording r;
  r.source = "known";
  std::vector<double> t(n), gx(n), zero(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) / fs;
    gx[k] = bias + (k % 2 == 0 ? a : -a);
  }
  r.set_numeric("t", t);
  r.set_numeric("gx", gx);
  for (const char* c :
       {"gy", "gz", "ax", "ay", "az", "true_gx", "true_gy", "true_gz", "true_ax", "true_ay", "true_az"}) {
    r.set_numeric(c, zero);
  }
  return r;
}

}  // namespace

TEST_CASE("correction_error: mean, per-sample and window RMS in deg/h and ug") {
  const double bias = 1e-4, a = 3e-3;  // rad/s
  const Recording r = known_error(bias, a, 2000, 200.0);
  const eval::CorrectionError e = eval::correction_error(r, 1.0);
  const double u = eval::kDegPerHourPerRadPerS;
  CHECK(e.samples == 2000);
  CHECK(e.windows == 10);
  CHECK(e.gyro.axis[0].mean == Approx(bias * u).epsilon(1e-12));
  CHECK(e.gyro.axis[0].rms == Approx(std::sqrt(bias * bias + a * a) * u).epsilon(1e-12));
  CHECK(e.gyro.axis[0].rms_window == Approx(bias * u).epsilon(1e-12));
  CHECK(e.gyro.axis[1].rms == 0.0);
  CHECK(e.gyro.all.rms_window == Approx(bias * u / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(e.accel.all.rms == 0.0);
  CHECK(u == Approx(206264.8062).epsilon(1e-9));
  CHECK(eval::kUgPerMPerS2 == Approx(101971.6213).epsilon(1e-9));

  Recording bad = r;
  bad.numeric.erase("true_gz");
  CHECK_THROWS_WITH(eval::correction_error(bad, 1.0), Contains("true_gz"));
  CHECK_THROWS_AS(eval::correction_error(r, 0.0), InputError);
  CHECK_THROWS_AS(eval::correction_error(r, 1e-4), InputError);  // shorter than a sample
}

TEST_CASE("oracle: noise-free it removes every deterministic error, noisy it leaves the spec's white noise") {
  sim::ImuSpec spec = sim::xsens_mti_g710_nonlinear();
  sim::ScenarioOptions o;
  o.duration_scale = 0.05;
  o.noise = false;
  const Recording clean = sim::simulate(spec, "step-rates", 3, o);
  const eval::CorrectionError raw = eval::correction_error(clean, 1.0);
  const eval::CorrectionError none = eval::correction_error(eval::oracle_correction(clean), 1.0);
  CHECK(raw.gyro.all.rms > 100.0);  // deg/h: the nonlinear sensor is far from its truth
  CHECK(none.gyro.all.rms < 1e-6);
  CHECK(none.accel.all.rms < 1e-6);

  o.noise = true;
  const Recording noisy = sim::simulate(spec, "step-rates", 3, o);
  const eval::CorrectionError floor = eval::correction_error(eval::oracle_correction(noisy), 1.0);
  // White gyro noise: 1 deg/sqrt(h) at 200 Hz = 4.11e-3 rad/s = 848 deg/h per sample.
  const double white = spec.gyro.white_density * std::sqrt(spec.rate_hz) * eval::kDegPerHourPerRadPerS;
  CHECK(floor.gyro.all.rms == Approx(white).epsilon(0.03));
  CHECK(floor.gyro.all.rms_window < 0.2 * white);  // a 1 s mean takes white noise down by sqrt(200)

  Recording no_meta = noisy;
  no_meta.metadata.erase("imu_spec");
  CHECK_THROWS_WITH(eval::oracle_correction(no_meta), Contains("imu_spec"));
}

TEST_CASE("evaluate: the truth calibration of a linear sensor through the runtime equals the oracle") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();  // linear errors only: M, b
  sim::ScenarioOptions o;
  o.duration_scale = 0.05;
  const Recording rec = sim::simulate(spec, "step-rates", 5, o);
  const std::vector<eval::NamedBlob> blobs = {
      {"truth", encode_blob(calibration_to_model(spec.truth())), "truth"}};
  const eval::TestEvaluation ev = eval::evaluate_recording(rec, blobs, {});
  REQUIRE(ev.find("raw"));
  REQUIRE(ev.find("truth"));
  REQUIRE(ev.find("oracle"));
  CHECK(ev.find("truth classical") == nullptr);  // no network, no classical-part row
  const double model = ev.find("truth")->error.gyro.all.rms_window;
  const double oracle = ev.find("oracle")->error.gyro.all.rms_window;
  CHECK(model == Approx(oracle).epsilon(0.01));  // float32 runtime vs exact inverse
  CHECK(ev.find("raw")->error.gyro.all.rms_window > 10.0 * oracle);
  const std::string table = eval::evaluation_table(ev);
  CHECK_THAT(table, Contains("oracle"));
  CHECK_THAT(table, Contains("deg/h"));
  const auto j = eval::evaluation_to_json({ev}, {});
  CHECK(j["format"] == "imucal.evaluation");
  CHECK(j["tests"][0]["rows"][1]["name"] == "truth");
}
