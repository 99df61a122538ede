// `imucal demo`: the committed models/ files are exactly what it produces (a format- and
// result-freeze test), and on the simulated default grade it meets the accuracy goals of docs/calibration.md:
// accel bias <= 50 ug, gyro bias <= 10 deg/h, scale factors <= 100 ppm, non-orthogonality
// <= 0.2 mrad, and the runtime's corrected error is at the noise floor.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "../functional/cli_run.hpp"
#include "calib/calibrate.hpp"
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

TEST_CASE("a flicker excess not resolved from 0 is taken at its bound, marked in the demo and in CAL.json",
          "[demo][sigma]") {
  // The default seed's static poses give the gyro y and z a flicker excess <= 0: c is then its
  // 1-sigma bound (calib/correlated_noise.hpp), not 0. With c = 0 their sigmas were white-noise ones
  // (gyro bias y: 1.595 deg/h against an error of 6.335, 4.0 sigma); at the bound 4.183 (1.5 sigma).
  const demo::DemoResult r = demo::run_demo(demo::DemoOptions{});
  const calib::CorrelatedNoise& c = r.lsq.correlated;
  CHECK(c.gyro_at_bound == (std::array<bool, 3>{false, true, true}));
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(c.gyro(Eigen::Index(i)) > 0.0);
    CHECK(c.accel(Eigen::Index(i)) > 0.0);
    if (c.gyro_at_bound[i]) CHECK(c.gyro(Eigen::Index(i)) == c.gyro_sigma(Eigen::Index(i)));
    CHECK_FALSE(r.lsq.gyro_no_flicker[i]);  // every sigma has a flicker part now
    CHECK_FALSE(r.lsq.accel_no_flicker[i]);
  }
  CHECK_FALSE(std::any_of(c.accel_at_bound.begin(), c.accel_at_bound.end(), [](bool b) { return b; }));
  const std::string report = demo::format_report(r);
  CHECK(report.find("4.183+") != std::string::npos);
  CHECK(report.find("+ flicker at its bound in this 1-sigma") != std::string::npos);
  CHECK(report.find("* no flicker") == std::string::npos);
  const auto& q = r.lsq.calibration.quality;
  CHECK(q.at("gyro").at("correlated_excess").at("at_bound_axes") == nlohmann::json::array({"y", "z"}));
  CHECK_FALSE(q.at("accel").at("correlated_excess").contains("at_bound_axes"));
  CHECK_FALSE(q.at("gyro").at("sigma").contains("no_flicker_axes"));
  bool noted = false;
  for (const auto& n : q.at("notes"))
    noted = noted || n.get<std::string>().rfind(std::string(calib::kExcessBoundNote) + "gyro y, z", 0) == 0;
  CHECK(noted);
}
