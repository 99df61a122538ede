// Regression tests for what fuzz/ found (docs/fuzzing.md): each input that crashed a fuzz target,
// broke one of its invariants or hit undefined behaviour, as bytes, now refused with an InputError
// that names the file (and line, column) and says what was expected. The fuzz targets run only in
// the sanitize build; these run in every build.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "../functional/cli_run.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"
#include "model/blob_file.hpp"
#include "model/calibration.hpp"
#include "model/model_json.hpp"
#include "train/config.hpp"

using namespace imucal::host;
using Catch::Contains;

namespace {

Recording read_bytes_as(const cli::TempDir& d, const std::string& format, const std::string& bytes,
                        readers::ReadOptions opt = {}) {
  cli::write_text(d / "in", bytes);
  return readers::read_recording(format, d / "in", opt);
}

}  // namespace

TEST_CASE("fuzz: xsens counters beyond 64 bits or fractional are refused, not cast (UB)", "[fuzz][readers]") {
  cli::TempDir d;
  const std::string head = "PacketCounter\tSampleTimeFine\tGyr_X\tGyr_Y\tGyr_Z\tAcc_X\tAcc_Y\tAcc_Z\n";
  // UBSan: 1e+300 is outside the range of representable values of type 'long' (format_readers.cpp)
  CHECK_THROWS_WITH(read_bytes_as(d, "xsens", head + "1\t1e300\t0\t0\t0\t0\t0\t0\n"),
                    Contains("in:2: column 'SampleTimeFine' (2): expected an integer counter in 0 .. 2^32-1, "
                             "got '1e300'"));
  CHECK_THROWS_WITH(read_bytes_as(d, "xsens", head + "1.5\t100\t0\t0\t0\t0\t0\t0\n"),
                    Contains("in:2: column 'PacketCounter' (1): expected an integer counter"));
  CHECK_THROWS_WITH(
      read_bytes_as(d, "xsens", head + "-1\t100\t0\t0\t0\t0\t0\t0\n"),
      Contains("column 'PacketCounter' (1): expected an integer counter in 0 .. 2^32-1, got '-1'"));
  // The largest counters still read.
  const Recording r = read_bytes_as(
      d, "xsens", head + "65535\t4294967294\t0\t0\t0\t0\t0\t9.8\n0\t4294967295\t0\t0\t0\t0\t0\t9.8\n");
  REQUIRE(r.rows() == 2);
  CHECK(r.col("t")[1] == Approx(1e-4));
}

TEST_CASE("fuzz: euroc timestamps whose difference overflows 64 bits are refused (UB)", "[fuzz][readers]") {
  cli::TempDir d;
  // UBSan: signed integer overflow: 9223372036854775807 - -9223372036854775807 (format_readers.cpp)
  CHECK_THROWS_WITH(read_bytes_as(d, "euroc",
                                  "#h,a,b,c,d,e,f\n-9223372036854775807,0,0,0,0,0,0\n"
                                  "9223372036854775807,0,0,0,0,0,0\n"),
                    Contains("in:3: column 'timestamp' (1): 9223372036854775807 ns is out of range from the "
                             "first timestamp -9223372036854775807 ns"));
}

TEST_CASE("fuzz: column values finite as long double but beyond a double are refused, not made inf",
          "[fuzz][readers]") {
  cli::TempDir d;
  CHECK_THROWS_WITH(read_bytes_as(d, "column", "0 1 2 3 4 5 6\n0.01 1 2 3e400 4 5 6\n"),
                    Contains("in:2: column 'gz' (4): 3e400 is beyond the range of a double"));
  readers::ReadOptions o;
  o.need_sensors = false;
  CHECK_THROWS_WITH(read_bytes_as(d, "column", "1\n-2e4000\n", o),
                    Contains("in:2: '-2e4000' is beyond the range of a double"));
}

TEST_CASE("fuzz: a sample rate that makes t = row / rate infinite is refused", "[fuzz][readers]") {
  cli::TempDir d;
  CHECK_THROWS_WITH(read_bytes_as(d, "cuyo", "Fs,1e-320\nax,ay,az,gx,gy,gz\n0,0,1,0,0,0\n0,0,1,0,0,0\n"),
                    Contains("in:4: time inf s is not finite (check the sample rate"));
}

TEST_CASE(
    "fuzz: a JSON number beyond a double is 'not valid JSON' naming the file, not an escaped "
    "json exception",
    "[fuzz][json]") {
  cli::TempDir d;
  // json::out_of_range 406 "number overflow parsing '0.0489999987e850014'" escaped read_calibration
  // (only parse_error was caught): `imucal` printed it without the file's name.
  cli::write_text(d / "cal.json", R"({ "format": "imucal.calibration", "version": 1,
    "accel": { "bias": [0.049, -0.049, 0.0489999987e850014], "matrix": [[1,0,0],[0,1,0],[0,0,1]] } })");
  CHECK_THROWS_WITH(read_calibration(d / "cal.json"),
                    Contains("cal.json: not valid JSON: [json.exception.out_of_range.406] number overflow"));
  cli::write_text(d / "cfg.json", R"({ "data": { "train": "a.csv", "rate_hz": 7.733674860506e807 } })");
  CHECK_THROWS_WITH(train::read_train_config(d / "cfg.json"), Contains("cfg.json: not valid JSON"));
}

