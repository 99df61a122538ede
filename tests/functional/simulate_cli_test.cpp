// `imucal simulate` end to end: writes a readable csv with metadata and labels, is byte-stable per
// seed, writes the truth calibration, prints the spec, and fails with one line naming the problem.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "model/classical_params.hpp"
#include "sim/imu_spec.hpp"

using namespace imucal::host;
namespace fs = std::filesystem;

namespace {

// A scratch directory for this process, removed at exit.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("imucal_simulate_cli_" + std::to_string(getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& work_dir() {
  static const ScratchDir dir;
  return dir.path;
}

struct Result {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result run(const std::string& args) {
  const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
  const std::string cmd = std::string("\"") + IMUCAL_BINARY + "\" " + args + " >\"" + out.string() +
                          "\" 2>\"" + err.string() + "\"";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

std::string path(const std::string& name) { return (work_dir() / name).string(); }

}  // namespace

TEST_CASE("simulate writes a csv recording with truth columns, labels and metadata",
          "[functional][simulate]") {
  const Result r = run("simulate --scenario six-position --duration-scale 0.02 --seed 5 -o " +
                       path("six.csv") + " --truth " + path("truth.json"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Recording rec = read_csv(path("six.csv"));
  const std::vector<std::string> cols = {"t",       "gx",      "gy",      "gz",          "ax",      "ay",
                                         "az",      "temp",    "label",   "true_gx",     "true_gy", "true_gz",
                                         "true_ax", "true_ay", "true_az", "true_heading"};
  CHECK(rec.column_order == cols);
  CHECK(rec.metadata.at("scenario") == "six-position");
  CHECK(rec.metadata.at("seed") == "5");
  CHECK(rec.metadata.at("latitude_deg") == "48.08");
  CHECK(rec.metadata.count("gravity_m_s2") == 1);
  CHECK(rec.metadata.at("sensor_id") == "xsens-mti-g-710");
  std::size_t z_up = 0, empty = 0;
  for (const auto& l : rec.text.at("label")) {
    z_up += l == "z_up";
    empty += l.empty();
  }
  CHECK(z_up == 480);
  CHECK(empty > 0);
  const Calibration truth = read_calibration(path("truth.json"));
  CHECK((truth.gyro.matrix - sim::xsens_mti_g710().truth().gyro.matrix).norm() < 1e-15);
  CHECK(truth.sensor_id == "xsens-mti-g-710");
}

TEST_CASE("simulate is byte-stable per seed", "[functional][simulate]") {
  REQUIRE(run("simulate --scenario rate-test --duration-scale 0.01 --seed 7 -o " + path("a.csv")).status ==
          0);
  REQUIRE(run("simulate --scenario rate-test --duration-scale 0.01 --seed 7 -o " + path("b.csv")).status ==
          0);
  REQUIRE(run("simulate --scenario rate-test --duration-scale 0.01 --seed 8 -o " + path("c.csv")).status ==
          0);
  CHECK(slurp(path("a.csv")) == slurp(path("b.csv")));
  CHECK(slurp(path("a.csv")) != slurp(path("c.csv")));
}

TEST_CASE("simulate --imu overrides and --print-spec shows the effective spec", "[functional][simulate]") {
  std::ofstream(path("imu.json")) << R"({"site": {"latitude_deg": 10.5}, "rate_hz": 100})";
  const Result p = run("simulate --print-spec --imu " + path("imu.json"));
  REQUIRE(p.status == 0);
  const auto j = nlohmann::json::parse(p.out);
  CHECK(j["site"]["latitude_deg"] == 10.5);
  CHECK(j["gyro"]["bias_deg_per_h"][1] == -700.0);
  std::ofstream(path("full.json")) << p.out;
  REQUIRE(run("simulate --scenario static --duration 2 --imu " + path("full.json") + " -o " + path("s.csv"))
              .status == 0);
  const Recording rec = read_csv(path("s.csv"));
  CHECK(rec.rows() == 200);
  CHECK(rec.metadata.at("rate_hz") == "100");
  CHECK(rec.metadata.at("latitude_deg") == "10.5");
}

TEST_CASE("simulate --no-noise gives the deterministic model", "[functional][simulate]") {
  REQUIRE(run("simulate --scenario static --duration 1 --no-noise -o " + path("n.csv")).status == 0);
  const Recording rec = read_csv(path("n.csv"));
  const Calibration truth = sim::xsens_mti_g710().truth();
  const Eigen::Vector3d f(rec.col("true_ax")[0], rec.col("true_ay")[0], rec.col("true_az")[0]);
  const imucal::ClassicalModel<double> m = classical_model(truth);
  double a[3];
  imucal::sensor_forward(m.accel_matrix, m.accel_bias, f.data(), a);
  CHECK(rec.col("az")[0] == Approx(a[2]).margin(1e-12));
  CHECK(rec.metadata.at("noise") == "off");
}

TEST_CASE("simulate errors are one line naming the problem, and write nothing", "[functional][simulate]") {
  using Catch::Matchers::Contains;
  const Result bad = run("simulate --scenario spst -o " + path("x.csv"));
  CHECK(bad.status != 0);
  CHECK_THAT(bad.err, Contains("'spst'") && Contains("six-position"));
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(path("x.csv")));

  std::ofstream(path("bad.json")) << R"({"gyro": {"arw_deg_per_h": 1}})";
  const Result key = run("simulate --scenario static --imu " + path("bad.json") + " -o " + path("x.csv"));
  CHECK(key.status != 0);
  CHECK_THAT(key.err, Contains("bad.json") && Contains("'gyro.arw_deg_per_h'"));
  CHECK_FALSE(fs::exists(path("x.csv")));

  CHECK(run("simulate --scenario static").status != 0);
  CHECK(run("simulate --scenario static --seed -1 -o " + path("x.csv")).status != 0);
  CHECK(run("simulate --scenario six-position --duration 10 -o " + path("x.csv")).status != 0);
  CHECK(run("simulate --scenario static --duration-scale -1 -o " + path("x.csv")).status != 0);
}

TEST_CASE("simulate --help lists the scenarios and the units", "[functional][simulate]") {
  using Catch::Matchers::Contains;
  const Result h = run("simulate --help");
  CHECK(h.status == 0);
  for (const char* s : {"six-position", "rate-test", "step-rates", "dynamic", "heading-steps", "static"}) {
    CHECK_THAT(h.out, Contains(s));
  }
  CHECK_THAT(h.out,
             Contains("rad/s") && Contains("m/s^2") && Contains("--duration-scale") && Contains("--seed"));
}

TEST_CASE("simulate --preset: the nonlinear preset, a file on top, conflicts", "[functional][simulate]") {
  using Catch::Matchers::Contains;
  const Result p = run("simulate --print-spec --preset xsens-mti-g-710-nonlinear");
  INFO(p.err);
  REQUIRE(p.status == 0);
  const auto j = nlohmann::json::parse(p.out);
  CHECK(j["preset"] == "xsens-mti-g-710-nonlinear");
  CHECK(j["gyro"]["scale_quadratic_ppm_per_rad_s"][0] == 1000.0);
  CHECK(j["temperature"]["warmup_delta_c"] == 12.0);
  // The printed spec loads back (its "preset" key agrees with --preset or stands alone).
  std::ofstream(path("nl.json")) << p.out;
  CHECK(run("simulate --print-spec --imu " + path("nl.json")).out == p.out);
  CHECK(run("simulate --print-spec --preset xsens-mti-g-710-nonlinear --imu " + path("nl.json")).out ==
        p.out);

  std::ofstream(path("over.json")) << R"({"temperature": {"swing_c": 0}})";
  const Result o = run("simulate --print-spec --preset xsens-mti-g-710-nonlinear --imu " + path("over.json"));
  REQUIRE(o.status == 0);
  const auto jo = nlohmann::json::parse(o.out);
  CHECK(jo["temperature"]["swing_c"] == 0.0);
  CHECK(jo["gyro"]["bias_tempco_deg_per_h_per_c"][0] == 15.0);

  std::ofstream(path("pre.json")) << R"({"preset": "xsens-mti-g-710-nonlinear"})";
  CHECK(nlohmann::json::parse(run("simulate --print-spec --imu " + path("pre.json")).out)["sensor_id"] ==
        "xsens-mti-g-710-nonlinear");
  const Result c = run("simulate --print-spec --preset xsens-mti-g-710 --imu " + path("pre.json"));
  CHECK(c.status != 0);
  CHECK_THAT(c.err, Contains("pre.json") && Contains("'preset'") && Contains("--preset"));

  const Result u = run("simulate --scenario static --preset xsens --duration 1 -o " + path("u.csv"));
  CHECK(u.status != 0);
  CHECK_THAT(u.err, Contains("'xsens'") && Contains("xsens-mti-g-710-nonlinear"));
  CHECK_FALSE(fs::exists(path("u.csv")));

  REQUIRE(run("simulate --scenario static --preset xsens-mti-g-710-nonlinear --duration 600 --no-noise -o " +
              path("nl.csv"))
              .status == 0);
  const Recording rec = read_csv(path("nl.csv"));
  CHECK(rec.col("temp").front() == 22.0);
  CHECK(rec.col("temp").back() == Approx(22.0 + 12.0 * (1.0 - std::exp(-599.995 / 900.0)) +
                                         2.0 * std::sin(2 * 3.14159265358979 * 599.995 / 1200.0)));
  CHECK(rec.metadata.at("temperature_profile").find("reference 22") != std::string::npos);
}

TEST_CASE("simulate --rates / --up / --motion-seed / --motion-amplitude", "[functional][simulate]") {
  using Catch::Matchers::Contains;
  REQUIRE(run("simulate --scenario step-rates --rates 1:-1:5 --up y --no-noise --duration-scale 0.01 -o " +
              path("sr.csv"))
              .status == 0);
  const Recording sr = read_csv(path("sr.csv"));
  CHECK(sr.metadata.at("step_rates_rad_s") == "1 0.5 0 -0.5 -1");
  CHECK(sr.metadata.at("up_axis") == "y");
  CHECK(std::count(sr.text.at("label").begin(), sr.text.at("label").end(), "rot_y_cw") == 480);
  REQUIRE(run("simulate --scenario step-rates --rates 0.25,-0.5 --duration-scale 0.01 -o " + path("sl.csv"))
              .status == 0);
  CHECK(read_csv(path("sl.csv")).metadata.at("step_rates_rad_s") == "0.25 -0.5");

  REQUIRE(run("simulate --scenario dynamic --motion-seed 9 --motion-amplitude 0.5 --duration-scale 0.05 -o " +
              path("d1.csv"))
              .status == 0);
  REQUIRE(run("simulate --scenario dynamic --motion-seed 9 --motion-amplitude 0.5 --duration-scale 0.05 -o " +
              path("d2.csv"))
              .status == 0);
  REQUIRE(run("simulate --scenario dynamic --duration-scale 0.05 -o " + path("d0.csv")).status == 0);
  CHECK(slurp(path("d1.csv")) == slurp(path("d2.csv")));
  CHECK(slurp(path("d1.csv")) != slurp(path("d0.csv")));
  const Recording d1 = read_csv(path("d1.csv"));
  CHECK(d1.metadata.at("motion_seed") == "9");
  CHECK(d1.metadata.at("motion_amplitude") == "0.5");

  for (const char* bad : {"--scenario static --up x", "--scenario dynamic --rates 1:2:3",
                          "--scenario step-rates --motion-seed 2", "--scenario step-rates --rates 1:2",
                          "--scenario step-rates --rates 1:2:0", "--scenario step-rates --rates 1,,2",
                          "--scenario step-rates --up w", "--scenario dynamic --motion-amplitude 0"}) {
    INFO(bad);
    const Result r = run(std::string("simulate ") + bad + " -o " + path("bad.csv"));
    CHECK(r.status != 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(path("bad.csv")));
  }
  const Result h = run("simulate --help");
  CHECK_THAT(h.out, Contains("--rates") && Contains("--up") && Contains("--motion-seed") &&
                        Contains("--motion-amplitude") && Contains("--preset"));
}
