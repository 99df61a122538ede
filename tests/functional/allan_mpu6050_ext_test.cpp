// `imucal allan` on a real MEMS part: the MPU-6050 static log of ../shared/data/ext/cuyo-mpu6050
// (example_data_tinit_calc.csv, 449 s at 100 Hz, raw counts read with the nominal 131 LSB/(deg/s)
// and 16384 LSB/g). The record passes the static check; no filter band is found (its short-tau
// deviations lie on the white-noise line); on every axis the edf-weighted fit's N agrees with the
// IEEE 952 -1/2 line reading (-1 % .. +2 %) and no fitted term exceeds its slope-reading bound; the
// Kalibr yaml has non-zero random walks. The log's moving files (a hand-made 90 deg turn, the
// 10-pose calibration log) are refused as not static.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <string>

#include "cli_run.hpp"

namespace {

const std::string kDir = std::string(IMUCAL_EXT_DATA) + "/cuyo-mpu6050/";
const std::string kCounts = " --gyro-counts-per-deg-s 131 --accel-counts-per-g 16384";

}  // namespace

TEST_CASE("allan on the MPU-6050 static log: fit and IEEE 952 readings agree", "[allan][ext]") {
  cli::TempDir d;
  const cli::Result r =
      cli::run("allan --format cuyo -i '" + kDir + "example_data_tinit_calc.csv'" + kCounts + " -o '" +
                   (d / "a.json") + "' --kalibr '" + (d / "imu.yaml") + "'",
               d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  INFO(r.out);
  CHECK_THAT(r.out, Catch::Contains("IEEE 952 -1/2 line at 1 s"));
  CHECK_THAT(r.out, Catch::Contains("deg/sqrt(h)"));
  CHECK_THAT(r.out, Catch::Contains("ug/sqrt(Hz)"));
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(d / "a.json"));
  CHECK(j["static_check"]["static"] == true);
  CHECK(j["static_check"]["checked"] == nlohmann::json::array({"gyro", "accel"}));
  for (const char* a : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    INFO(a);
    const auto& f = j["noise_fit"][a];
    const auto& s = j["slope_readings"][a];
    CHECK(f["cut"] == "none");
    CHECK(f["rms_rel_residual"].get<double>() < 0.05);
    const double n_fit = j["noise"][a]["white"]["value"].get<double>();
    CHECK(s["white"]["on_slope"] == true);
    // The reading bounds N from above (Q adds at the shortest taus): within -1 % .. +2 % of the fit.
    CHECK(s["white"]["value"].get<double>() >= 0.99 * n_fit);
    CHECK(s["white"]["value"].get<double>() <= 1.02 * n_fit);
    CHECK(s["white"]["lo"].get<double>() < s["white"]["value"].get<double>());
    CHECK(s["white"]["hi"].get<double>() > s["white"]["value"].get<double>());
    // Each reading bounds its term: the fit stays below the upper limit.
    CHECK(j["noise"][a]["bias_instability"]["value"].get<double>() <=
          s["bias_instability"]["hi"].get<double>());
    CHECK(j["noise"][a]["random_walk"]["value"].get<double>() <= s["random_walk"]["hi"].get<double>());
  }
  const std::string y = cli::slurp(d / "imu.yaml");
  for (const char* k : {"\ngyroscope_random_walk: ", "\naccelerometer_random_walk: "}) {
    const auto at = y.find(k);
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(y.substr(at + std::string(k).size())) > 0.0);
  }
}

TEST_CASE("allan refuses the MPU-6050 logs with motion", "[allan][ext]") {
  cli::TempDir d;
  for (const char* f : {"imu_90_x_rot.csv", "example_data_calibration.csv"}) {
    INFO(f);
    const cli::Result r =
        cli::run("allan --format cuyo -i '" + kDir + f + "'" + kCounts + " -o '" + (d / "m.json") + "'", d);
    CHECK(r.status == 1);
    CHECK(cli::lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("not a static recording: g"));
    CHECK_FALSE(cli::exists(d / "m.json"));
  }
}
