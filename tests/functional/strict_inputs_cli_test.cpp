// Issue #12 "Strict inputs": calibration and model JSON refuse unknown keys by name with the nearest
// valid key; every JSON and blob under models/ still loads. Numeric flags are checked before any
// data is read, naming the flag (0, NaN, negative). train finds an unwritable -o before training
// and leaves no log on failure; simulate refuses a duration whose csv cannot fit on the disk; SIGINT
// leaves no *.tmp.* file. The command line: unknown subcommand and misspelt flag get the nearest
// name, `imucal help [CMD]`, `--version` names the blob formats, `-` is stdin/stdout.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_run.hpp"
#include "io/nearest_name.hpp"
#include "model/blob_file.hpp"
#include "model/calibration.hpp"
#include "model/model_json.hpp"

using nlohmann::json;

namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const char* kCal = R"({ "format": "imucal.calibration", "version": 1, "sensor_id": "s", "rate_hz": 100,
  "gyro": { "bias": [0, 0, 0], "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "units": "rad/s" },
  "accel": { "bias": [0, 0, 0], "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "units": "m/s2" } })";

std::string export_error(cli::TempDir& d, const json& j) {
  cli::write_text(d / "c.json", j.dump());
  const cli::Result r = cli::run("export -i '" + d / "c.json" + "' -o '" + d / "c.bin" + "'", d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_FALSE(cli::exists(d / "c.bin"));
  return r.err;
}

}  // namespace

TEST_CASE("nearest name: close misspellings are offered, far ones are not", "[strict][names]") {
  using imucal::host::nearest_name;
  CHECK(nearest_name("g_sensitivty", {"bias", "matrix", "units", "range", "g_sensitivity"}).value() ==
        "g_sensitivity");
  CHECK(nearest_name("unit", {"bias", "matrix", "units", "range"}).value() == "units");
  CHECK(nearest_name("calibrat", {"simulate", "calibrate", "convert"}).value() == "calibrate");
  CHECK(nearest_name("--methd", {"--method", "--output"}).value() == "--method");
  CHECK_FALSE(nearest_name("zzzz", {"bias", "matrix"}).has_value());
  CHECK(imucal::host::edit_distance("ab", "ba") == 1);
}

TEST_CASE("calibration and model JSON refuse unknown keys by name, with the nearest valid key",
          "[strict][json]") {
  cli::TempDir d;
  json j = json::parse(kCal);
  j["gyro"]["g_sensitivty"] = json::array({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  CHECK(has(export_error(d, j), "'gyro.g_sensitivty' is not a known key (did you mean 'g_sensitivity'?)"));
  j = json::parse(kCal);
  j["accel"].erase("units");
  j["accel"]["unit"] = "counts";
  CHECK(has(export_error(d, j), "'accel.unit' is not a known key (did you mean 'units'?)"));
  j = json::parse(kCal);
  j["sensorid"] = "x";
  CHECK(has(export_error(d, j), "'sensorid' is not a known key (did you mean 'sensor_id'?)"));
  j = json::parse(kCal);
  j["nn"] = json::object();
  CHECK(has(export_error(d, j), "'nn' is read only in an imucal.model document"));
  j = json::parse(kCal);
  j["format"] = "imucal.model";
  json dense = {{"type", "dense"},   {"in", 1},       {"out", 1},
                {"weight", {{1.0}}}, {"bias", {0.0}}, {"activaton", "tanh"}};
  j["nn"] = {{"inputs", {"gz"}}, {"outputs", {"gz"}}, {"layers", {dense}}};
  CHECK(has(export_error(d, j), "'nn.layers[0].activaton' is not a known key (did you mean 'activation'?)"));
  j["nn"]["layers"][0].erase("activaton");
  j["nn"]["input_means"] = {0.0};
  CHECK(has(export_error(d, j), "'nn.input_means' is not a known key (did you mean 'input_mean'?)"));
}

TEST_CASE("every calibration, model and blob under models/ still loads under the strict reader",
          "[strict][json]") {
  namespace fs = std::filesystem;
  int json_files = 0, blobs = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(IMUCAL_SOURCE_DIR) + "/models")) {
    const std::string p = e.path().string();
    if (e.path().extension() == ".json") {
      INFO(p);
      const json j = json::parse(cli::slurp(p));
      CHECK_NOTHROW(imucal::host::model_from_json(j, p));
      ++json_files;
    } else if (e.path().extension() == ".bin") {
      INFO(p);
      const auto bytes = imucal::host::read_blob_file(p);
      const auto m = imucal::host::decode_blob(bytes, p);
      // inspect's JSON of the blob is read back too (its "blob" key is known).
      json back = imucal::host::model_to_json(*m);
      back["blob"] = {{"format_version", m->format_version}};
      CHECK_NOTHROW(imucal::host::model_from_json(back, p + " (inspected)"));
      ++blobs;
    }
  }
  CHECK(json_files >= 2);
  CHECK(blobs >= 3);
}

TEST_CASE("numeric flags are refused before any data is read, naming the flag", "[strict][flags]") {
  cli::TempDir d;
  cli::write_text(d / "c.json", kCal);
  cli::write_text(d / "bad.csv", "not a recording\n");
  const std::string missing = "'" + d / "bad.csv" + "'";  // never read: the flag is judged first
  struct Case {
    std::string args, flag;
  };
  // Outputs inside the test's folder (cli::run does not change the working directory).
  const auto out = [&d](const char* name) { return "'" + d / name + "'"; };
  const Case cases[] = {
      {"export -i '" + d / "c.json" + "' -o " + out("x.bin") + " --rate 0", "--rate"},
      {"export -i '" + d / "c.json" + "' -o " + out("x.bin") + " --rate nan", "--rate"},
      {"export -i '" + d / "c.json" + "' -o " + out("x.bin") + " --rate -5", "--rate"},
      {"export -i '" + d / "c.json" + "' -o " + out("x.bin") + " --gyro-range -1", "--gyro-range"},
      {"export -i '" + d / "c.json" + "' -o " + out("x.bin") + " --accel-range inf", "--accel-range"},
      {"calibrate --method lsq -i " + missing + " -o " + out("c2.json") + " --gravity -9.8", "--gravity"},
      {"calibrate --method lsq -i " + missing + " -o " + out("c2.json") + " --latitude 91", "--latitude"},
      {"calibrate --method lsq -i " + missing + " -o " + out("c2.json") + " --rate nan", "--rate"},
      {"calibrate --method lsq -i " + missing + " -o " + out("c2.json") + " --rate-ref 0", "--rate-ref"},
      {"calibrate --method ferraris -i " + missing + " -o " + out("c2.json") + " --rotation-deg 0",
       "--rotation-deg"},
      {"calibrate --method lsq -i " + missing + " -o " + out("c2.json") + " --accel-counts-per-g nan",
       "--accel-counts-per-g"},
      {"apply -m '" + d / "c.json" + "' -i " + missing + " -o " + out("o.csv") + " --rate -1", "--rate"},
      {"evaluate -i " + missing + " --window nan", "--window"},
      {"simulate --scenario static --duration nan -o " + out("s.csv"), "--duration"},
      {"simulate --scenario dynamic --motion-amplitude nan -o " + out("s.csv"), "--motion-amplitude"},
      {"simulate --scenario six-position --duration-scale -1 -o " + out("s.csv"), "--duration-scale"},
      {"truth -i " + missing + " --protocol '" + d / "c.json" + "' -o " + out("t.csv") + " --guard nan",
       "--guard"},
      {"demo --duration-scale 0 --out-dir '" + d / "demo" + "'", "--duration-scale"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const cli::Result r = cli::run(c.args, d);
    CHECK(r.status == 2);
    CHECK(has(r.err, c.flag + ": must be a finite number"));
    CHECK_FALSE(has(r.err, "bad.csv"));
  }
  // Nothing was written: every output above names a file in the test's folder.
  for (const char* f : {"x.bin", "c2.json", "o.csv", "s.csv", "t.csv", "demo"})
    CHECK_FALSE(cli::exists(d / f));
  // The thread count from the environment, judged before anything is read or written.
  const std::string export_args = "export -i '" + d / "c.json" + "' -o '" + d / "t.bin" + "'";
  for (const char* bad : {"0", "abc", "-1", "100"}) {
    const cli::Result r = cli::run(export_args, d, std::string("IMUCAL_THREADS=") + bad);
    INFO(bad);
    CHECK(r.status == 1);
    CHECK(has(r.err, "IMUCAL_THREADS: expected a whole number of threads from 1 to 64, got '"));
    CHECK_FALSE(cli::exists(d / "t.bin"));
  }
  CHECK(cli::run(export_args, d, "IMUCAL_THREADS=1").status == 0);
  CHECK(cli::exists(d / "t.bin"));
}

TEST_CASE("the command line: unknown command and flag get the nearest, help, --version, - for stdio",
          "[strict][cli]") {
  cli::TempDir d;
  cli::Result r = cli::run("calibrat", d);
  CHECK(r.status == 2);
  CHECK(has(r.err, "unknown command 'calibrat' (did you mean 'calibrate'?)"));
  r = cli::run("calibrate --methd lsq -i x.csv -o y.json", d);
  CHECK(r.status == 2);
  CHECK(has(r.err, "unknown flag '--methd' (did you mean '--method'?)"));
  r = cli::run("help", d);
  CHECK(r.status == 0);
  CHECK(has(r.out, "calibrate"));
  CHECK(has(r.out, "imucal help [COMMAND]"));
  r = cli::run("help apply", d);
  CHECK(r.status == 0);
  CHECK(has(r.out, "--force"));
  r = cli::run("help calibrat", d);
  CHECK(r.status == 2);
  CHECK(has(r.err, "did you mean 'calibrate'?"));
  r = cli::run("--version", d);
  CHECK(r.status == 0);
  CHECK(has(r.out, "blob formats 1 to 2"));
  // Negative numbers and ranges as values are not taken for flags.
  r = cli::run("simulate --scenario step-rates --rates -1:1:3 --duration-scale 0.01 -o -", d);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(has(r.out, "t,gx,gy,gz"));  // the csv on stdout
  cli::write_text(d / "in.csv", r.out);
  r = cli::run("convert -i - -o - < '" + d / "in.csv" + "'", d);
  CHECK(r.status == 0);
  CHECK(has(r.out, "t,gx,gy,gz"));
  CHECK(has(r.err, "imucal convert:"));  // the summary goes to stderr when the csv is stdout
}

TEST_CASE("train: an unwritable -o fails before training, and no log is left behind", "[strict][train]") {
  cli::TempDir d;
  cli::write_text(d / "cfg.json", R"({ "data": { "train": ["missing.csv"], "format": "csv" },
    "calibration": "fit", "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
    "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"], "mode": "residual",
               "layers": [ { "type": "dense", "out": 3 } ] },
    "training": { "optimizer": "adam", "max_epochs": 2, "mini_batch_size": 32, "sequence_length": 200,
                  "initial_learn_rate": 0.001, "split": [0.8, 0.2], "seed": 1 } })");
  // -o in a folder that does not exist: refused before the data is read.
  cli::Result r = cli::run("train --config '" + d / "cfg.json" + "' -o '" + d / "no/such/m.json" + "'", d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "no/such/m.json"));
  CHECK(has(r.err, "cannot open for writing"));
  // A failure after the log was opened (the data is missing) leaves no m.train.csv.
  r = cli::run("train --config '" + d / "cfg.json" + "' -o '" + d / "m.json" + "'", d);
  CHECK(r.status == 1);
  CHECK_FALSE(cli::exists(d / "m.train.csv"));
  CHECK_FALSE(cli::exists(d / "m.json"));
  for (const auto& e : std::filesystem::directory_iterator(d.path()))
    CHECK_FALSE(has(e.path().filename().string(), ".tmp."));
}

