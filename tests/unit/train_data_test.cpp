// Trainer data handling: the config schema of docs/training.md, contiguous splits, z-score statistics
// fitted on the training part only, the classical "fit" calibration, the strapdown mask, and
// determinism (same seed, same weights) of a tiny end-to-end train on simulated step-rates data.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "calib/truth_calibration.hpp"
#include "io/errors.hpp"
#include "sim/simulate.hpp"
#include "train/config.hpp"
#include "train/dataset.hpp"
#include "train/model_export.hpp"
#include "train/trainer.hpp"

using namespace imucal;
using namespace imucal::host;
using namespace imucal::host::train;
using nlohmann::json;

namespace {

// The example config of docs/training.md.
const char* kDocsExample = R"({ "data": { "train": ["x_up.csv", "y_up.csv", "z_up.csv"], "format": "csv" },
  "calibration": "fit",
  "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
  "model": { "inputs": ["gx","gy","gz","ax","ay","az","temp"], "outputs": ["gx","gy","gz"], "mode": "residual",
             "layers": [ { "type": "lstm", "hidden_size": 16 }, { "type": "dense", "out": 3, "activation": "none" } ] },
  "training": { "optimizer": "adam", "max_epochs": 30, "mini_batch_size": 32, "sequence_length": 1000,
                "initial_learn_rate": 0.003, "learn_rate_schedule": "piecewise", "learn_rate_drop_factor": 0.5,
                "learn_rate_drop_period": 10, "loss": "mse", "split": [0.8, 0.2], "seed": 1 } })";

// 1.4 % of a noise-free step-rates run, and the example config turned into a dense 3->hidden->3
// residual net trained with Levenberg-Marquardt (60/20/20 split), for the LM tests below.
Recording short_clean_step_rates() {
  sim::ScenarioOptions o;
  o.duration_scale = 0.02;
  o.noise = false;
  return sim::simulate(sim::xsens_mti_g710(), "step-rates", 7, o);
}

json dense_lm_config(int hidden, int epochs) {
  json j = json::parse(kDocsExample);
  j["calibration"] = "none";
  j["model"]["inputs"] = {"gx", "gy", "gz"};
  j["model"]["mode"] = "residual";
  j["model"]["layers"] = json::array({{{"type", "dense"}, {"out", hidden}, {"activation", "tanh"}},
                                      {{"type", "dense"}, {"out", 3}, {"activation", "none"}}});
  j["training"] = {{"optimizer", "lm"}, {"max_epochs", epochs}, {"split", {0.6, 0.2, 0.2}}, {"seed", 1}};
  return j;
}

Recording ramp_recording(std::size_t n) {
  Recording r;
  r.source = "ramp";
  std::vector<double> t(n), v(n), z(n, 0.0), g(n, 9.8);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = 0.01 * static_cast<double>(k);
    v[k] = static_cast<double>(k);
  }
  for (const char* c : {"gx", "gy"}) r.set_numeric(c, z);
  r.set_numeric("t", t);
  r.set_numeric("gz", v);
  r.set_numeric("ax", z);
  r.set_numeric("ay", z);
  r.set_numeric("az", g);
  r.set_numeric("true_gz", v);
  return r;
}

}  // namespace

TEST_CASE("the docs/training.md example config parses with every key", "[train][config]") {
  const TrainConfig c = parse_train_config(json::parse(kDocsExample), "dir/cfg.json");
  CHECK(c.train_files.size() == 3);
  CHECK(c.calibration == "fit");
  CHECK(c.target == TargetKind::kRate);
  CHECK(c.inputs.size() == 7);
  CHECK(c.mode == NnMode::kResidual);
  REQUIRE(c.layers.size() == 2);
  CHECK(c.layers[0].type == LayerType::kLstm);
  CHECK(c.layers[0].size == 16);
  CHECK(c.max_epochs == 30);
  CHECK(c.mini_batch_size == 32);
  CHECK(c.sequence_length == 1000);
  CHECK(c.initial_learn_rate == 0.003);
  CHECK(c.piecewise);
  CHECK(c.learn_rate_drop_factor == 0.5);
  CHECK(c.learn_rate_drop_period == 10);
  CHECK(c.loss == LossKind::kMse);
  CHECK(c.split == std::vector<double>{0.8, 0.2});
  CHECK(c.seed == 1);
  CHECK(resolve_path(c, "x_up.csv") == "dir/x_up.csv");
}

