// The three-way comparison of docs/evaluation.md at test size (scripts/nn-comparison.sh is the full one,
// docs/evaluation.md): on the simulated sensor with nonlinear and temperature errors, a hybrid model
// (least-squares Eq. 2.14 fit + residual FNN 7->32->3 trained with Levenberg-Marquardt on dynamic motion)
// corrects unseen trajectories of the thesis's 5.3.4 kinds (-1..+2 rad/s steps, another dynamic
// motion) to within 10 % of the oracle on the RMS of 1 s error means, and beats its own classical
// part by far. Everything goes through the real path: simulate -> train -> blob -> target runtime.
#include <catch2/catch.hpp>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "eval/evaluation.hpp"
#include "model/blob_file.hpp"
#include "sim/simulate.hpp"
#include "train/model_export.hpp"
#include "train/trainer.hpp"

using namespace imucal::host;
using nlohmann::json;

namespace {

Recording dynamic_run(std::uint64_t motion_seed, double amplitude, double start_c, double delta_c,
                      double swing_c, std::uint64_t seed) {
  sim::ImuSpec spec = sim::xsens_mti_g710_nonlinear();
  spec.temperature.start_c = start_c;
  spec.temperature.warmup_delta_c = delta_c;
  spec.temperature.swing_c = swing_c;
  spec.temperature.swing_period_s = 300.0;
  sim::ScenarioOptions o;
  o.motion_seed = motion_seed;
  o.motion_amplitude = amplitude;
  return sim::simulate(spec, "dynamic", seed, o);
}

}  // namespace

TEST_CASE("hybrid correction within 10 % of the oracle on unseen 5.3.4-style trajectories") {
  // Training: four dynamic runs of 420 s, other motions than the tests', 20..36 degC.
  const std::vector<Recording> train = {
      dynamic_run(201, 1.2, 20, 16, 2, 1), dynamic_run(202, 1.8, 36, -16, 2, 2),
      dynamic_run(203, 1.5, 28, 0, 8, 3), dynamic_run(204, 2.0, 24, 10, 3, 4)};
  const json cfg_json = {
      {"data", {{"train", {"in-process"}}}},
      {"calibration", "fit"},
      {"target", {{"kind", "rate"}, {"columns", {"true_gx", "true_gy", "true_gz"}}}},
      {"model",
       {{"inputs", {"gx", "gy", "gz", "ax", "ay", "az", "temp"}},
        {"outputs", {"gx", "gy", "gz"}},
        {"mode", "residual"},
        {"layers", json::array({{{"type", "dense"}, {"out", 16}, {"activation", "tanh"}},
                                {{"type", "dense"}, {"out", 3}, {"activation", "none"}}})}}},
      {"training",
       {{"optimizer", "lm"},
        {"max_epochs", 40},
        {"split", {0.8, 0.2}},
        {"split_blocks", 20},
        {"sample_stride", 4},
        {"validation_patience", 0},
        {"seed", 1}}}};
  const train::TrainConfig cfg = train::parse_train_config(cfg_json, "test config");
  const train::TrainResult r = train::train_network(cfg, train);
  const std::vector<eval::NamedBlob> blobs = {{"hybrid", encode_blob(train::to_model(r, cfg)), "hybrid"}};

  // Unseen: -1..+2 rad/s in 60 steps of 12 s (z up, the preset's warm-up), and the thesis's dynamic
  // motion (seed 0), both with their own noise seeds.
  sim::ScenarioOptions steps;
  steps.step_rates = sim::linspace(-1.0, 2.0, 60);
  steps.duration_scale = 0.1;
  const Recording test_steps = sim::simulate(sim::xsens_mti_g710_nonlinear(), "step-rates", 22, steps);
  const Recording test_dynamic = sim::simulate(sim::xsens_mti_g710_nonlinear(), "dynamic", 23, {});

  for (const Recording* test : {&test_steps, &test_dynamic}) {
    const eval::TestEvaluation ev = eval::evaluate_recording(*test, blobs, {});
    std::printf("%s", eval::evaluation_table(ev).c_str());
    const double oracle = ev.find("oracle")->error.gyro.all.rms_window;
    const double hybrid = ev.find("hybrid")->error.gyro.all.rms_window;
    const double classical = ev.find("hybrid classical")->error.gyro.all.rms_window;
    const double raw = ev.find("raw")->error.gyro.all.rms_window;
    INFO(test->source << ": oracle " << oracle << ", hybrid " << hybrid << ", classical " << classical
                      << " deg/h");
    CHECK(hybrid <= 1.10 * oracle);
    CHECK(hybrid < 0.6 * classical);
    CHECK(classical < raw);
  }
}