TEST_CASE("simulate refuses a duration whose csv cannot fit on the disk, before simulating",
          "[strict][sim]") {
  cli::TempDir d;
  const cli::Result r = cli::run("simulate --scenario static --duration 1e9 -o '" + d / "s.csv" + "'", d);
  CHECK(r.status == 1);
  CHECK(has(r.err, "2e+11 rows (--duration 1e+09 s at 200 Hz) make about"));
  CHECK(has(r.err, "of csv ("));
  CHECK(has(r.err, "free for"));
  CHECK_FALSE(cli::exists(d / "s.csv"));
  for (const auto& e : std::filesystem::directory_iterator(d.path()))
    CHECK_FALSE(has(e.path().filename().string(), ".tmp."));
}

TEST_CASE("SIGINT during a command leaves no *.tmp.* file", "[strict][signal]") {
  cli::TempDir d;
  // train opens its outputs' temporaries before training; the signal comes while it trains.
  REQUIRE(cli::run("simulate --scenario dynamic --duration-scale 0.05 --seed 3 -o '" + d / "dyn.csv" + "'", d)
              .status == 0);
  cli::write_text(d / "cfg.json", R"({ "data": { "train": ["dyn.csv"], "format": "csv" },
    "calibration": "fit", "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
    "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"], "mode": "residual",
               "layers": [ { "type": "lstm", "hidden_size": 16 }, { "type": "dense", "out": 3 } ] },
    "training": { "optimizer": "adam", "max_epochs": 100000, "mini_batch_size": 32, "sequence_length": 200,
                  "initial_learn_rate": 0.001, "split": [0.8, 0.2], "seed": 1,
                  "validation_patience": 0 } })");
  // (no early stopping: the run lasts until the signal, however fast the reading and the epochs)
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string cfg = d / "cfg.json", out = d / "m.json";
    if (::chdir(d.path().c_str()) != 0) ::_exit(127);
    ::execl(IMUCAL_BINARY, IMUCAL_BINARY, "train", "-q", "--config", cfg.c_str(), "-o", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the temporaries exist (the training has started), then interrupt.
  bool saw_tmp = false;
  for (int i = 0; i < 200 && !saw_tmp; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const auto& e : std::filesystem::directory_iterator(d.path()))
      saw_tmp = saw_tmp || has(e.path().filename().string(), ".tmp.");
  }
  CHECK(saw_tmp);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  for (const auto& e : std::filesystem::directory_iterator(d.path())) {
    INFO(e.path());
    CHECK_FALSE(has(e.path().filename().string(), ".tmp."));
    CHECK_FALSE(has(e.path().filename().string(), "train.csv"));
  }
  CHECK_FALSE(cli::exists(d / "m.json"));
}

