// `imucal calibrate --method multi-position` end to end on simulated csv recordings
// (sim/multi_position_scenario.hpp): the initial static time comes from the csv metadata, the
// poses are listed, and too few orientations fail with one line naming the poses to add.
#include <catch2/catch.hpp>

#include "cli_run.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

using namespace imucal::host;

TEST_CASE("imucal calibrate --method multi-position on a simulated csv session", "[cli][multi_position]") {
  cli::TempDir d;
  sim::MultiPositionScenario sc;
  sc.poses = 24;
  sc.noise = false;
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  write_csv(d / "mp.csv", sim::simulate_multi_position(spec, 9, sc));
  const cli::Result r =
      cli::run("calibrate --method multi-position -i '" + d / "mp.csv" + "' -o '" + d / "cal.json" + "'", d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("25 static poses") && Catch::Contains("pose 24"));
  const Calibration cal = read_calibration(d / "cal.json");
  CHECK(cal.quality["method"] == "multi-position");
  CHECK(cal.quality["init_static_s"] == 30.0);  // from the csv metadata
  // Noise-free: the gyro bias (not frame-dependent) comes back exactly.
  CHECK((cal.gyro.bias - spec.gyro.bias).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("imucal calibrate --method multi-position with too few orientations: one line, the poses to add",
          "[cli][multi_position]") {
  cli::TempDir d;
  sim::MultiPositionScenario sc;
  sc.poses = 6;
  write_csv(d / "six.csv", sim::simulate_multi_position(sim::xsens_mti_g710(), 9, sc));
  const cli::Result r =
      cli::run("calibrate --method multi-position -i '" + d / "six.csv" + "' -o '" + d / "cal.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("six.csv") && Catch::Contains("add a pose with"));
  CHECK_FALSE(cli::exists(d / "cal.json"));
}

TEST_CASE("imucal calibrate --method multi-position refuses an --init-static that runs into the motion",
          "[cli][multi_position]") {
  cli::TempDir d;
  sim::MultiPositionScenario sc;  // a 30 s rest, then turns
  sc.poses = 14;
  write_csv(d / "mp.csv", sim::simulate_multi_position(sim::xsens_mti_g710(), 9, sc));
  const std::string in =
      "calibrate --method multi-position -i '" + d / "mp.csv" + "' -o '" + d / "cal.json" + "'";
  cli::Result r = cli::run(in + " --init-static 29", d);
  INFO(r.err);
  REQUIRE(r.status == 0);  // inside the rest: taken
  // 4 s into the motion (took its variance into every threshold before: motion in the poses).
  r = cli::run(in + " --init-static 34", d);
  CHECK(r.status != 0);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err,
             Catch::Contains("the initial static period (--init-static 34 s) moves from about t = 29.") &&
                 Catch::Contains("give --init-static"));
}