TEST_CASE("config errors name the key", "[train][config]") {
  json j = json::parse(kDocsExample);
  j["training"]["max_epoch"] = 3;
  CHECK_THROWS_WITH(parse_train_config(j, "c.json"),
                    Catch::Contains("'training.max_epoch' is not a known key"));
  j = json::parse(kDocsExample);
  j["training"]["split"] = {0.5, 0.2};
  CHECK_THROWS_WITH(parse_train_config(j, "c.json"), Catch::Contains("training.split"));
  j = json::parse(kDocsExample);
  j["training"]["optimizer"] = "lm";
  CHECK_THROWS_WITH(parse_train_config(j, "c.json"), Catch::Contains("lm trains feed-forward"));
  j = json::parse(kDocsExample);
  j["model"]["layers"][1]["out"] = 2;
  CHECK_THROWS_WITH(parse_train_config(j, "c.json"), Catch::Contains("model.layers"));
  j = json::parse(kDocsExample);
  j["target"] = {{"kind", "angle"}, {"column", "true_heading"}, {"axis", "gz"}};
  CHECK_THROWS_WITH(parse_train_config(j, "c.json"), Catch::Contains("model.outputs"));
}

TEST_CASE("split: contiguous blocks; z-score fitted on the training block only", "[train][data]") {
  json j = json::parse(kDocsExample);
  j["model"]["inputs"] = {"gz"};
  j["model"]["outputs"] = {"gz"};
  j["model"]["mode"] = "replace";
  j["model"]["layers"] = json::array({{{"type", "dense"}, {"out", 1}}});
  j["target"]["columns"] = {"true_gz"};
  j["training"]["split"] = {0.6, 0.2, 0.2};
  const TrainConfig c = parse_train_config(j, "c.json");
  const Recording rec = ramp_recording(1000);
  const std::vector<Series> s{build_series(rec, Calibration{}, c)};
  const Windows w = split_windows(s, c.split, 1);
  REQUIRE(w.part[0].size() == 600);
  REQUIRE(w.part[1].size() == 200);
  REQUIRE(w.part[2].size() == 200);
  CHECK(w.part[0].front().start == 0);
  CHECK(w.part[0].back().start == 599);
  CHECK(w.part[1].front().start == 600);
  CHECK(w.part[2].front().start == 800);
  const Normalisation z = fit_normalisation(s, w.part[0], c);
  // gz = 0..599 on the training block: mean 299.5, population std sqrt((600^2 - 1) / 12).
  CHECK(z.in_mean(0) == Approx(299.5));
  CHECK(z.in_std(0) == Approx(std::sqrt((600.0 * 600.0 - 1.0) / 12.0)));
  CHECK(z.out_mean(0) == Approx(299.5));
  // Windows of 64 samples never cross a block boundary; the last one of a block is short.
  const Windows w64 = split_windows(s, c.split, 64);
  CHECK(w64.part[0].back().start + w64.part[0].back().len == 600);
  CHECK(w64.part[1].front().start == 600);
  // split_blocks 2: [0,300) train, [300,400) validation, [400,500) test, then the same from 500.
  const Windows w2 = split_windows(s, c.split, 1, 2);
  REQUIRE(w2.part[0].size() == 600);
  CHECK(w2.part[0][299].start == 299);
  CHECK(w2.part[0][300].start == 500);
  CHECK(w2.part[1].front().start == 300);
  CHECK(w2.part[2].back().start == 999);
}

TEST_CASE("fit calibration recovers the simulator's truth on dynamic data", "[train][data]") {
  sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  o.noise = false;
  const Recording rec = sim::simulate(spec, "dynamic", 3, o);
  const Calibration cal = calib::fit_truth_calibration({rec}, "test");
  const Calibration truth = spec.truth();
  std::printf("fit calibration: |dM_g| %.2e |db_g| %.2e |dM_a| %.2e |db_a| %.2e\n",
              (cal.gyro.matrix - truth.gyro.matrix).norm(), (cal.gyro.bias - truth.gyro.bias).norm(),
              (cal.accel.matrix - truth.accel.matrix).norm(), (cal.accel.bias - truth.accel.bias).norm());
  CHECK((cal.gyro.matrix - truth.gyro.matrix).norm() < 1e-4);
  CHECK((cal.gyro.bias - truth.gyro.bias).norm() < 1e-5);
  CHECK((cal.accel.matrix - truth.accel.matrix).norm() < 1e-4);
  CHECK((cal.accel.bias - truth.accel.bias).norm() < 1e-4);
}

