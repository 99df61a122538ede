// `imucal calibrate` end to end: writes CAL.json from csv recordings, reads latitude from the
// metadata, fails with one line naming the file and writes nothing on bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../unit/calib_synth.hpp"
#include "cli_run.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace fs = std::filesystem;
using namespace imucal::host;

using cli::Result;

TEST_CASE("imucal calibrate writes CAL.json for every method", "[cli][calibrate]") {
  const cli::TempDir tmp;
  const fs::path dir = tmp.path();
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  Recording rec = calib_synth::make_recording(truth, so);
  rec.metadata["latitude_deg"] = "90";
  write_csv((dir / "in.csv").string(), rec);
  for (const char* method : {"lsq", "rate-test", "six-position"}) {
    INFO(method);
    const fs::path out = dir / (std::string(method) + ".json");
    const Result r = cli::run(std::string("calibrate --method ") + method + " -i " +
                                  (dir / "in.csv").string() + " -o " + out.string() + " --segments auto",
                              tmp);
    REQUIRE(r.status == 0);
    const Calibration cal = read_calibration(out.string());
    CHECK((cal.gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((cal.accel.bias - truth.accel_b).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(cal.quality["method"] == method);
    CHECK(cal.quality["latitude_source"] == "metadata");
    CHECK(cal.quality["segment_detection"][0]["source"] == "auto");
    CHECK(cal.quality["segments"].size() == 12);
    // Noise-free: no flicker excess anywhere, so no 1-sigma covers flicker, and it says so.
    CHECK(r.out.find(
              "note: sigma without flicker: gyro x, y, z: the static segments' flicker excess came out <= 0 "
              "there with no spread to bound it") != std::string::npos);
    CHECK(r.out.find("note: sigma without flicker: accel x, y, z") != std::string::npos);
    CHECK(cal.quality["gyro"]["sigma"]["no_flicker_axes"] == nlohmann::json::array({"x", "y", "z"}));
  }
  // A random walk given does not bring the flicker in: still named, the note says what is covered.
  const fs::path out = dir / "walk.json";
  const Result r = cli::run("calibrate --method lsq -i " + (dir / "in.csv").string() + " -o " + out.string() +
                                " --segments auto --gyro-rate-random-walk 1e-5",
                            tmp);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("note: sigma without flicker: gyro x, y, z") &&
                        Catch::Contains("(white noise, and the random walk when given, only)"));
  CHECK(read_calibration(out.string()).quality["gyro"]["sigma"]["no_flicker_axes"].size() == 3);
}

TEST_CASE("imucal calibrate on bad input: one line naming the file, no output", "[cli][calibrate]") {
  const cli::TempDir tmp;
  const fs::path dir = tmp.path();
  calib_synth::Options so;
  so.poses = {"x_up", "x_down", "y_up", "z_up", "z_down"};
  write_csv((dir / "short.csv").string(), calib_synth::make_recording(calib_synth::default_truth(), so));
  const fs::path out = dir / "cal.json";
  Result r = cli::run(
      "calibrate --method six-position -i " + (dir / "short.csv").string() + " -o " + out.string(), tmp);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("short.csv") &&
                        Catch::Contains("no y_down segment found: add a pose with -Y up"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(out));

  std::ofstream(dir / "nocol.csv") << "t,gx,gy,gz,ax,ay\n0,0,0,0,0,0\n0.01,0,0,0,0,0\n";
  r = cli::run("calibrate --method lsq -i " + (dir / "nocol.csv").string() + " -o " + out.string(), tmp);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("nocol.csv") && Catch::Contains("az"));
  CHECK_FALSE(fs::exists(out));

  r = cli::run("calibrate --method magic -i " + (dir / "nocol.csv").string() + " -o " + out.string(), tmp);
  CHECK(r.status != 0);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("imucal simulate -> imucal calibrate recovers the simulator's truth (noise-free)",
          "[cli][calibrate]") {
  // The simulator (host/src/sim) at 48.08 deg: the horizontal Earth rate is present and unmodelled,
  // so the gyro is good to ~1e-7 rad/s (static leakage M_ij Omega cos(lat)), the accel to 1e-9.
  const cli::TempDir tmp;
  const fs::path dir = tmp.path();
  const std::string d = dir.string() + "/";
  REQUIRE(cli::run("simulate --scenario six-position --no-noise --duration-scale 0.1 -o " + d +
                       "sp.csv --truth " + d + "truth.json",
                   tmp)
              .status == 0);
  // 0.2: the shortest rotation hold (45 s x 0.2 = 9 s) still spans a whole turn, so the horizontal
  // Earth rate averages out of it.
  REQUIRE(cli::run("simulate --scenario rate-test --no-noise --duration-scale 0.2 -o " + d + "rt.csv", tmp)
              .status == 0);
  const Calibration truth = read_calibration(d + "truth.json");
  for (const char* seg : {"label", "auto"}) {
    INFO(seg);
    const Result r = cli::run(
        "calibrate --method lsq -i " + d + "sp.csv -i " + d + "rt.csv -o " + d + "cal.json --segments " + seg,
        tmp);
    REQUIRE(r.status == 0);
    const Calibration cal = read_calibration(d + "cal.json");
    CHECK((cal.accel.matrix - truth.accel.matrix).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((cal.accel.bias - truth.accel.bias).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((cal.gyro.matrix - truth.gyro.matrix).cwiseAbs().maxCoeff() < 1e-7);
    CHECK((cal.gyro.bias - truth.gyro.bias).cwiseAbs().maxCoeff() < 1e-7);
    CHECK(cal.quality["latitude_source"] == "metadata");
    CHECK(cal.quality["gravity_source"] == "metadata");
    // No noise to test the poses against (var 0 on the static poses): no misfit is claimed.
    CHECK(r.out.find("pose misfit") == std::string::npos);
  }
  const Result six = cli::run(
      "calibrate --method six-position -i " + d + "sp.csv -i " + d + "rt.csv -o " + d + "six.json", tmp);
  REQUIRE(six.status == 0);
  CHECK(six.out.find("pose misfit") == std::string::npos);
}

TEST_CASE(
    "imucal calibrate --gyro-flicker-tau-max: lsq's sigmas from the band; refused elsewhere, or too short",
    "[cli][calibrate]") {
  const cli::TempDir tmp;
  const std::string d = tmp.path().string() + "/";
  REQUIRE(
      cli::run("simulate --preset mpu6050-class --scenario six-position --seed 3 -o " + d + "six.csv", tmp)
          .status == 0);
  REQUIRE(
      cli::run("simulate --preset mpu6050-class --scenario rate-test --seed 1003 -o " + d + "rate.csv", tmp)
          .status == 0);
  const std::string in = " -i " + d + "six.csv -i " + d + "rate.csv";
  const Result plain_run = cli::run("calibrate --method lsq" + in + " -o " + d + "plain.json", tmp);
  REQUIRE(plain_run.status == 0);
  REQUIRE(cli::run("calibrate --method lsq" + in + " --gyro-flicker-tau-max 168 -o " + d + "band.json", tmp)
              .status == 0);
  const Calibration plain = read_calibration(d + "plain.json"), band = read_calibration(d + "band.json");
  // This seed's accel y excess comes out <= 0: taken at its 1-sigma bound, named and said.
  CHECK(plain.quality["accel"]["correlated_excess"]["at_bound_axes"] == nlohmann::json::array({"y"}));
  CHECK_FALSE(plain.quality["gyro"]["correlated_excess"].contains("at_bound_axes"));
  CHECK(plain.quality["accel"]["correlated_excess"]["variance"][1] ==
        plain.quality["accel"]["correlated_excess"]["variance_sigma"][1]);
  CHECK_THAT(plain_run.out,
             Catch::Contains("note: flicker excess at its bound: accel y: the static segments' "
                             "flicker excess came out <= 0 there"));
  CHECK(band.gyro.bias == plain.gyro.bias);  // the estimates are the same; only the sigmas move
  CHECK(band.gyro.matrix == plain.gyro.matrix);
  const auto& sb = band.quality["gyro"]["sigma"];
  const auto& sp = plain.quality["gyro"]["sigma"];
  CHECK(sb["flicker_tau_max_s"] == 168.0);
  CHECK_FALSE(sp.contains("flicker_tau_max_s"));
  CHECK_FALSE(band.quality["accel"]["sigma"].contains("flicker_tau_max_s"));
  for (int i = 0; i < 3; ++i) CHECK(sb["bias"][i].get<double>() != Approx(sp["bias"][i].get<double>()));
  CHECK(band.quality["accel"]["sigma"]["bias"] == plain.quality["accel"]["sigma"]["bias"]);

  Result r = cli::run(
      "calibrate --method six-position" + in + " --gyro-flicker-tau-max 168 -o " + d + "six.json", tmp);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--gyro-flicker-tau-max") && Catch::Contains("--method lsq"));
  CHECK_FALSE(fs::exists(d + "six.json"));
  // A band ending inside the blocks the level is measured on (22.5 s here) is refused.
  r = cli::run("calibrate --method lsq" + in + " --accel-flicker-tau-max 5 -o " + d + "short.json", tmp);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--accel-flicker-tau-max 5 s is shorter than the blocks (22.5 s)"));
  CHECK_FALSE(fs::exists(d + "short.json"));
  // So is one beyond 30 years (the kernel would overflow to white noise alone).
  r = cli::run("calibrate --method lsq" + in + " --gyro-flicker-tau-max 1e160 -o " + d + "long.json", tmp);
  CHECK(r.status != 0);
  CHECK_THAT(r.err, Catch::Contains("--gyro-flicker-tau-max 1e+160 s is beyond 1e+09 s"));
  CHECK_FALSE(fs::exists(d + "long.json"));
  REQUIRE(cli::run("calibrate --method lsq" + in + " --gyro-flicker-tau-max 1e9 -o " + d + "far.json", tmp)
              .status == 0);
  const Calibration far = read_calibration(d + "far.json");
  for (int i = 0; i < 3; ++i)  // a band that far out is wider than the 168 s one, never white alone
    CHECK(far.quality["gyro"]["sigma"]["bias"][i].get<double>() > sb["bias"][i].get<double>());
}

TEST_CASE("imucal calibrate warns when the poses miss the linear model by more than their noise",
          "[cli][calibrate][misfit]") {
  const cli::TempDir tmp;
  const std::string d = tmp.path().string() + "/";
  // The nonlinear preset: quadratic scale, g-sensitivity, temperature. The plain one: none.
  for (const char* preset : {"xsens-mti-g-710-nonlinear", "xsens-mti-g-710"}) {
    const std::string p = preset;
    REQUIRE(cli::run("simulate --preset " + p + " --scenario six-position --seed 6 --duration-scale 0.3 -o " +
                         d + p + "-six.csv",
                     tmp)
                .status == 0);
    REQUIRE(cli::run("simulate --preset " + p + " --scenario rate-test --seed 1006 --duration-scale 0.3 -o " +
                         d + p + "-rate.csv",
                     tmp)
                .status == 0);
  }
  const std::string nonlinear =
      " -i " + d + "xsens-mti-g-710-nonlinear-six.csv -i " + d + "xsens-mti-g-710-nonlinear-rate.csv";
  for (const char* method : {"six-position", "lsq"}) {
    INFO(method);
    const std::string out = d + method + ".json";
    const Result r = cli::run(std::string("calibrate --method ") + method + nonlinear + " -o " + out, tmp);
    REQUIRE(r.status == 0);  // the estimate is written; the warning says what it lacks
    CHECK_THAT(r.out,
               Catch::Contains("warning: pose misfit: gyro x, y, z: the pose means miss the best linear "
                               "fit M x + b by ") &&
                   Catch::Contains("warning: pose misfit: accel x, y, z") &&
                   Catch::Contains("a systematic error the 1-sigma figures do not cover"));
    const Calibration cal = read_calibration(out);
    for (const char* sensor : {"gyro", "accel"}) {
      for (int i = 0; i < 3; ++i) {
        CHECK(cal.quality[sensor]["misfit_ratio"][i].get<double>() > 4.0);
        CHECK(cal.quality[sensor]["misfit_p"][i].get<double>() < 1e-3);
      }
    }
    bool noted = false;
    for (const auto& n : cal.quality["notes"])
      noted = noted || n.get<std::string>().rfind("pose misfit: ", 0) == 0;
    CHECK(noted);
  }
  // Six-position leaves the cross-axis terms out by design: its own residuals (the Birge ratio) are
  // large on the plain preset too, but the poses fit the linear model, and nothing is said.
  const Result plain = cli::run("calibrate --method six-position -i " + d + "xsens-mti-g-710-six.csv -i " +
                                    d + "xsens-mti-g-710-rate.csv -o " + d + "plain.json",
                                tmp);
  REQUIRE(plain.status == 0);
  CHECK(plain.out.find("pose misfit") == std::string::npos);
  const Calibration cal = read_calibration(d + "plain.json");
  for (int i = 0; i < 3; ++i) {
    CHECK(cal.quality["accel"]["birge_ratio"][i].get<double>() > 10.0);
    CHECK(cal.quality["accel"]["misfit_ratio"][i].get<double>() < 4.0);
  }
}

namespace {

// An imucal allan result of the shape `imucal allan -o` writes, reduced to what --noise-from reads:
// gyro K on gy only, band ends 150 / 210 / 180 s, B 5e-5 +- 1e-5 rad/s; accel K 0 (pinned), ay
// without an end, B 1e-3 m/s^2 without a sigma.
std::string allan_json(const char* gyro_unit, const std::string& sensor_id = "") {
  std::string j = R"({"format": "imucal.allan", "version": 1, )" +
                  (sensor_id.empty() ? std::string() : "\"sensor_id\": \"" + sensor_id + "\", ") +
                  R"("axes": {)";
  const char* axes[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
  for (int a = 0; a < 6; ++a)
    j += std::string(a ? ", " : "") + "\"" + axes[a] + "\": {\"unit\": \"" + (a < 3 ? gyro_unit : "m/s^2") +
         "\"}";
  j += R"(}, "noise": {)";
  const double k[6] = {0.0, 3e-5, 0.0, 0.0, 0.0, 0.0};
  for (int a = 0; a < 6; ++a)
    j += std::string(a ? ", " : "") + "\"" + axes[a] +
         "\": {\"random_walk\": {\"value\": " + std::to_string(k[a]) + "}, \"bias_instability\": " +
         (a < 3 ? "{\"value\": 5e-5, \"sigma\": 1e-5}" : "{\"value\": 1e-3, \"sigma\": null}") + "}";
  j += R"(}, "noise_fit": {)";
  const char* end[6] = {"150", "210", "180", "400", "null", "300"};
  for (int a = 0; a < 6; ++a)
    j += std::string(a ? ", " : "") + "\"" + axes[a] + "\": {\"flicker_band\": {\"end_s\": " + end[a] + "}}";
  return j + "}}";
}

}  // namespace

TEST_CASE("imucal calibrate --noise-from takes imucal allan's K, band ends and flicker floors",
          "[cli][calibrate]") {
  const cli::TempDir tmp;
  const std::string d = tmp.path().string() + "/";
  REQUIRE(
      cli::run("simulate --preset mpu6050-class --scenario six-position --seed 4 --duration-scale 0.3 -o " +
                   d + "six.csv",
               tmp)
          .status == 0);
  REQUIRE(
      cli::run("simulate --preset mpu6050-class --scenario rate-test --seed 1004 --duration-scale 0.3 -o " +
                   d + "rate.csv",
               tmp)
          .status == 0);
  std::ofstream(d + "allan.json") << allan_json("rad/s");
  const std::string in = " -i " + d + "six.csv -i " + d + "rate.csv";
  const Result r =
      cli::run("calibrate --method lsq" + in + " --noise-from " + d + "allan.json -o " + d + "n.json", tmp);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out,
             Catch::Contains("gyro gx gy gz: K 3e-05 rad/s/sqrt(s), flicker band end 210 s (the largest), "
                             "flicker floor from B on 3 of the axes (lsq)"));
  CHECK_THAT(r.out,
             Catch::Contains("accel ax ay az: K 0 (pinned: not modelled), flicker band end none (ay shows "
                             "none: the default rule)"));
  REQUIRE(cli::run("calibrate --method lsq" + in +
                       " --gyro-rate-random-walk 3e-5 --gyro-flicker-tau-max 210 -o " + d + "f.json",
                   tmp)
              .status == 0);
  const Calibration n = read_calibration(d + "n.json"), f = read_calibration(d + "f.json");
  // The accelerometer (no end on ay) as the flags give it; the gyro's level from B, not the segments.
  CHECK(n.quality["accel"]["sigma"] == f.quality["accel"]["sigma"]);
  const auto& ng = n.quality["gyro"]["sigma"];
  CHECK(ng["flicker_tau_max_s"] == 210.0);
  CHECK_FALSE(f.quality["gyro"]["sigma"].contains("flicker_floor"));
  const double k = 2.0 * std::log(2.0) / 3.14159265358979323846;
  for (int i = 0; i < 3; ++i) {
    CHECK(ng["flicker_floor"][i].get<double>() == Approx(k * 5e-5 * 5e-5));
    CHECK(ng["flicker_floor_sigma"][i].get<double>() == Approx(2.0 * k * 5e-5 * 1e-5));
    CHECK(ng["bias"][i].get<double>() != Approx(f.quality["gyro"]["sigma"]["bias"][i].get<double>()));
  }
  // The floors bring the flicker in on every gyro axis: none is named as leaving it out.
  CHECK_FALSE(ng.contains("no_flicker_axes"));
  CHECK(r.out.find("sigma without flicker: gyro") == std::string::npos);

  // Refused: beside the flags, with a method whose sigmas do not take them, a file not in SI.
  Result bad = cli::run("calibrate --method lsq" + in + " --noise-from " + d +
                            "allan.json --gyro-flicker-tau-max 100 -o " + d + "x.json",
                        tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("give either the file or the flags"));
  bad = cli::run("calibrate --method multi-position -i " + d + "six.csv --noise-from " + d +
                     "allan.json -o " + d + "x.json",
                 tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err,
             Catch::Contains("--noise-from applies to --method six-position, rate-test, lsq and ferraris"));
  std::ofstream(d + "deg.json") << allan_json("deg/s");
  bad = cli::run("calibrate --method lsq" + in + " --noise-from " + d + "deg.json -o " + d + "x.json", tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("axes.gx.unit is \"deg/s\", expected \"rad/s\""));
  CHECK_FALSE(fs::exists(d + "x.json"));

  // The allan run's sensor against the recordings': a file without one is said, not passed over; another
  // sensor's is refused with both named; the same sensor's is taken without a note.
  CHECK_THAT(r.out, Catch::Contains("allan.json states no sensor_id: --noise-from not checked against the "
                                    "recordings' sensor 'mpu6050-class'"));
  std::ofstream(d + "other.json") << allan_json("rad/s", "xsens-mti-g-710");
  bad = cli::run("calibrate --method lsq" + in + " --noise-from " + d + "other.json -o " + d + "x.json", tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("other.json is an allan run of sensor 'xsens-mti-g-710', but " + d +
                                      "six.csv is sensor 'mpu6050-class'"));
  CHECK_FALSE(fs::exists(d + "x.json"));
  std::ofstream(d + "same.json") << allan_json("rad/s", "mpu6050-class");
  const Result same =
      cli::run("calibrate --method lsq" + in + " --noise-from " + d + "same.json -o " + d + "s.json", tmp);
  CHECK(same.status == 0);
  CHECK_THAT(same.out, !Catch::Contains("sensor_id"));
  CHECK(read_calibration(d + "s.json").quality == n.quality);

  // Every recording is checked, whatever the order: one without an id first (said) does not let a
  // recording of another sensor after it through.
  {
    std::ifstream src(d + "six.csv");
    std::ofstream dst(d + "noid.csv");
    for (std::string line; std::getline(src, line);)
      if (line.rfind("# sensor_id=", 0) != 0) dst << line << "\n";
  }
  REQUIRE(
      cli::run("simulate --preset xsens-mti-g-710 --scenario rate-test --seed 5 --duration-scale 0.1 -o " +
                   d + "xrate.csv",
               tmp)
          .status == 0);
  bad = cli::run("calibrate --method lsq -i " + d + "noid.csv -i " + d + "xrate.csv --noise-from " + d +
                     "same.json -o " + d + "x.json",
                 tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("xrate.csv is sensor 'xsens-mti-g-710'"));
  CHECK_FALSE(fs::exists(d + "x.json"));
  const Result noid = cli::run("calibrate --method lsq -i " + d + "noid.csv -i " + d +
                                   "rate.csv --noise-from " + d + "same.json -o " + d + "y.json",
                               tmp);
  CHECK(noid.status == 0);
  CHECK_THAT(noid.out, Catch::Contains("noid.csv states no sensor_id: --noise-from not checked against"));
}

TEST_CASE("imucal allan states the recording's sensor_id, which --noise-from checks",
          "[cli][calibrate][allan]") {
  const cli::TempDir tmp;
  const std::string d = tmp.path().string() + "/";
  REQUIRE(cli::run("simulate --preset mpu6050-class --scenario static --duration 120 --seed 3 -o " + d +
                       "static.csv",
                   tmp)
              .status == 0);
  const Result a = cli::run("allan -i " + d + "static.csv -o " + d + "allan.json", tmp);
  INFO(a.err);
  REQUIRE(a.status == 0);
  std::ifstream f(d + "allan.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  CHECK(j["sensor_id"] == "mpu6050-class");
  REQUIRE(
      cli::run("simulate --preset xsens-mti-g-710 --scenario six-position --seed 4 --duration-scale 0.1 -o " +
                   d + "six.csv",
               tmp)
          .status == 0);
  const Result bad = cli::run("calibrate --method six-position -i " + d + "six.csv --noise-from " + d +
                                  "allan.json -o " + d + "c.json",
                              tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("is an allan run of sensor 'mpu6050-class', but " + d +
                                      "six.csv is sensor 'xsens-mti-g-710'"));
}

TEST_CASE(
    "imucal calibrate --method ferraris: every parameter's 1-sigma, the Earth's rate, --noise-from's floors",
    "[cli][calibrate][ferraris]") {
  const cli::TempDir tmp;
  const std::string d = tmp.path().string() + "/";
  REQUIRE(cli::run("simulate --preset mpu6050-class --scenario ferraris --seed 2 -o " + d + "f.csv", tmp)
              .status == 0);
  const Result r = cli::run("calibrate --method ferraris -i " + d + "f.csv -o " + d + "c.json", tmp);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("Earth's rate: vertical part removed at latitude 48.08 deg (metadata)"));
  CHECK_THAT(
      r.out,
      Catch::Contains("1-sigma (noise only, quality.<sensor>.sigma): white + flicker of the section means"));
  const Calibration c = read_calibration(d + "c.json");
  for (const char* sensor : {"gyro", "accel"}) {
    const auto& sg = c.quality[sensor]["sigma"];
    for (int i = 0; i < 3; ++i) {
      CHECK(sg["bias"][i].get<double>() > 0.0);
      for (int j = 0; j < 3; ++j) CHECK(sg["matrix"][i][j].get<double>() > 0.0);
    }
  }
  CHECK(c.quality["gyro"]["sigma"]["g_sensitivity"][0][0].get<double>() > 0.0);

  // --noise-from: the allan run's floors become the sections' flicker level (with or without a band end)
  std::ofstream(d + "allan.json") << allan_json("rad/s", "mpu6050-class");
  const Result n = cli::run(
      "calibrate --method ferraris -i " + d + "f.csv --noise-from " + d + "allan.json -o " + d + "n.json",
      tmp);
  INFO(n.err);
  REQUIRE(n.status == 0);
  CHECK_THAT(n.out, Catch::Contains("(ferraris: K and the flicker floors; the band ends are for lsq only)"));
  const Calibration cn = read_calibration(d + "n.json");
  const double k = 2.0 * std::log(2.0) / 3.14159265358979323846;
  CHECK(cn.quality["noise"]["gx"]["flicker_c"].get<double>() == Approx(k * 5e-5 * 5e-5));
  CHECK(cn.quality["noise"]["gy"]["random_walk"].get<double>() == Approx(3e-5));
  CHECK(cn.quality["noise"]["ax"]["flicker_c"] ==
        c.quality["noise"]["ax"]["flicker_c"]);  // B without a sigma
  CHECK(cn.quality["gyro"]["sigma"]["bias"][0].get<double>() !=
        c.quality["gyro"]["sigma"]["bias"][0].get<double>());
  CHECK(cn.gyro.bias == c.gyro.bias);  // the estimate is the same; only its sigma moves

  // A rate random walk for a method whose sigmas do not take it is refused, not ignored.
  const Result bad = cli::run(
      "calibrate --method multi-position -i " + d + "f.csv --gyro-rate-random-walk 1e-5 -o " + d + "x.json",
      tmp);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Catch::Contains("--gyro-/--accel-rate-random-walk apply to --method six-position"));
  CHECK_FALSE(fs::exists(d + "x.json"));
  const Result holds = cli::run(
      "calibrate --method holds -i " + d + "f.csv --accel-rate-random-walk 1e-4 -o " + d + "x.json", tmp);
  CHECK(holds.status == 1);
  CHECK_THAT(holds.err, Catch::Contains("(the holds sigmas do not take it)"));

  // A gyro held in counts has no known Earth rate: the metadata's latitude is set aside (said), an
  // explicit --latitude is refused; one-sample sections are refused.
  {
    std::ifstream src(d + "f.csv");
    std::ofstream dst(d + "counts.csv");
    for (std::string line; std::getline(src, line);)
      dst << (line.rfind("# gyro_units=", 0) == 0 ? std::string("# gyro_units=counts") : line) << "\n";
  }
  const Result counts =
      cli::run("calibrate --method ferraris -i " + d + "counts.csv -o " + d + "k.json", tmp);
  INFO(counts.err);
  CHECK(counts.status == 0);
  CHECK_THAT(counts.out,
             Catch::Contains("Earth's rate: ignored, as the peer does: the recording's latitude_deg is "
                             "not used: its gyro is held in counts"));
  const Result explicit_lat =
      cli::run("calibrate --method ferraris -i " + d + "counts.csv --latitude 48 -o " + d + "x.json", tmp);
  CHECK(explicit_lat.status == 1);
  CHECK_THAT(explicit_lat.err, Catch::Contains("ferraris with a latitude needs the gyro in rad/s"));
  CHECK_FALSE(fs::exists(d + "x.json"));
  std::ofstream(d + "one.json") << R"({"x_p": {"start": 100, "end": 101}, "x_a": {"start": 200, "end": 300},
      "y_p": {"start": 400, "end": 500}, "y_a": {"start": 600, "end": 700}, "z_p": {"start": 800, "end": 900},
      "z_a": {"start": 1000, "end": 1100}, "x_rot": {"start": 1200, "end": 1300},
      "y_rot": {"start": 1400, "end": 1500}, "z_rot": {"start": 1600, "end": 1700}})";
  const Result one = cli::run(
      "calibrate --method ferraris -i " + d + "f.csv --sections " + d + "one.json -o " + d + "x.json", tmp);
  CHECK(one.status == 1);
  CHECK_THAT(one.err, Catch::Contains("section 'x_p' has 1 sample: a section needs at least 2"));
  CHECK_FALSE(fs::exists(d + "x.json"));
}
