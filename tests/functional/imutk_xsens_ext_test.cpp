// imu_tk's Xsens MTi sample data (../shared/data/ext/imutk-xsens, PROVENANCE.md): raw 16-bit counts,
// 50 s static then ~37 hand-placed poses. The multi-position fit (calib/multi_position.hpp) must
// find the poses and land within 0.3 % of the datasheet sensitivities quoted there:
// accel diag(415, 413, 415) counts per m/s^2, gyro diag(4778, 4758, 4766) counts per rad/s.
#include <catch2/catch.hpp>

#include "cli_run.hpp"
#include "model/calibration.hpp"

#include <cstdio>

#include "calib/multi_position.hpp"
#include "io/readers/read_recording.hpp"

using namespace imucal::host;

namespace {
const std::string kDir = std::string(IMUCAL_EXT_DATA) + "/imutk-xsens/";
}

TEST_CASE("imutk-xsens: multi-position sensitivities within 0.3 % of the datasheet",
          "[ext][multi_position]") {
  readers::ReadOptions ro;
  ro.acc_path = kDir + "xsens_acc.mat";
  ro.gyro_path = kDir + "xsens_gyro.mat";
  const Recording rec = readers::read_recording("imutk", "", ro);
  REQUIRE(rec.rows() == 51175);
  CHECK(rec.metadata.at("accel_units") == "counts");
  calib::MultiPositionOptions opt;
  opt.gravity = 9.81744;
  opt.detect.init_static_s = 50.0;
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, opt);
  const double acc_ref[3] = {415, 413, 415}, gyr_ref[3] = {4778, 4758, 4766};
  std::printf("imutk-xsens: %zu poses (k = %g), accel rms %.4g m/s2, gyro rms %.4g rad\n", r.poses.size(),
              r.multiplier, r.accel_residual_rms, r.gyro_residual_rms);
  for (const auto& t : r.search)
    std::printf("  k %g poses %zu cond %g rms %g dof %g\n", t.multiplier, t.poses, t.condition,
                t.residual_rms, t.residual_dof_rms);
  for (int i = 0; i < 3; ++i) {
    std::printf("  axis %d: accel M %.3f (+-%.3f) b %.2f | gyro M %.2f (+-%.2f) b %.2f\n", i,
                r.accel.matrix(i, i), r.accel.matrix_sigma(i, i), r.accel.bias(i), r.gyro.matrix(i, i),
                r.gyro.matrix_sigma(i, i), r.gyro.bias(i));
    CHECK(std::abs(r.accel.matrix(i, i) / acc_ref[i] - 1) < 0.003);
    CHECK(std::abs(r.gyro.matrix(i, i) / gyr_ref[i] - 1) < 0.003);
  }
  CHECK(r.poses.size() >= 30);
  CHECK(r.accel_residual_rms < 0.05);
}

TEST_CASE("imutk-xsens: the documented imucal calibrate command", "[ext][cli][multi_position]") {
  cli::TempDir d;
  const cli::Result r = cli::run("calibrate --method multi-position --format imutk --acc '" + kDir +
                                     "xsens_acc.mat' --gyro '" + kDir +
                                     "xsens_gyro.mat' --gravity 9.81744 "
                                     "--init-static 50 -o '" +
                                     d / "cal.json" + "'",
                                 d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("40 static poses") && Catch::Contains("gravity residual rms") &&
                        Catch::Contains("m/s2"));
  const Calibration cal = read_calibration(d / "cal.json");
  CHECK(cal.accel.units == "counts");
  CHECK(std::abs(cal.accel.matrix(1, 1) / 413.0 - 1) < 0.003);
  CHECK(std::abs(cal.gyro.matrix(2, 2) / 4766.0 - 1) < 0.003);
  CHECK(cal.quality["poses"].size() == 40);
  CHECK(cal.quality["accel"]["residual_rms_units"] == "m/s2");
  CHECK(cal.quality["gyro"]["sigma"]["matrix"][0][0].get<double>() > 0);
}
