// Issue #12 "Wrong pairings are refused, not applied": `imucal apply` and `imucal evaluate` refuse a
// blob made for another sensor, other units or another rate, a network reading temp on a
// recording without it, and a recording corrected already -- each naming both values, exit 1, no
// output; --force applies anyway and says so on stderr. apply's output carries its provenance and
// drops the simulator's imu_spec / truth_calibration, so evaluate builds no oracle from it.
// calibrate carries the saturation ranges into CAL.json (inspect notes a blob without), and a
// six-position run without rotations says on the console that the gyro scale stays identity.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "eval/evaluation.hpp"

using nlohmann::json;

namespace {

// A short simulated six-position recording, its calibration and blob (about a second in all).
struct Fixture {
  cli::TempDir d;
  std::string csv = d / "six.csv", cal = d / "cal.json", blob = d / "cal.bin";
  Fixture() {
    REQUIRE(cli::run("simulate --scenario six-position --duration-scale 0.05 -o '" + csv + "'", d).status ==
            0);
    const cli::Result c = cli::run("calibrate --method six-position -i '" + csv + "' -o '" + cal + "'", d);
    REQUIRE(c.status == 0);
    calibrate_out = c.out;
    REQUIRE(cli::run("export -i '" + cal + "' -o '" + blob + "'", d).status == 0);
  }
  // A blob from the calibration with `edit` applied to its JSON.
  std::string blob_with(const std::string& name, void (*edit)(json&)) {
    json j = json::parse(cli::slurp(cal));
    edit(j);
    cli::write_text(d / (name + ".json"), j.dump());
    const cli::Result r =
        cli::run("export -i '" + d / (name + ".json") + "' -o '" + d / (name + ".bin") + "'", d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return d / (name + ".bin");
  }
  std::string calibrate_out;
};

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("apply refuses a blob of another sensor, naming both ids; --force applies it, said on stderr",
          "[cli][pairing]") {
  Fixture f;
  const std::string other = f.blob_with("other", [](json& j) { j["sensor_id"] = "other-imu"; });
  cli::Result r = cli::run("apply -m '" + other + "' -i '" + f.csv + "' -o '" + f.d / "out.csv" + "'", f.d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK(has(r.err, "recorded by sensor 'xsens-mti-g-710'"));
  CHECK(has(r.err, "calibrates sensor 'other-imu'"));
  CHECK_FALSE(cli::exists(f.d / "out.csv"));
  r = cli::run("apply --force -m '" + other + "' -i '" + f.csv + "' -o '" + f.d / "out.csv" + "'", f.d);
  CHECK(r.status == 0);
  CHECK(has(r.err, "--force: applied despite:"));
  CHECK(has(r.err, "other-imu"));
  CHECK(cli::exists(f.d / "out.csv"));
}

TEST_CASE("apply refuses a raw-count blob on an SI recording and a blob made at another rate",
          "[cli][pairing]") {
  Fixture f;
  const std::string counts = f.blob_with("counts", [](json& j) {
    j["gyro"]["units"] = "counts";
    j["accel"]["units"] = "counts";
  });
  cli::Result r = cli::run("apply -m '" + counts + "' -i '" + f.csv + "' -o '" + f.d / "o.csv" + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "gyro held in rad/s, but"));
  CHECK(has(r.err, "corrects gyro in counts"));
  CHECK_FALSE(cli::exists(f.d / "o.csv"));
  const std::string slow = f.blob_with("slow", [](json& j) { j["rate_hz"] = 100; });
  r = cli::run("apply -m '" + slow + "' -i '" + f.csv + "' -o '" + f.d / "o.csv" + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "sampled at 200 Hz (metadata rate_hz)"));
  CHECK(has(r.err, "was made at 100 Hz"));
  CHECK_FALSE(cli::exists(f.d / "o.csv"));
  // evaluate makes the same checks.
  r = cli::run("evaluate -i '" + f.csv + "' -m '" + slow + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "was made at 100 Hz"));
  r = cli::run("evaluate --force -i '" + f.csv + "' -m '" + slow + "'", f.d);
  CHECK(r.status == 0);
  CHECK(has(r.err, "--force: evaluated despite:"));
}