TEST_CASE("strapdown mask: held angles from labels, transitions out", "[train][data]") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.02;
  const Recording rec = sim::simulate(sim::xsens_mti_g710(), "heading-steps", 1, o);
  json j = json::parse(kDocsExample);
  j["target"] = {{"kind", "angle"}, {"column", "true_heading"}, {"axis", "gz"}};
  j["model"]["inputs"] = {"gx", "gy", "gz"};
  j["model"]["outputs"] = {"gz"};
  j["model"]["layers"][1]["out"] = 1;
  const TrainConfig c = parse_train_config(j, "c.json");
  const Series s = build_series(rec, Calibration{}, c);
  const auto& label = rec.text.at("label");
  std::size_t held = 0;
  for (std::size_t k = 0; k < rec.rows(); ++k) {
    CHECK((s.mask(static_cast<Eigen::Index>(k)) == 1.0) == !label[k].empty());
    held += !label[k].empty();
  }
  CHECK(held > 0);
  CHECK(held < rec.rows());
}

TEST_CASE("tiny end-to-end train on step-rates: deterministic, learns, exports", "[train][e2e]") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.02;  // 60 holds of 2.4 s at 200 Hz
  const Recording rec = sim::simulate(sim::xsens_mti_g710(), "step-rates", 7, o);
  json j = json::parse(kDocsExample);
  j["data"]["train"] = {"step-rates"};
  j["calibration"] = "none";
  j["model"]["inputs"] = {"gx", "gy", "gz"};
  j["model"]["mode"] = "replace";
  j["model"]["layers"][0]["hidden_size"] = 8;
  j["training"]["max_epochs"] = 4;
  j["training"]["sequence_length"] = 100;
  j["training"]["mini_batch_size"] = 16;
  j["training"]["initial_learn_rate"] = 0.01;
  j["training"]["dropout"] = 0.1;
  const TrainConfig c = parse_train_config(j, "c.json");
  const TrainResult a = train_network(c, {rec});
  const TrainResult b = train_network(c, {rec});
  REQUIRE(a.history.size() == 4);
  CHECK(a.net.params == b.net.params);  // bit-identical for the same seed
  json j2 = j;
  j2["training"]["seed"] = 2;
  const TrainResult d = train_network(parse_train_config(j2, "c.json"), {rec});
  CHECK(!(d.net.params == a.net.params));
  std::printf("e2e step-rates lstm 3->8: train loss %.4g -> %.4g, validation rmse %.4g -> %.4g rad/s\n",
              a.history.front().train_loss, a.history.back().train_loss, a.history.front().validation_rmse,
              a.history.back().validation_rmse);
  CHECK(a.history.back().train_loss < a.history.front().train_loss);
  const json m = to_model_json(a, c);
  CHECK(m["format"] == "imucal.model");
  CHECK(m["nn"]["layers"][0]["type"] == "lstm");
  CHECK(m["nn"]["layers"][0]["weight_ih"].size() == 32);
  CHECK(m["nn"]["mode"] == "replace");
  // Only the training block's statistics: the input std of gz over the first 80 %.
  CHECK(m["nn"]["input_std"][2].get<double>() == Approx(a.norm.in_std(2)).epsilon(1e-6));
}

TEST_CASE("Levenberg-Marquardt through train_network on a dense net", "[train][e2e]") {
  const Recording rec = short_clean_step_rates();
  json j = dense_lm_config(10, 20);
  const TrainResult r = train_network(parse_train_config(j, "c.json"), {rec});
  std::printf("e2e lm dense 3->10->3 noise-free: train rmse %.3e -> %.3e rad/s, test rmse %.3e\n",
              r.history.front().train_rmse, r.history.back().train_rmse, r.test_rmse);
  CHECK(r.history.back().train_rmse < 1e-4);  // bias + scale are smooth: a tiny net removes them
}

TEST_CASE("sample_stride thins every part of a dense-only rate target, and is refused elsewhere",
          "[train][config]") {
  const Recording rec = short_clean_step_rates();
  json j = dense_lm_config(4, 1);
  const TrainResult all = train_network(parse_train_config(j, "c.json"), {rec});
  j["training"]["sample_stride"] = 5;
  const TrainResult thin = train_network(parse_train_config(j, "c.json"), {rec});
  CHECK(thin.train_samples == (all.train_samples + 4) / 5);
  CHECK(thin.validation_samples == (all.validation_samples + 4) / 5);
  CHECK(thin.test_samples == (all.test_samples + 4) / 5);

  json lstm = json::parse(kDocsExample);
  lstm["training"]["sample_stride"] = 2;
  CHECK_THROWS_WITH(parse_train_config(lstm, "c.json"), Catch::Matchers::Contains("training.sample_stride"));
  json zero = j;
  zero["training"]["sample_stride"] = 0;
  CHECK_THROWS_AS(parse_train_config(zero, "c.json"), InputError);
}
