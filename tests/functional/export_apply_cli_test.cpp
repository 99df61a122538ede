// `imucal export`, `inspect` and `apply` end to end: a hand-written model JSON in PyTorch layout
// survives export -> inspect unchanged (to float32), apply corrects with the runtime, and bad
// input gives one line on stderr, a non-zero exit and no output file.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_run.hpp"

using nlohmann::json;

namespace {

const char* kCalJson = R"({
  "format": "imucal.calibration", "version": 1, "sensor_id": "test-imu", "rate_hz": 200,
  "gyro":  { "bias": [0.0034, -0.0034, 0.0034],
             "matrix": [[1.0015, 0.0008, -0.0005], [-0.0006, 0.9985, 0.0007], [0.0004, -0.0009, 1.0015]],
             "units": "rad/s" },
  "accel": { "bias": [0.049, -0.049, 0.049],
             "matrix": [[1.01, 0.0006, -0.0003], [0.0002, 0.99, 0.0005], [-0.0004, 0.0007, 1.01]],
             "units": "m/s2" },
  "quality": {} })";

json model_with_network() {
  json j = json::parse(kCalJson);
  j["format"] = "imucal.model";
  j.erase("quality");
  json lstm = {{"type", "lstm"}, {"input_size", 2}, {"hidden_size", 2}};
  lstm["weight_ih"] = json::array();
  lstm["weight_hh"] = json::array();
  for (int r = 0; r < 8; ++r) {
    lstm["weight_ih"].push_back({0.01 * r, -0.02 * r});
    lstm["weight_hh"].push_back({0.03 * r, 0.5});
  }
  lstm["bias_ih"] = json::array({0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7});
  lstm["bias_hh"] = json::array({0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0});
  json dense = {{"type", "dense"},           {"in", 2},        {"out", 1}, {"activation", "tanh"},
                {"weight", {{0.25, -0.75}}}, {"bias", {0.125}}};
  j["nn"] = {{"inputs", {"gz", "temp"}}, {"input_mean", {0.0, 22.0}}, {"input_std", {1.0, 5.0}},
             {"layers", {lstm, dense}},  {"outputs", {"gz"}},         {"output_mean", {0.0}},
             {"output_std", {0.001}},    {"mode", "residual"}};
  return j;
}

void expect_same_numbers(const json& a, const json& b, const std::string& path) {
  INFO(path);
  if (a.is_number()) {
    REQUIRE(b.is_number());
    REQUIRE(b.get<double>() == Approx(static_cast<double>(static_cast<float>(a.get<double>()))).epsilon(0));
  } else if (a.is_array()) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same_numbers(a[i], b[i], path + "[" + std::to_string(i) + "]");
  } else if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      REQUIRE(b.contains(it.key()));
      expect_same_numbers(it.value(), b[it.key()], path + "." + it.key());
    }
  } else {
    REQUIRE(a == b);
  }
}

}  // namespace

TEST_CASE("export -> inspect returns the calibration and the network unchanged", "[cli][export]") {
  cli::TempDir d;
  const json src = model_with_network();
  cli::write_text(d / "model.json", src.dump());
  auto r =
      cli::run("export -i '" + d / "model.json" + "' -o '" + d / "model.bin" + "' --c-array test_blob", d);
  REQUIRE(r.status == 0);
  REQUIRE(cli::exists(d / "test_blob.c"));
  REQUIRE(cli::slurp(d / "test_blob.h").find("extern const unsigned char test_blob[];") != std::string::npos);
  r = cli::run("inspect '" + d / "model.bin" + "'", d);
  REQUIRE(r.status == 0);
  const json back = json::parse(r.out);
  REQUIRE(back["format"] == "imucal.model");
  REQUIRE(back["blob"]["format_version"] == 1);
  json expect = src;
  expect.erase("format");
  expect_same_numbers(expect, back, "model");
}

