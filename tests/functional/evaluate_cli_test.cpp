// `imucal evaluate` end to end: simulate -> export the truth -> evaluate with --json (rows, units,
// the truth blob at the oracle's level), and bad input: one line naming the file, exit != 0, no
// JSON left behind.
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

using nlohmann::json;

TEST_CASE("imucal evaluate: the truth calibration of a linear sensor scores like the oracle",
          "[cli][evaluate]") {
  const cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario step-rates --duration-scale 0.05 --seed 3 -o '" + d / "steps.csv" +
                       "' --truth '" + d / "truth.json" + "'",
                   d)
              .status == 0);
  REQUIRE(cli::run("export -i '" + d / "truth.json" + "' -o '" + d / "truth.bin" + "'", d).status == 0);
  const cli::Result r = cli::run("evaluate -i '" + d / "steps.csv" + "' -m '" + d / "truth.bin" +
                                     "' --name truth --json '" + d / "eval.json" + "'",
                                 d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("deg/h") && Catch::Contains("oracle") && Catch::Contains("truth"));
  const json j = json::parse(cli::slurp(d / "eval.json"));
  CHECK(j["format"] == "imucal.evaluation");
  CHECK(j["version"] == 1);
  CHECK(j["window_s"] == 1.0);
  const json& rows = j["tests"][0]["rows"];
  REQUIRE(rows.size() == 3);  // raw, truth (no network: no classical row), oracle
  CHECK(rows[0]["name"] == "raw");
  CHECK(rows[1]["name"] == "truth");
  CHECK(rows[2]["name"] == "oracle");
  const double truth = rows[1]["gyro"]["all"]["rms_window_deg_h"].get<double>();
  const double oracle = rows[2]["gyro"]["all"]["rms_window_deg_h"].get<double>();
  CHECK(truth == Approx(oracle).epsilon(0.01));
  CHECK(rows[0]["gyro"]["all"]["rms_window_deg_h"].get<double>() > 10 * oracle);
  CHECK(rows[1]["accel"]["all"].contains("rms_window_ug"));
}

TEST_CASE("imucal evaluate on bad input: one line naming the file, no JSON", "[cli][evaluate]") {
  const cli::TempDir d;
  cli::write_text(d / "no_truth.csv", "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.8\n0.005,0,0,0,0,0,9.8\n");
  cli::Result r = cli::run("evaluate -i '" + d / "no_truth.csv" + "' --json '" + d / "eval.json" + "'", d);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("no_truth.csv") && Catch::Contains("true_gx"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(cli::exists(d / "eval.json"));

  cli::write_text(d / "bad.bin", "not a blob");
  REQUIRE(cli::run("simulate --scenario static --duration 2 -o '" + d / "s.csv" + "'", d).status == 0);
  r = cli::run(
      "evaluate -i '" + d / "s.csv" + "' -m '" + d / "bad.bin" + "' --json '" + d / "eval.json" + "'", d);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("bad.bin"));
  CHECK_FALSE(cli::exists(d / "eval.json"));

  r = cli::run("evaluate -i '" + d / "s.csv" + "' -m '" + d / "bad.bin" + "' --name a --name b", d);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--name"));
}