TEST_CASE("a network reading temp on a recording without a temp column is refused up front, even forced",
          "[cli][pairing]") {
  Fixture f;
  const std::string nn = f.blob_with("nn", [](json& j) {
    j["format"] = "imucal.model";
    j.erase("quality");
    json dense = {{"type", "dense"},      {"in", 1},           {"out", 1},
                  {"activation", "none"}, {"weight", {{0.5}}}, {"bias", {0.0}}};
    j["nn"] = {{"inputs", {"temp"}}, {"outputs", {"gz"}}, {"layers", {dense}}, {"mode", "residual"}};
  });
  // The recording without its temp column.
  std::string text = cli::slurp(f.csv), out;
  {
    std::size_t pos = 0;
    while (pos < text.size()) {
      const std::size_t e = text.find('\n', pos);
      std::string line = text.substr(pos, e - pos);
      pos = e == std::string::npos ? text.size() : e + 1;
      if (!line.empty() && line[0] != '#') {
        // temp is the 8th field (t,gx,gy,gz,ax,ay,az,temp,...).
        std::size_t c = 0;
        for (int k = 0; k < 7; ++k) c = line.find(',', c) + 1;
        const std::size_t c2 = line.find(',', c);
        line.erase(c, c2 - c + 1);
      }
      out += line + "\n";
    }
  }
  REQUIRE(has(text.substr(text.find("\nt,"), 40), ",temp,"));
  cli::write_text(f.d / "notemp.csv", out);
  for (const std::string force : {"", "--force "}) {
    const cli::Result r = cli::run(
        "apply " + force + "-m '" + nn + "' -i '" + f.d / "notemp.csv" + "' -o '" + f.d / "o.csv" + "'", f.d);
    INFO(r.err);
    CHECK(r.status == 1);
    CHECK(has(r.err, "no temp column, but the network of"));
    CHECK(has(r.err, "reads temp"));
    CHECK_FALSE(cli::exists(f.d / "o.csv"));
  }
}

TEST_CASE("apply writes provenance, drops the simulator's keys; applying twice is refused; no oracle after",
          "[cli][pairing]") {
  Fixture f;
  const std::string once = f.d / "once.csv", twice = f.d / "twice.csv";
  REQUIRE(cli::run("apply -m '" + f.blob + "' -i '" + f.csv + "' -o '" + once + "'", f.d).status == 0);
  const std::string text = cli::slurp(once);
  CHECK(has(text, "# corrected=true\n"));
  CHECK(has(text, "# corrected_by=" + f.blob + "\n"));
  CHECK(has(text, "# blob_payload_crc32=0x"));
  CHECK(has(text, "# blob_sensor_id=xsens-mti-g-710\n"));
  CHECK(has(text, "# sensor_id=xsens-mti-g-710\n"));
  CHECK_FALSE(has(text, "# imu_spec="));
  CHECK_FALSE(has(text, "# truth_calibration="));
  cli::Result r = cli::run("apply -m '" + f.blob + "' -i '" + once + "' -o '" + twice + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "already corrected (metadata corrected=true, by " + f.blob));
  CHECK_FALSE(cli::exists(twice));
  r = cli::run("evaluate -i '" + once + "' -m '" + f.blob + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "already corrected"));
  // The raw recording has an oracle row; the corrected one none, even with the simulator's key put back.
  r = cli::run("evaluate -i '" + f.csv + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "\noracle"));
  const std::string spec_line = cli::slurp(f.csv).substr(cli::slurp(f.csv).find("# imu_spec="));
  cli::write_text(f.d / "respec.csv", spec_line.substr(0, spec_line.find('\n') + 1) + text);
  r = cli::run("evaluate -i '" + f.d / "respec.csv" + "'", f.d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(has(r.out, "\noracle"));
}

TEST_CASE("calibrate carries the saturation ranges into CAL.json and the blob; inspect notes a blob without",
          "[cli][pairing]") {
  Fixture f;
  const json cal = json::parse(cli::slurp(f.cal));
  CHECK(cal["gyro"]["range"].get<double>() == Approx(450.0 * 3.14159265358979 / 180.0));
  CHECK(cal["accel"]["range"].get<double>() == Approx(50.0));
  cli::Result r = cli::run("inspect '" + f.blob + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK(json::parse(r.out)["gyro"]["range"].get<double>() == Approx(7.853981));
  CHECK_FALSE(has(r.err, "no gyro"));
  // Flags override; 0 = none, which the console and inspect say.
  r = cli::run("calibrate --method six-position --gyro-range 0 --accel-range 0 -i '" + f.csv + "' -o '" +
                   f.d / "nr.json" + "'",
               f.d);
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "note: no gyro and accel saturation range"));
  REQUIRE(cli::run("export -i '" + f.d / "nr.json" + "' -o '" + f.d / "nr.bin" + "'", f.d).status == 0);
  r = cli::run("inspect '" + f.d / "nr.bin" + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "has no gyro and accel range: saturated samples are not flagged"));
}