TEST_CASE("apply runs the runtime over a recording and flags bad samples", "[cli][apply]") {
  cli::TempDir d;
  cli::write_text(d / "cal.json", kCalJson);
  REQUIRE(cli::run("export -i '" + d / "cal.json" + "' -o '" + d / "cal.bin" +
                       "' --gyro-range 7.85 --accel-range 50",
                   d)
              .status == 0);
  cli::write_text(d / "in.csv",
                  "# a comment\n"
                  "t,gx,gy,gz,ax,ay,az,extra,label\n"
                  "0,0.0034,-0.0034,1.0049,0.049,-0.049,9.95,keep me,z_up\n"
                  "0.005,nan,0,0,0,0,9.8,x,\n"
                  "0.01,0,0,0,0,0,60,y,\n");
  auto r = cli::run(
      "apply --model '" + d / "cal.bin" + "' -i '" + d / "in.csv" + "' -o '" + d / "out.csv" + "'", d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string out = cli::slurp(d / "out.csv");
  REQUIRE(out.find("t,gx,gy,gz,ax,ay,az,extra,label,status\n") != std::string::npos);
  REQUIRE(out.find(",keep me,z_up,0\n") != std::string::npos);
  REQUIRE(out.find(",x,,1\n") != std::string::npos);  // gyro NaN flagged
  REQUIRE(out.find(",y,,8\n") != std::string::npos);  // accel saturated flagged
  // First row against Eq. 2.13/2.14 computed here in double.
  const std::size_t row = out.find('\n', out.find("t,gx")) + 1;
  std::stringstream first(out.substr(row, out.find('\n', row) - row));
  std::vector<double> v;
  for (std::string cell; std::getline(first, cell, ',') && v.size() < 7;) v.push_back(std::stod(cell));
  const json cal = json::parse(kCalJson);
  for (const char* sensor : {"gyro", "accel"}) {
    Eigen::Matrix3d m;
    Eigen::Vector3d b, meas;
    const int base = std::string(sensor) == "gyro" ? 1 : 4;
    const double raw[7] = {0, 0.0034, -0.0034, 1.0049, 0.049, -0.049, 9.95};
    for (int r = 0; r < 3; ++r) {
      b(r) = cal[sensor]["bias"][r];
      meas(r) = raw[base + r];
      for (int c = 0; c < 3; ++c) m(r, c) = cal[sensor]["matrix"][r][c];
    }
    const Eigen::Vector3d truth = m.inverse() * (meas - b);
    for (int r = 0; r < 3; ++r) REQUIRE(v[base + r] == Approx(truth(r)).margin(2e-6));
  }
}

TEST_CASE("apply twice keeps one status column; outputs go through symlinks", "[cli][apply]") {
  cli::TempDir d;
  cli::write_text(d / "cal.json", kCalJson);
  REQUIRE(cli::run("export -i '" + d / "cal.json" + "' -o '" + d / "cal.bin" + "'", d).status == 0);
  // A BOM, CRLF line ends and a trailing comma in the header are all accepted.
  cli::write_text(d / "in.csv",
                  "\xEF\xBB\xBFt,gx,gy,gz,ax,ay,az,\r\n0,0,0,0,0,0,9.8,\r\n0.005,0,0,0,0,0,9.8,\r\n");
  auto r = cli::run(
      "apply --model '" + d / "cal.bin" + "' -i '" + d / "in.csv" + "' -o '" + d / "once.csv" + "'", d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::filesystem::create_symlink(d / "real.csv", d / "link.csv");
  // Applying to a corrected file is refused (docs/interfaces.md 6.1, pairing) unless forced.
  r = cli::run(
      "apply --model '" + d / "cal.bin" + "' -i '" + d / "once.csv" + "' -o '" + d / "link.csv" + "'", d);
  REQUIRE(r.status == 1);
  REQUIRE_THAT(r.err, Catch::Contains("already corrected"));
  r = cli::run(
      "apply --force --model '" + d / "cal.bin" + "' -i '" + d / "once.csv" + "' -o '" + d / "link.csv" + "'",
      d);
  REQUIRE(r.status == 0);
  REQUIRE(std::filesystem::is_symlink(d / "link.csv"));
  const std::string twice = cli::slurp(d / "real.csv");
  // The reader's metadata lines (the units held) and the provenance (docs/interfaces.md 6.1), then
  // one status column.
  REQUIRE(twice.rfind("# accel_units=m/s2\n# blob_format_version=1\n# blob_payload_crc32=0x", 0) == 0);
  REQUIRE_THAT(twice, Catch::Contains("\n# corrected=true\n"));
  REQUIRE_THAT(twice, Catch::Contains("\n# gyro_units=rad/s\nt,gx,gy,gz,ax,ay,az,status\n"));
}

TEST_CASE("bad input: one line on stderr, non-zero exit, no output", "[cli][errors]") {
  cli::TempDir d;
  cli::write_text(d / "cal.json", kCalJson);
  REQUIRE(cli::run("export -i '" + d / "cal.json" + "' -o '" + d / "cal.bin" + "'", d).status == 0);
  struct Case {
    const char* what;
    std::string csv;
    std::string expect;  // part of the message
  };
  const Case cases[] = {
      {"missing column", "t,gx,gy,gz,ax,ay\n0,0,0,0,0,0\n", "missing column(s) az"},
      {"not a number", "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,0\n0.1,0,abc,0,0,0,0\n",
       ":3: column 'gy': expected a number"},
      {"time backwards", "t,gx,gy,gz,ax,ay,az\n0.2,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n",
       ":3: column 't': time goes backwards"},
      {"short row", "t,gx,gy,gz,ax,ay,az\n0,0,0\n", ":2: expected 7 fields"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    cli::write_text(d / "bad.csv", c.csv);
    const auto r = cli::run(
        "apply --model '" + d / "cal.bin" + "' -i '" + d / "bad.csv" + "' -o '" + d / "out.csv" + "'", d);
    REQUIRE(r.status != 0);
    REQUIRE(cli::lines(r.err) == 1);
    REQUIRE(r.err.find(c.expect) != std::string::npos);
    REQUIRE(r.err.find("bad.csv") != std::string::npos);
    REQUIRE_FALSE(cli::exists(d / "out.csv"));
  }
  // A corrupted blob is refused by apply and inspect, naming the reason.
  std::string blob = cli::slurp(d / "cal.bin");
  blob[80] = static_cast<char>(blob[80] ^ 0x10);
  cli::write_text(d / "bad.bin", blob);
  auto r = cli::run("inspect '" + d / "bad.bin" + "'", d);
  REQUIRE(r.status != 0);
  REQUIRE(r.err.find("payload CRC mismatch") != std::string::npos);
  cli::write_text(d / "ok.csv", "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.8\n");
  r = cli::run("apply --model '" + d / "bad.bin" + "' -i '" + d / "ok.csv" + "' -o '" + d / "out.csv" + "'",
               d);
  REQUIRE(r.status != 0);
  REQUIRE(cli::lines(r.err) == 1);
  REQUIRE(r.err.find("payload CRC mismatch") != std::string::npos);
  REQUIRE_FALSE(cli::exists(d / "out.csv"));
  // Usage errors are one line too.
  r = cli::run("apply --model '" + d / "cal.bin" + "'", d);
  REQUIRE(r.status == 2);
  REQUIRE(cli::lines(r.err) == 1);
  // Export of invalid JSON writes nothing.
  cli::write_text(d / "broken.json", "{\"format\": \"imucal.calibration\", \"version\": 2}");
  r = cli::run("export -i '" + d / "broken.json" + "' -o '" + d / "never.bin" + "'", d);
  REQUIRE(r.status != 0);
  REQUIRE(r.err.find("newer") != std::string::npos);
  REQUIRE_FALSE(cli::exists(d / "never.bin"));
}
