// The MPU-6050 log of ../shared/data/ext/cuyo-mpu6050 read with its datasheet sensitivities
// (131 counts per deg/s, 16384 counts per g; --gyro-counts-per-deg-s, --accel-counts-per-g): the
// multi-position fit in SI equals the fit in counts divided by the nominal sensitivity (M_SI =
// M_counts / k, b_SI = b_counts / k, the same poses), the calibration says rad/s and m/s2, and the
// static log's white noise through `allan` lands at the datasheet's order (0.005 deg/s/sqrt(Hz) =
// 0.3 deg/sqrt(h), 400 ug/sqrt(Hz)).
#include <cmath>
#include <nlohmann/json.hpp>

#include "calib/multi_position.hpp"
#include "cli_run.hpp"
#include "io/readers/read_recording.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

TEST_CASE("cuyo-mpu6050 with nominal sensitivities: the SI fit is the counts fit / k", "[ext][formats]") {
  const std::string path = std::string(IMUCAL_EXT_DATA) + "/cuyo-mpu6050/example_data_calibration.csv";
  readers::ReadOptions si;
  si.units.gyro_counts_per_deg_s = 131.0;
  si.units.accel_counts_per_g = 16384.0;
  const Recording rc = readers::read_recording("cuyo", path, {});
  const Recording rs = readers::read_recording("cuyo", path, si);
  CHECK(rs.metadata.at("gyro_units") == "rad/s");
  CHECK(rs.metadata.at("accel_units") == "m/s2");
  calib::MultiPositionOptions opt;
  opt.gravity = 9.80665;
  opt.detect.init_static_s = 36.5;
  const calib::MultiPositionResult c = calib::calibrate_multi_position(rc, opt);
  const calib::MultiPositionResult s = calib::calibrate_multi_position(rs, opt);
  REQUIRE(c.poses.size() == s.poses.size());
  const double ka = 16384.0 / 9.80665, kg = 131.0 * 180.0 / M_PI;
  for (int i = 0; i < 3; ++i) {
    CHECK(s.accel.matrix(i, i) == Approx(c.accel.matrix(i, i) / ka).epsilon(2e-3));
    CHECK(s.gyro.matrix(i, i) == Approx(c.gyro.matrix(i, i) / kg).epsilon(2e-3));
    CHECK(s.accel.bias(i) == Approx(c.accel.bias(i) / ka).epsilon(2e-3));
  }
  CHECK(s.calibration.accel.units == "m/s2");
  CHECK(s.calibration.gyro.units == "rad/s");
}

TEST_CASE("cuyo-mpu6050 static log through allan with nominal sensitivities", "[ext][formats][allan]") {
  cli::TempDir d;
  const cli::Result r = cli::run("allan --format cuyo -i '" + std::string(IMUCAL_EXT_DATA) +
                                     "/cuyo-mpu6050/imu_static_test.csv' --gyro-counts-per-deg-s 131 "
                                     "--accel-counts-per-g 16384 -o '" +
                                     (d / "a.json") + "'",
                                 d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(d / "a.json"));
  for (const char* g : {"gx", "gy", "gz"}) {
    const double arw = j["noise"][g]["white"]["customary"].get<double>();  // deg/sqrt(h)
    CHECK(arw > 0.1);
    CHECK(arw < 1.0);
  }
  for (const char* a : {"ax", "ay", "az"}) {
    const double vrw = j["noise"][a]["white"]["customary"].get<double>();  // ug/sqrt(Hz)
    CHECK(vrw > 100);
    CHECK(vrw < 1000);
  }
  // Counts without a sensitivity are refused, saying what to give.
  const cli::Result c = cli::run(
      "allan --format cuyo -i '" + std::string(IMUCAL_EXT_DATA) + "/cuyo-mpu6050/imu_static_test.csv'", d);
  CHECK(c.status == 1);
  CHECK_THAT(c.err, Catch::Contains("--gyro-counts-per-deg-s N"));
}