TEST_CASE("fuzz: an integer beyond 64-bit signed is reported as written, not wrapped", "[fuzz][json]") {
  cli::TempDir d;
  nlohmann::json j = nlohmann::json::parse(R"({ "data": { "train": "a.csv" },
    "target": { "kind": "rate", "columns": ["true_gz"] },
    "model": { "inputs": ["gz"], "outputs": ["gz"], "layers": [ { "type": "dense", "out": 1 } ] },
    "training": { "max_epochs": 18446744073709551615 } })");
  CHECK_THROWS_WITH(train::parse_train_config(j, d / "cfg.json"),
                    Contains("'training.max_epochs' = 18446744073709551615 is outside [1, 100000000]"));
}

TEST_CASE("fuzz: a JSON value of the wrong type is an InputError naming the file, not a json::type_error",
          "[fuzz][json]") {
  const auto parse = [](const char* text) { return nlohmann::json::parse(text); };
  // json::type_error 302 "type must be string, but is number" from j.value("format", "").
  CHECK_THROWS_WITH(
      calibration_from_json(parse(R"({ "format": 5, "version": 1 })"), "cal.json"),
      Contains("cal.json: a key holds a value of the wrong type ([json.exception.type_error.302]"));
  const char* model = R"({ "format": "imucal.model", "version": 1,
    "gyro": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]] },
    "accel": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]] },
    "nn": { "inputs": [3], "outputs": ["gz"], "layers": [] } })";
  CHECK_THROWS_AS(model_from_json(parse(model), "m.json"), InputError);
  CHECK_THROWS_WITH(model_from_json(parse(model), "m.json"), Contains("m.json: "));
}

TEST_CASE("fuzz: a finite double beyond the blob's float is refused by key, not stored as inf",
          "[fuzz][json]") {
  const auto parse = [](const std::string& text) { return nlohmann::json::parse(text); };
  // fuzz_model_json: 'gyro.matrix' [0][1] = 4.4e88 read, became inf in the float model, was written
  // back as null and did not read back (model_json-crash-2d1872b2..., after 94,306 executions).
  const auto model = [](const std::string& gyro_m01, const std::string& nn) {
    return R"({ "format": "imucal.model", "version": 1,
      "gyro": { "bias": [0,0,0], "matrix": [[1,)" +
           gyro_m01 + R"(,0],[0,1,0],[0,0,1]] },
      "accel": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]] })" +
           nn + " }";
  };
  CHECK_THROWS_WITH(model_from_json(parse(model("4.4e88", "")), "m.json"),
                    Contains("m.json: 'gyro.matrix' holds 4.4e+88, beyond the range of the blob's float"));
  CHECK_THROWS_WITH(calibration_to_model(calibration_from_json(parse(model("-1e39", "")), "c.json")),
                    Contains("'gyro.matrix' holds -1e+39, beyond the range of the blob's float"));
  const std::string nn = R"(, "nn": { "inputs": ["gz"], "outputs": ["gz"],
      "layers": [ { "type": "dense", "in": 1, "out": 1, "activation": "none", "weight": [[W]], "bias": [0] } ] })";
  const auto with_weight = [&](const std::string& w) {
    std::string s = nn;
    s.replace(s.find('W'), 1, w);
    return model("0", s);
  };
  CHECK_THROWS_WITH(model_from_json(parse(with_weight("1e300")), "m.json"),
                    Contains("m.json: a weight of 'nn.layers' is beyond the range of the blob's float"));
  // The largest float still reads, and the model reads back once written.
  const imucal::Model m = model_from_json(parse(model("3.4e38", "")), "m.json");
  CHECK(m.gyro.matrix[1] == Approx(3.4e38f));
  CHECK_NOTHROW(model_from_json(parse(model_to_json(m).dump()), "back.json"));
}

TEST_CASE("fuzz: a range of -0 reads as 0, so a model written back encodes to the same blob bytes",
          "[fuzz][json]") {
  // fuzz_model_json (2026-12-17, after 3,567,853 executions, model_json-crash-5f0f151e...):
  // "range": -0.0 passed '>= 0', reached the blob as the float -0 (sign bit set); written back the
  // range was left out (no range) and encoded as +0: the same model, two blobs, two CRCs.
  const std::string text = R"({ "format": "imucal.model", "version": 1,
      "gyro": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]], "range": 7.85 },
      "accel": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]], "range": -0.0 } })";
  const imucal::Model m = model_from_json(nlohmann::json::parse(text), "m.json");
  CHECK(m.accel.range == 0.0f);
  CHECK_FALSE(std::signbit(m.accel.range));
  const imucal::Model back = model_from_json(nlohmann::json::parse(model_to_json(m).dump()), "back.json");
  CHECK(encode_blob(back) == encode_blob(m));
  const Calibration c = calibration_from_json(nlohmann::json::parse(text), "c.json");
  CHECK_FALSE(std::signbit(c.accel.range));
  CHECK_THROWS_WITH(
      calibration_from_json(nlohmann::json::parse(R"({ "format": "imucal.calibration", "version": 1,
      "gyro": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]] },
      "accel": { "bias": [0,0,0], "matrix": [[1,0,0],[0,1,0],[0,0,1]], "range": -1e-300 } })"),
                            "c.json"),
      Contains("'accel.range' must be >= 0"));
}
