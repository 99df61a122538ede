// Issue #11: train and evaluate on `imucal align`'s output work as on the simulator's truth. Two
// simulated dynamic recordings (train, test; tests/unit/align_sim_case.hpp) each get a reference IMU
// on its own clock (offset, skew, own rate and jitter; gyro noise 3e-4 rad/s, accel 0.01 m/s^2);
// the IMU files carry no truth. `imucal align` writes their truth; a linear dense correction is
// trained on the aligned train file and on the simulator-truth train file, and both are evaluated
// on the test file's simulator truth and on its aligned truth (RMS of 1 s window means, deg/h).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "../unit/align_sim_case.hpp"
#include "cli_run.hpp"

namespace {

double gyro_window_rms(const std::string& json_path, const std::string& row) {
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(json_path));
  for (const auto& r : j.at("tests").at(0).at("rows")) {
    if (r.at("name") == row) return r.at("gyro").at("all").at("rms_window_deg_h").get<double>();
  }
  FAIL("no row " << row << " in " << json_path);
  return 0.0;
}

}  // namespace

TEST_CASE("train and evaluate on aligned truth as on simulator truth", "[align][functional]") {
  using namespace imucal::host;
  cli::TempDir d;
  for (const char* part : {"train", "test"}) {
    align_sim::Case c =
        align_sim::make_case(std::string(part) == "train" ? 11 : 12, 0.3, d.path().string(), true);
    c.clock.noise = 3e-4;
    write_csv(d / (std::string(part) + "_ref.csv"), align::simulated_reference(c.imu, c.clock));
    write_csv(d / (std::string(part) + "_sim.csv"), c.imu);
    write_csv(d / (std::string(part) + "_imu.csv"), align_sim::without_truth(c.imu));
    const cli::Result a = cli::run("align -i '" + d / (std::string(part) + "_imu.csv") + "' --reference '" +
                                       d / (std::string(part) + "_ref.csv") + "' -o '" +
                                       d / (std::string(part) + "_aligned.csv") + "'",
                                   d);
    INFO(a.err);
    REQUIRE(a.status == 0);
    std::printf("%s: %s", part, a.out.c_str());
  }
  for (const char* truth : {"sim", "aligned"}) {
    cli::write_text(d / "cfg.json", std::string(R"({ "data": { "train": ["train_)") + truth + R"(.csv"] },
      "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
      "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"],
                 "layers": [ { "type": "dense", "out": 3, "activation": "none" } ] },
      "training": { "max_epochs": 40, "rate_hz": 200 } })");
    const cli::Result t = cli::run(
        "train -q --config '" + d / "cfg.json" + "' -o '" + d / (std::string("m_") + truth + ".json") + "'",
        d);
    INFO(t.err);
    REQUIRE(t.status == 0);
    for (const char* on : {"sim", "aligned"}) {
      const cli::Result e = cli::run("evaluate -i '" + d / (std::string("test_") + on + ".csv") + "' -m '" +
                                         d / (std::string("m_") + truth + ".bin") + "' --name m --json '" +
                                         d / (std::string("e_") + truth + "_" + on + ".json") + "'",
                                     d);
      INFO(e.err);
      REQUIRE(e.status == 0);
    }
  }
  const double sim_sim = gyro_window_rms(d / "e_sim_sim.json", "m");
  const double al_sim = gyro_window_rms(d / "e_aligned_sim.json", "m");
  const double al_al = gyro_window_rms(d / "e_aligned_aligned.json", "m");
  const double sim_al = gyro_window_rms(d / "e_sim_aligned.json", "m");
  const double raw = gyro_window_rms(d / "e_sim_sim.json", "raw");
  std::printf(
      "gyro RMS of 1 s means, deg/h (trained on / evaluated on): sim/sim %.1f, aligned/sim %.1f, sim/aligned "
      "%.1f, aligned/aligned %.1f; raw %.1f\n",
      sim_sim, al_sim, sim_al, al_al, raw);
  CHECK(al_sim < 0.2 * raw);                        // the correction works
  CHECK(std::abs(al_sim / sim_sim - 1.0) <= 0.10);  // trained on aligned truth as on simulator truth
  CHECK(std::abs(al_al / al_sim - 1.0) <= 0.10);    // evaluated on aligned truth as on simulator truth
}