TEST_CASE("SIGINT while simulate streams leaves the old file and no *.tmp.*", "[strict][signal][sim]") {
  cli::TempDir d;
  cli::write_text(d / "s.csv", "old\n");
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string out = d / "s.csv", truth = d / "s.cal.json";
    ::execl(IMUCAL_BINARY, IMUCAL_BINARY, "simulate", "--scenario", "static", "--duration", "36000",
            "--truth", truth.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the temporary holds rows (streaming has started: more than the metadata), then interrupt.
  std::uintmax_t streamed = 0;
  for (int i = 0; i < 2400 && streamed < 2'000'000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const auto& e : std::filesystem::directory_iterator(d.path())) {
      std::error_code ec;
      if (has(e.path().filename().string(), ".tmp.")) streamed = std::max(streamed, e.file_size(ec));
    }
  }
  CHECK(streamed >= 2'000'000);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  for (const auto& e : std::filesystem::directory_iterator(d.path())) {
    INFO(e.path());
    CHECK_FALSE(has(e.path().filename().string(), ".tmp."));
  }
  std::ifstream old_file(d / "s.csv");
  std::string old_text((std::istreambuf_iterator<char>(old_file)), std::istreambuf_iterator<char>());
  CHECK(old_text == "old\n");
  CHECK_FALSE(cli::exists(d / "s.cal.json"));
}
