// The Universidad Nacional de Cuyo MPU-6050 logs (../shared/data/ext/cuyo-mpu6050, PROVENANCE.md):
// raw counts at 100 Hz, 36.5 s initial static (from the file's metadata rows), 10 poses. The
// multi-position fit runs and reports; the nominal sensitivities are 16384 counts/g = 1670.7
// counts per m/s^2 and 131 counts/(deg/s) = 7505.7 counts per rad/s (datasheet typical, +-3 %).
#include "cli_run.hpp"
#include "model/calibration.hpp"

#include <cstdio>

#include "calib/multi_position.hpp"
#include "io/readers/read_recording.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

TEST_CASE("cuyo-mpu6050: the 10-pose log calibrates and reports", "[ext][multi_position]") {
  const Recording rec = readers::read_recording(
      "cuyo", std::string(IMUCAL_EXT_DATA) + "/cuyo-mpu6050/example_data_calibration.csv", {});
  CHECK(rec.metadata.at("init_static_s") == "36.5");
  CHECK(rec.metadata.at("rate_hz") == "100");
  calib::MultiPositionOptions opt;
  opt.gravity = 9.80665;
  opt.detect.init_static_s = 36.5;
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, opt);
  std::printf("cuyo: %zu poses (k = %g, condition %.3g), accel rms %.4g m/s2, gyro rms %.4g rad\n",
              r.poses.size(), r.multiplier, r.geometry_condition, r.accel_residual_rms, r.gyro_residual_rms);
  for (const auto& t : r.search)
    std::printf("  k %g poses %zu cond %g dof-rms %g\n", t.multiplier, t.poses, t.condition,
                t.residual_dof_rms);
  for (int i = 0; i < 3; ++i) {
    std::printf("  axis %d: accel M %.2f (+-%.2f) b %.1f | gyro M %.1f (+-%.1f) b %.2f\n", i,
                r.accel.matrix(i, i), r.accel.matrix_sigma(i, i), r.accel.bias(i), r.gyro.matrix(i, i),
                r.gyro.matrix_sigma(i, i), r.gyro.bias(i));
    CHECK(std::abs(r.accel.matrix(i, i) / (16384.0 / 9.80665) - 1) < 0.05);
    CHECK(std::abs(r.gyro.matrix(i, i) / (131.0 * 180.0 / M_PI) - 1) < 0.05);
  }
  CHECK(r.poses.size() >= 10);
  // Ten poses leave the accel fit ill-conditioned: it runs, and says which orientation would help.
  std::printf("  warning: %s\n", r.warning.c_str());
  CHECK_THAT(r.warning, Catch::Contains("add a pose with"));
}

TEST_CASE("cuyo-mpu6050: the documented imucal calibrate command (init static from the metadata)",
          "[ext][cli][multi_position]") {
  cli::TempDir d;
  const cli::Result r = cli::run(
      "calibrate --method multi-position --format cuyo -i '" + std::string(IMUCAL_EXT_DATA) +
          "/cuyo-mpu6050/example_data_calibration.csv' --gravity 9.80665 -o '" + d / "cal.json" + "'",
      d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("10 static poses") && Catch::Contains("warning: ill-conditioned"));
  const Calibration cal = read_calibration(d / "cal.json");
  CHECK(cal.quality["init_static_s"] == 36.5);
  CHECK_THAT(cal.quality["warning"].get<std::string>(), Catch::Contains("add a pose with"));
}