TEST_CASE("six-position without rotations says on the console that the gyro scale stays identity",
          "[cli][pairing]") {
  Fixture f;
  CHECK(has(f.calibrate_out, "note: gyro scale factor x, y, z not estimated"));
  CHECK(has(f.calibrate_out, "stays 1 (identity)"));
}

TEST_CASE("the evaluation table prints very large figures in %g, never as hundreds of digits",
          "[cli][pairing]") {
  using imucal::host::eval::EvaluationRow;
  using imucal::host::eval::TestEvaluation;
  TestEvaluation ev;
  ev.source = "big.csv";
  EvaluationRow raw{"raw", {}}, oracle{"oracle", {}};
  raw.error.gyro.all.rms_window = 1e300;  // e.g. one sample of 1e300 in the file
  raw.error.gyro.all.mean = -1e300;
  raw.error.accel.all.rms_window = 2e200;
  oracle.error.gyro.all.rms_window = 1.0;
  oracle.error.accel.all.rms_window = 1.0;
  ev.rows = {raw, oracle};
  const std::string table = imucal::host::eval::evaluation_table(ev);
  INFO(table);
  CHECK(has(table, "-1e+300"));  // the mean
  CHECK(has(table, "1e+300"));   // the /oracle ratio
  CHECK(has(table, "2e+200"));
  CHECK_FALSE(has(table, "0000000000"));
}

TEST_CASE("calibrate and train refuse a corrected recording; evaluate labels its own row 'input (corrected)'",
          "[cli][pairing]") {
  Fixture f;
  const std::string once = f.d / "once.csv";
  REQUIRE(cli::run("apply -m '" + f.blob + "' -i '" + f.csv + "' -o '" + once + "'", f.d).status == 0);
  const std::string cal2 = f.d / "cal2.json";
  cli::Result r = cli::run("calibrate --method six-position -i '" + once + "' -o '" + cal2 + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "once.csv: corrected already (metadata corrected=true, by " + f.blob));
  CHECK(has(r.err, "calibrate fits the raw samples' errors"));
  CHECK_FALSE(cli::exists(cal2));
  cli::write_text(f.d / "cfg.json", R"({ "data": { "train": ["once.csv"], "format": "csv" },
    "calibration": "fit", "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
    "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"], "mode": "residual",
               "layers": [ { "type": "dense", "out": 3 } ] },
    "training": { "optimizer": "adam", "max_epochs": 2, "mini_batch_size": 32, "sequence_length": 200,
                  "initial_learn_rate": 0.001, "split": [0.8, 0.2], "seed": 1 } })");
  r = cli::run("train --config '" + f.d / "cfg.json" + "' -o '" + f.d / "m.json" + "'", f.d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "corrected already"));
  CHECK(has(r.err, "train fits the raw samples' errors"));
  CHECK_FALSE(cli::exists(f.d / "m.json"));
  r = cli::run("evaluate -i '" + once + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "input (corrected)"));
  CHECK_FALSE(has(r.out, "\nraw"));
}

TEST_CASE("a pairing that cannot be checked is said on stderr: a recording without sensor_id or rate",
          "[cli][pairing]") {
  Fixture f;
  // The same recording with its sensor_id and rate_hz metadata lines dropped, and no t column.
  std::string text = cli::slurp(f.csv), kept;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at + 1);
    at = end == std::string::npos ? text.size() : end + 1;
    if (line.rfind("# sensor_id=", 0) == 0 || line.rfind("# rate_hz=", 0) == 0) continue;
    kept += line;
  }
  cli::write_text(f.d / "anon.csv", kept);
  cli::Result r =
      cli::run("apply -m '" + f.blob + "' -i '" + f.d / "anon.csv" + "' -o '" + f.d / "o.csv" + "'", f.d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "imucal apply: note: " + f.d / "anon.csv" + " states no sensor_id (metadata) and " +
                       f.blob +
                       " calibrates sensor 'xsens-mti-g-710': the pairing by sensor was not checked"));
  r = cli::run("evaluate -i '" + f.d / "anon.csv" + "' -m '" + f.blob + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "imucal evaluate: note: "));
  // The original recording names its sensor: no note.
  r = cli::run("apply -m '" + f.blob + "' -i '" + f.csv + "' -o '" + f.d / "o2.csv" + "'", f.d);
  REQUIRE(r.status == 0);
  CHECK_FALSE(has(r.err, "note:"));
}
