// A small run directory for the report tests: the demo's CAL.json, the Allan JSON of a short
// static run, a two-epoch training (gyro and accel outputs) and `evaluate --json --series` of a
// short dynamic run with the demo's blob and the trained one. Each step is an ordinary imucal
// command; a failure names the step.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "cli_run.hpp"

namespace report_test {

inline void run_ok(const std::string& args, const cli::TempDir& dir) {
  const cli::Result r = cli::run(args, dir);
  INFO(args << "\n" << r.err);
  REQUIRE(r.status == 0);
}

// Writes DIR/run/{demo/, allan.json, model.json + model.train.csv, eval.json, series.csv};
// `with_allan_and_training`: false for the smaller set (calibration and evaluation only).
inline std::string make_run_dir(const cli::TempDir& dir, bool with_allan_and_training) {
  const std::string run = dir / "run";
  std::filesystem::create_directories(run);
  run_ok("demo --duration-scale 0.3 --out-dir '" + run + "/demo'", dir);
  run_ok("simulate --scenario dynamic --duration-scale 0.2 --seed 3 -o '" + (dir / "test.csv") + "'", dir);
  std::string models = " -m '" + run + "/demo/xsens-mti-g-710-default.bin' --name lsq";
  if (with_allan_and_training) {
    run_ok("simulate --scenario static --duration 200 -o '" + (dir / "static.csv") + "'", dir);
    run_ok("allan -i '" + (dir / "static.csv") + "' -o '" + run + "/allan.json'", dir);
    cli::write_text(run + "/train.cfg.json", R"({ "data": { "train": [")" + (dir / "test.csv") + R"("] },
  "calibration": "fit",
  "target": { "kind": "rate", "columns": ["true_gx","true_gy","true_gz","true_ax","true_ay","true_az"] },
  "model": { "inputs": ["gx","gy","gz","ax","ay","az"], "outputs": ["gx","gy","gz","ax","ay","az"],
             "mode": "residual", "layers": [ { "type": "dense", "out": 6, "activation": "none" } ] },
  "training": { "optimizer": "adam", "max_epochs": 2, "mini_batch_size": 256, "initial_learn_rate": 0.001,
                "split": [0.8, 0.2], "seed": 1 } })");
    run_ok("train -q --config '" + run + "/train.cfg.json' -o '" + run + "/model.json'", dir);
    models += " -m '" + run + "/model.bin' --name hybrid";
  }
  run_ok("evaluate -i '" + (dir / "test.csv") + "'" + models + " --json '" + run + "/eval.json' --series '" +
             run + "/series.csv'",
         dir);
  return run;
}

}  // namespace report_test
