// `imucal train` end to end: the example config of docs/training.md (LSTM 7->16 -> dense 16->3, residual over
// a fitted calibration) on short simulated recordings writes MODEL.json (imucal.model v1, read
// back by the shared model_json parser), MODEL.bin and the CSV log; a bad config fails with one
// line naming the file and the key, and writes no model.
#include <catch2/catch.hpp>
#include <cmath>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "imucal/capacity.hpp"
#include "model/blob_file.hpp"
#include "model/model_json.hpp"

namespace {

std::string example_config(const std::string& train_files, int epochs) {
  return R"({ "data": { "train": )" + train_files + R"(, "format": "csv" },
  "calibration": "fit",
  "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
  "model": { "inputs": ["gx","gy","gz","ax","ay","az","temp"], "outputs": ["gx","gy","gz"], "mode": "residual",
             "layers": [ { "type": "lstm", "hidden_size": 16 }, { "type": "dense", "out": 3, "activation": "none" } ] },
  "training": { "optimizer": "adam", "max_epochs": )" +
         std::to_string(epochs) + R"(, "mini_batch_size": 32, "sequence_length": 200,
                "initial_learn_rate": 0.003, "learn_rate_schedule": "piecewise", "learn_rate_drop_factor": 0.5,
                "learn_rate_drop_period": 10, "loss": "mse", "split": [0.8, 0.2], "seed": 1 } })";
}

}  // namespace

TEST_CASE("imucal train: the documented example config -> model JSON, blob and log", "[functional][train]") {
  cli::TempDir dir;
  REQUIRE(
      cli::run("simulate --scenario dynamic --duration-scale 0.05 --seed 3 -o '" + (dir / "dyn.csv") + "'",
               dir)
          .status == 0);
  cli::write_text(dir / "cfg.json", example_config(R"(["dyn.csv"])", 3));
  const cli::Result r =
      cli::run("train --config '" + (dir / "cfg.json") + "' -o '" + (dir / "m.json") + "'", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("imucal train: 3 epochs") != std::string::npos);
  CHECK(r.out.find('\r') == std::string::npos);  // not a terminal: no progress bar
  REQUIRE(cli::exists(dir / "m.json"));
  REQUIRE(cli::exists(dir / "m.bin"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir / "m.json"));
  CHECK(j["format"] == "imucal.model");
  CHECK(j["version"] == 1);
  CHECK(j["nn"]["mode"] == "residual");
  CHECK(j["nn"]["layers"][0]["weight_hh"].size() == 64);
  CHECK(j["nn"]["layers"][0]["weight_hh"][0].size() == 16);
  CHECK(j["training"]["epochs"] == 3);
  const imucal::Model m = imucal::host::model_from_json(j, "m.json");
  CHECK(m.nn.n_layers == 2);
  CHECK(m.nn.n_inputs == 7);
  const auto blob = imucal::host::read_blob_file(dir / "m.bin");
  CHECK(imucal::host::decode_blob(blob, "m.bin")->nn.n_weights == m.nn.n_weights);
  // The CSV log: header + one row per epoch.
  std::istringstream log(cli::slurp(dir / "m.train.csv"));
  std::string line;
  std::getline(log, line);
  CHECK(line ==
        "epoch,learn_rate,train_loss,train_rmse,validation_loss,validation_rmse,train_rmse_gx,train_rmse_gy,"
        "train_rmse_gz,validation_rmse_gx,validation_rmse_gy,validation_rmse_gz");
  int rows = 0;
  while (std::getline(log, line)) {
    ++rows;
    // The per-output RMSEs (rad/s) combine to train_rmse: sqrt of the mean of their squares.
    std::vector<double> v;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(c.empty() ? NAN : std::stod(c));
    REQUIRE(v.size() == 12);
    CHECK(std::sqrt((v[6] * v[6] + v[7] * v[7] + v[8] * v[8]) / 3) == Approx(v[3]).epsilon(1e-6));
    CHECK(std::sqrt((v[9] * v[9] + v[10] * v[10] + v[11] * v[11]) / 3) == Approx(v[5]).epsilon(1e-6));
  }
  CHECK(rows == 3);
  // Same config, same seed: the same bytes.
  REQUIRE(
      cli::run("train -q --config '" + (dir / "cfg.json") + "' -o '" + (dir / "m2.json") + "'", dir).status ==
      0);
  CHECK(cli::slurp(dir / "m.json") == cli::slurp(dir / "m2.json"));
  // init_from retrains the model with new options (thesis 5.5.2).
  nlohmann::json c2 = nlohmann::json::parse(example_config(R"(["dyn.csv"])", 1));
  c2["training"]["init_from"] = "m.json";
  c2["training"]["initial_learn_rate"] = 0.001;
  cli::write_text(dir / "cfg2.json", c2.dump());
  const cli::Result r2 =
      cli::run("train --config '" + (dir / "cfg2.json") + "' -o '" + (dir / "m3.json") + "'", dir);
  INFO(r2.err);
  CHECK(r2.status == 0);
}

