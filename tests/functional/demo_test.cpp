// `imucal demo`: the committed models/ files are exactly what it produces (a format- and
// result-freeze test), and on the simulated default grade it meets the accuracy goals of docs/calibration.md:
// accel bias <= 50 ug, gyro bias <= 10 deg/h, scale factors <= 100 ppm, non-orthogonality
// <= 0.2 mrad, and the runtime's corrected error is at the noise floor.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "../functional/cli_run.hpp"
#include "demo/demo.hpp"
#include "model/earth.hpp"

using namespace imucal::host;

namespace {
const double kRadSToDegH = 180.0 / kPi * 3600.0;
const double kMs2ToUg = 1e6 / kStandardGravity;

void check_goals(const demo::DemoResult& r) {
  const SensorCal& tg = r.truth.gyro;
  const SensorCal& ta = r.truth.accel;
  const SensorCal& g = r.lsq.calibration.gyro;
  const SensorCal& a = r.lsq.calibration.accel;
  for (int i = 0; i < 3; ++i) {
    INFO("axis " << i);
    CHECK(std::abs(g.bias(i) - tg.bias(i)) * kRadSToDegH <= 10.0);
    CHECK(std::abs(a.bias(i) - ta.bias(i)) * kMs2ToUg <= 50.0);
    CHECK(std::abs(g.matrix(i, i) - tg.matrix(i, i)) * 1e6 <= 100.0);
    CHECK(std::abs(a.matrix(i, i) - ta.matrix(i, i)) * 1e6 <= 100.0);
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      CHECK(std::abs(g.matrix(i, j) - tg.matrix(i, j)) * 1e3 <= 0.2);
      CHECK(std::abs(a.matrix(i, j) - ta.matrix(i, j)) * 1e3 <= 0.2);
    }
    // Corrected within 1 % of the floor; raw clearly above it.
    CHECK(r.corrected.gyro(i) <= 1.01 * r.floor.gyro(i));
    CHECK(r.corrected.accel(i) <= 1.01 * r.floor.accel(i));
    CHECK(r.raw.accel(i) > 5 * r.floor.accel(i));
  }
  CHECK(r.flagged_samples == 0);
}
}  // namespace

TEST_CASE("models/ holds exactly what `imucal demo` produces", "[demo][freeze]") {
  cli::TempDir d;
  demo::DemoOptions opt;
  opt.out_dir = d.path().string();
  const demo::DemoResult r = demo::run_demo(opt);
  REQUIRE(r.written.size() == 4);
  for (const std::string& path : r.written) {
    const std::string name = path.substr(path.find_last_of('/') + 1);
    INFO(name << " differs from models/: if the change is deliberate, regenerate with "
                 "`build/bin/imucal demo --out-dir models` and commit it");
    REQUIRE(cli::slurp(path) == cli::slurp(std::string(IMUCAL_SOURCE_DIR) + "/models/" + name));
  }
  check_goals(r);
}

TEST_CASE("demo accuracy goals hold for other seeds", "[demo]") {
  for (std::uint64_t seed : {2u, 3u}) {
    INFO("seed " << seed);
    demo::DemoOptions opt;
    opt.seed = seed;
    check_goals(demo::run_demo(opt));
  }
}

TEST_CASE("`imucal demo` prints the tables with units", "[demo][cli]") {
  cli::TempDir d;
  const auto r = cli::run("demo --out-dir '" + d.path().string() + "'", d);
  REQUIRE(r.status == 0);
  for (const char* s : {"gyro bias x       deg/h", "accel scale z     ppm", "gyro N_xy         mrad",
                        "noise only", "gyro z   deg/h", "accel x  ug"}) {
    INFO(s);
    CHECK(r.out.find(s) != std::string::npos);
  }
  CHECK(cli::exists(d / "xsens-mti-g-710-default.bin"));
}

TEST_CASE("a 1-sigma that leaves the flicker out is marked, in the demo and in CAL.json", "[demo][sigma]") {
  // The default seed's static poses give the gyro y and z a flicker excess <= 0 (clipped at 0):
  // their sigmas are white-noise ones (gyro bias y: 1.6 deg/h against an error of 6.3).
  const demo::DemoResult r = demo::run_demo(demo::DemoOptions{});
  for (int i = 0; i < 3; ++i) {
    CHECK(r.lsq.gyro_no_flicker[std::size_t(i)] == !(r.lsq.correlated.gyro(i) > 0.0));
    CHECK(r.lsq.accel_no_flicker[std::size_t(i)] == !(r.lsq.correlated.accel(i) > 0.0));
  }
  CHECK(r.lsq.gyro_no_flicker == (std::array<bool, 3>{false, true, true}));
  const std::string report = demo::format_report(r);
  CHECK(report.find("1.595*") != std::string::npos);
  CHECK(report.find("* no flicker in this 1-sigma") != std::string::npos);
  const auto axes = r.lsq.calibration.quality.at("gyro").at("sigma").at("no_flicker_axes");
  CHECK(axes == nlohmann::json::array({"y", "z"}));
  CHECK_FALSE(r.lsq.calibration.quality.at("accel").at("sigma").contains("no_flicker_axes"));
}
