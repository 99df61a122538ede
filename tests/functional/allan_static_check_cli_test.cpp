// `imucal allan` on input that must not give a plausible wrong answer: a dynamic and a rate-table
// run from `imucal simulate` are refused (exit 1, one line naming what moved and --allow-motion);
// with --allow-motion they run and warn that the fit does not hold (the residual) and that N or B
// is pinned; a constant channel gets no fit while the other axes do (and are plotted); the Kalibr yaml never
// writes a random walk of 0 and says so; a filtered simulator run has its filter band detected.
// Before these checks the dynamic run gave white noise 0 and a fit residual of 10^3-10^5 % with exit 0.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "cli_run.hpp"

namespace {

const cli::TempDir& dir() {
  static const cli::TempDir d;
  return d;
}

std::string q(const std::string& p) { return "'" + p + "'"; }

// A simulated recording, made once per name.
std::string simulated(const std::string& name, const std::string& args) {
  const std::string path = dir() / (name + ".csv");
  if (!cli::exists(path)) {
    const cli::Result r = cli::run("simulate " + args + " -o " + q(path), dir());
    INFO(r.err);
    REQUIRE(r.status == 0);
  }
  return path;
}

}  // namespace

TEST_CASE("allan refuses a dynamic and a rate-table run, and --allow-motion warns", "[allan][static]") {
  const std::string dyn = simulated("dyn", "--scenario dynamic --preset mpu6050-class --seed 3");
  const cli::Result r = cli::run("allan -i " + q(dyn) + " -o " + q(dir() / "dyn.json"), dir());
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("not a static recording"));
  CHECK_THAT(r.err, Catch::Contains("--allow-motion"));
  CHECK_FALSE(cli::exists(dir() / "dyn.json"));

  const cli::Result a = cli::run("allan -i " + q(dyn) + " --allow-motion -o " + q(dir() / "dyn.json"), dir());
  INFO(a.err);
  REQUIRE(a.status == 0);
  CHECK_THAT(a.err, Catch::Contains("warning: not static (--allow-motion given"));
  CHECK_THAT(a.err, Catch::Contains("rms relative residual"));
  CHECK_THAT(a.out, Catch::Contains("MOTION (allowed by --allow-motion)"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir() / "dyn.json"));
  CHECK(j["static_check"]["static"] == false);
  CHECK(j["static_check"]["motion_allowed"] == true);
  bool warned = false;
  for (const auto& [axis, f] : j["noise_fit"].items()) warned = warned || !f["warnings"].empty();
  CHECK(warned);

  // Rate table about each axis: the labels say so; without labels the gyro means do.
  const std::string rt = simulated("rt", "--scenario rate-test --preset mpu6050-class --duration-scale 0.1");
  const cli::Result b = cli::run("allan -i " + q(rt) + " -o " + q(dir() / "rt.json"), dir());
  CHECK(b.status == 1);
  CHECK_THAT(b.err, Catch::Contains("rotations among them"));
  // The same run without its label column (the 9th field, after temp).
  std::istringstream in(cli::slurp(rt));
  std::string line, unlabelled;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '#') {
      std::size_t at = 0;
      for (int k = 0; k < 8; ++k) at = line.find(',', at) + 1;
      line.erase(at, line.find(',', at) + 1 - at);
    }
    unlabelled += line + "\n";
  }
  cli::write_text(dir() / "rt_nolabel.csv", unlabelled);
  const cli::Result c =
      cli::run("allan -i " + q(dir() / "rt_nolabel.csv") + " -o " + q(dir() / "rt.json"), dir());
  CHECK(c.status == 1);
  CHECK_THAT(c.err, Catch::Contains("deg/s from the record's median"));
}

TEST_CASE("allan: a constant channel gets no fit, the other axes do", "[allan][static]") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1e-3);
  std::string text = "t,gx,gy,gz\n";
  char line[128];
  for (int i = 0; i < 30000; ++i) {
    // One draw a statement (the order of a call's arguments is unspecified): gz first, then gx,
    // the order gcc gave the former snprintf(..., g(rng), g(rng)), so every build writes this file.
    const double gz = g(rng);
    const double gx = g(rng);
    std::snprintf(line, sizeof line, "%.2f,%.9g,0.0012,%.9g\n", i * 0.01, gx, gz);
    text += line;
  }
  cli::write_text(dir() / "const.csv", text);
  const cli::Result r = cli::run("allan -i " + q(dir() / "const.csv") + " -o " + q(dir() / "const.json") +
                                     " --kalibr " + q(dir() / "c.yaml") + " --plot " + q(dir() / "c.png"),
                                 dir());
  INFO(r.err);
  REQUIRE(r.status == 0);
  // The plot too: the constant channel's panel says so, the other axes are drawn.
  CHECK(cli::slurp(dir() / "c.png").substr(1, 3) == "PNG");
  CHECK_THAT(r.err, Catch::Contains("gy: no noise fit (the other axes are fitted): a constant channel"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir() / "const.json"));
  CHECK(j["noise_fit_failed"].contains("gy"));
  CHECK_FALSE(j["noise"].contains("gy"));
  for (const char* a : {"gx", "gz"}) {
    INFO(a);
    // 1e-3 rad/s per sample at 100 Hz: N = 1e-4 rad/s/sqrt(Hz).
    CHECK(j["noise"][a]["white"]["value"].get<double>() == Approx(1e-4).epsilon(0.05));
    CHECK(j["slope_readings"][a]["white"]["value"].get<double>() == Approx(1e-4).epsilon(0.05));
    CHECK(j["noise_fit"][a]["cut"] == "none");
  }
  // White noise only: the fit pins K at 0; the yaml carries the bound from the longest tau.
  const std::string y = cli::slurp(dir() / "c.yaml");
  CHECK_THAT(y, Catch::Contains("the bound from the longest tau"));
  const auto at = y.find("\ngyroscope_random_walk: ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(y.substr(at + 24)) > 0.0);
}

TEST_CASE("allan detects a simulated sensor filter band and leaves it out of the fit", "[allan][static]") {
  const std::string f = simulated("filt",
                                  "--scenario static --preset mpu6050-class --duration 300 "
                                  "--sensor-filter-hz 20");
  CHECK_THAT(cli::slurp(f), Catch::Contains("# sensor_filter_hz=20"));
  const cli::Result r = cli::run("allan -i " + q(f) + " --columns gx,ax -o " + q(dir() / "filt.json"), dir());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("below the white-noise line"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir() / "filt.json"));
  for (const char* a : {"gx", "ax"}) {
    INFO(a);
    CHECK(j["noise_fit"][a]["cut"] == "detected");
    CHECK(j["noise_fit"][a]["points_excluded"].get<int>() > 3);
    const auto& used = j["noise_fit"][a]["curve"]["used"];
    CHECK(used.front() == false);
    CHECK(used.back() == true);
  }
  // The flag sets the cut: 10 / F.
  const cli::Result h =
      cli::run("allan -i " + q(f) + " --columns gx --filter-hz 20 -o " + q(dir() / "filt2.json"), dir());
  REQUIRE(h.status == 0);
  const nlohmann::json k = nlohmann::json::parse(cli::slurp(dir() / "filt2.json"));
  CHECK(k["noise_fit"]["gx"]["tau_cut"].get<double>() == Approx(0.5));
  CHECK(k["noise_fit"]["gx"]["cut"] == "--filter-hz");
  // The simulator refuses a filter at or above Nyquist.
  const cli::Result bad = cli::run(
      "simulate --scenario static --duration 10 --sensor-filter-hz 100 -o " + q(dir() / "bad.csv"), dir());
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("below Nyquist"));
}