TEST_CASE("imucal train: bad config is one line naming file and key, no model written",
          "[functional][train]") {
  cli::TempDir dir;
  nlohmann::json c = nlohmann::json::parse(example_config(R"(["missing.csv"])", 1));
  c["training"]["learn_rate_drop_factr"] = 0.5;
  cli::write_text(dir / "cfg.json", c.dump());
  const cli::Result r =
      cli::run("train --config '" + (dir / "cfg.json") + "' -o '" + (dir / "m.json") + "'", dir);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK(r.err.find("cfg.json") != std::string::npos);
  CHECK(r.err.find("training.learn_rate_drop_factr") != std::string::npos);
  CHECK(!cli::exists(dir / "m.json"));
  // A missing recording names the file.
  c["training"].erase("learn_rate_drop_factr");
  cli::write_text(dir / "cfg.json", c.dump());
  const cli::Result r2 =
      cli::run("train --config '" + (dir / "cfg.json") + "' -o '" + (dir / "m.json") + "'", dir);
  CHECK(r2.status == 1);
  CHECK(r2.err.find("missing.csv") != std::string::npos);
  CHECK(!cli::exists(dir / "m.json"));
}

TEST_CASE("imucal train: a network beyond the runtime's capacity gets MODEL.json, no blob, a warning",
          "[functional][train]") {
  cli::TempDir dir;
  REQUIRE(
      cli::run("simulate --scenario step-rates --duration-scale 0.01 --seed 3 -o '" + (dir / "sr.csv") + "'",
               dir)
          .status == 0);
  nlohmann::json c = nlohmann::json::parse(example_config(R"(["sr.csv"])", 2));
  c["calibration"] = "none";
  c["model"]["inputs"] = {"gx", "gy", "gz"};
  c["model"]["layers"] =
      nlohmann::json::array({{{"type", "dense"}, {"out", imucal::kMaxNnWidth + 1}, {"activation", "tanh"}},
                             {{"type", "dense"}, {"out", 3}}});
  c["training"] = {{"optimizer", "lm"}, {"max_epochs", 2}, {"split", {0.6, 0.2, 0.2}}, {"seed", 1}};
  cli::write_text(dir / "cfg.json", c.dump());
  const cli::Result r =
      cli::run("train --config '" + (dir / "cfg.json") + "' -o '" + (dir / "f.json") + "'", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("no blob written") != std::string::npos);
  CHECK(!cli::exists(dir / "f.bin"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir / "f.json"));
  CHECK(j["nn"]["layers"][0]["out"] == imucal::kMaxNnWidth + 1);
  CHECK(j["nn"]["layers"][0]["weight"].size() == imucal::kMaxNnWidth + 1);
  CHECK(j["training"].contains("test_rmse"));
}
