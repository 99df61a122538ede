// imucal (mad-lab-fau) example sessions (../shared/data/ext/imucal-ferraris, PROVENANCE.md).
// Session A: our Ferraris fit (calib/ferraris.hpp) equals the peer's regression result
// expected_example_cal_annotated_session.json mapped into our model to 1e-6 relative:
//   M_a = K_a R_a (counts per m/s^2), b_a, G = K_ga, b_g, M_g = K_g R_g * 180/pi (counts per rad/s:
//   the peer's gyro unit is deg/s, ours rad/s). Session B (m/s^2, deg/s, section list) runs.
#include <catch2/catch.hpp>

#include "cli_run.hpp"
#include "model/calibration.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calib/ferraris.hpp"
#include "io/readers/read_recording.hpp"

using namespace imucal::host;
using nlohmann::json;

namespace {

const std::string kDir = std::string(IMUCAL_EXT_DATA) + "/imucal-ferraris/";

Eigen::Matrix3d mat(const json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}
Eigen::Vector3d vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

double rel(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& ref) {
  return (ours - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("imucal-ferraris session A equals the peer's expected calibration to 1e-6", "[ext][ferraris]") {
  readers::ReadOptions ro;
  ro.rate_hz = 204.8;
  const Recording rec = readers::read_recording("imucal", kDir + "annotated_session.csv", ro);
  calib::FerrarisOptions fo;
  fo.gravity = 9.81;
  fo.rotation_rad = -360.0 * M_PI / 180.0;
  fo.rate_hz = 204.8;
  const Calibration cal = calib::calibrate_ferraris(rec, calib::sections_from_labels(rec), fo);

  json ref;
  std::ifstream(kDir + "expected_example_cal_annotated_session.json") >> ref;
  const Eigen::Matrix3d ma = mat(ref["K_a"]) * mat(ref["R_a"]);
  const Eigen::Matrix3d mg = mat(ref["K_g"]) * mat(ref["R_g"]) * (180.0 / M_PI);
  std::printf("session A: rel. differences M_a %.2g b_a %.2g M_g %.2g b_g %.2g G %.2g\n",
              rel(cal.accel.matrix, ma), rel(cal.accel.bias, vec(ref["b_a"])), rel(cal.gyro.matrix, mg),
              rel(cal.gyro.bias, vec(ref["b_g"])), rel(cal.g_sensitivity, mat(ref["K_ga"])));
  CHECK(rel(cal.accel.matrix, ma) < 1e-6);
  CHECK(rel(cal.accel.bias, vec(ref["b_a"])) < 1e-6);
  CHECK(rel(cal.gyro.matrix, mg) < 1e-6);
  CHECK(rel(cal.gyro.bias, vec(ref["b_g"])) < 1e-6);
  CHECK(rel(cal.g_sensitivity, mat(ref["K_ga"])) < 1e-6);
  CHECK(cal.has_g_sensitivity);
  CHECK(cal.accel.units == "counts");
  CHECK(cal.gyro.units == "counts");
}

TEST_CASE("imucal-ferraris session B (SI and deg/s, section list) runs", "[ext][ferraris]") {
  readers::ReadOptions ro;
  ro.rate_hz = 102.4;
  ro.units.gyro = readers::GyroUnit::kDegPerS;
  ro.units.accel = readers::AccelUnit::kMPerS2;
  const Recording rec = readers::read_recording("imucal", kDir + "example_ferraris_session.csv", ro);
  REQUIRE(rec.rows() == 10376);
  calib::FerrarisOptions fo;
  fo.gravity = 9.81;
  fo.rotation_rad = -2 * M_PI;
  fo.rate_hz = 102.4;
  const Calibration cal = calib::calibrate_ferraris(
      rec, calib::read_section_list(kDir + "example_ferraris_session_list.json"), fo);
  std::printf(
      "session B: M_a diag %.5f %.5f %.5f, b_a %.4f %.4f %.4f m/s2; M_g diag %.5f %.5f %.5f, b_g %.3g %.3g "
      "%.3g rad/s\n",
      cal.accel.matrix(0, 0), cal.accel.matrix(1, 1), cal.accel.matrix(2, 2), cal.accel.bias(0),
      cal.accel.bias(1), cal.accel.bias(2), cal.gyro.matrix(0, 0), cal.gyro.matrix(1, 1),
      cal.gyro.matrix(2, 2), cal.gyro.bias(0), cal.gyro.bias(1), cal.gyro.bias(2));
  CHECK(cal.accel.units == "m/s2");
  CHECK(cal.gyro.units == "rad/s");
  // Already-calibrated SI data: near identity (the sign of the rotations sits in M_g's diagonal).
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(cal.accel.matrix(i, i) - 1.0) < 0.1);
    CHECK(std::abs(std::abs(cal.gyro.matrix(i, i)) - 1.0) < 0.1);
  }
}

TEST_CASE("imucal-ferraris: the documented imucal calibrate commands (sessions A and B)",
          "[ext][cli][ferraris]") {
  cli::TempDir d;
  cli::Result r = cli::run("calibrate --method ferraris --format imucal -i '" + kDir +
                               "annotated_session.csv' --rate 204.8 --gravity 9.81 --rotation-deg -360 -o '" +
                               d / "a.json" + "'",
                           d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  json ref;
  std::ifstream(kDir + "expected_example_cal_annotated_session.json") >> ref;
  const Calibration a = read_calibration(d / "a.json");
  CHECK(rel(a.accel.matrix, mat(ref["K_a"]) * mat(ref["R_a"])) < 1e-6);
  CHECK(rel(a.gyro.matrix, mat(ref["K_g"]) * mat(ref["R_g"]) * (180.0 / M_PI)) < 1e-6);
  CHECK(rel(a.g_sensitivity, mat(ref["K_ga"])) < 1e-6);
  CHECK(rel(a.accel.bias, vec(ref["b_a"])) < 1e-6);
  CHECK(rel(a.gyro.bias, vec(ref["b_g"])) < 1e-6);

  r = cli::run(
      "calibrate --method ferraris --format imucal -i '" + kDir +
          "example_ferraris_session.csv' --sections '" + kDir +
          "example_ferraris_session_list.json' --rate 102.4 --gyro-units deg/s --accel-units m/s2 -o '" +
          d / "b.json" + "'",
      d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Calibration b = read_calibration(d / "b.json");
  CHECK(b.gyro.units == "rad/s");
  CHECK(b.has_g_sensitivity);

  // Six-position on session B: its poses are hand-held, not level, so the accel pose means miss
  // any M x + b by tens of times their noise (pose misfit 50 / 29 / 18): said on the console, the
  // sigmas being optimistic by that factor.
  r = cli::run("calibrate --method six-position --format imucal -i '" + kDir +
                   "example_ferraris_session.csv' --rate 102.4 --gyro-units deg/s --accel-units m/s2 "
                   "--segments auto -o '" +
                   d / "six.json" + "'",
               d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out,
             Catch::Contains("warning: pose misfit: accel x, y, z: the pose means miss the best linear "
                             "fit M x + b by "));
  const Calibration six = read_calibration(d / "six.json");
  for (int i = 0; i < 3; ++i) CHECK(six.quality["accel"]["misfit_ratio"][i].get<double>() > 10.0);

  // A missing section: one line naming the file and the pose to add, no output.
  r = cli::run("calibrate --method ferraris --format imucal -i '" + kDir +
                   "example_ferraris_session.csv' --rate 102.4 -o '" + d / "c.json" + "'",
               d);
  CHECK(r.status != 0);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("example_ferraris_session.csv"));
  CHECK_FALSE(cli::exists(d / "c.json"));
}
