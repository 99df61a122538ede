// Every command reads every format through the one reader and its flags (cli/input_flags.hpp):
// the same small recording in csv, imutk, imucal, cuyo, xsens, euroc and column through convert,
// apply, allan, evaluate and train; calibrate records the units the data is held in (counts), and
// apply / evaluate refuse a recording held in other units than the blob's; apply without t.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../unit/readers_fixtures.hpp"
#include "cli_run.hpp"

namespace {

const std::string kBlob = std::string(IMUCAL_SOURCE_DIR) + "/models/xsens-mti-g-710-default.bin";

// -i PATH, or --acc/--gyro for imutk.
std::string input_args(const cli::TempDir& d, const std::string& format, const std::string& path) {
  if (format == "imutk")
    return "--format imutk --acc '" + (d / "acc.txt") + "' --gyro '" + (d / "gyr.txt") + "'";
  return "--format " + format + " -i '" + path + "'";
}

// The fixtures are 100 Hz, the blob 200 Hz: apply and evaluate need --force (the pairing check).
const std::string kScale = " --rate 100 --gyro-counts-per-deg-s 131 --accel-counts-per-g 16384";

}  // namespace

TEST_CASE("every format through convert, apply, allan, evaluate and train", "[functional][formats]") {
  for (const char* f : fixtures::kFormats) {
    INFO(f);
    cli::TempDir d;
    const std::string in = input_args(d, f, fixtures::write_format(d, f));

    const cli::Result c = cli::run("convert " + in + kScale + " -o '" + (d / "conv.csv") + "'", d);
    INFO(c.err);
    REQUIRE(c.status == 0);
    CHECK_THAT(c.out, Catch::Contains("64 samples, 100 Hz, gyro rad/s, accel m/s2"));
    CHECK_THAT(c.out, Catch::Contains(
                          "(file: gyro counts at 131 counts per deg/s, accel counts at 16384 counts per g)"));

    const cli::Result a =
        cli::run("apply --force -m '" + kBlob + "' " + in + kScale + " -o '" + (d / "out.csv") + "'", d);
    INFO(a.err);
    REQUIRE(a.status == 0);
    CHECK_THAT(a.out, Catch::Contains("corrected 64 samples"));
    CHECK_THAT(cli::slurp(d / "out.csv"), Catch::Contains("\nt,"));
    CHECK_THAT(cli::slurp(d / "out.csv"), Catch::Contains("gx,gy,gz,ax,ay,az,status\n"));

    const cli::Result al = cli::run("allan " + in + kScale + " --no-fit -o '" + (d / "allan.json") + "'", d);
    INFO(al.err);
    REQUIRE(al.status == 0);
    const nlohmann::json j = nlohmann::json::parse(cli::slurp(d / "allan.json"));
    CHECK(j["tau0"].get<double>() == Approx(0.01));

    // No truth columns in these files and too short for a static segment: evaluate reads them and
    // refuses (no check possible); train reads them and asks for the truth.
    const cli::Result e = cli::run("evaluate --force -m '" + kBlob + "' " + in + kScale + " --no-oracle", d);
    CHECK(e.status == 1);
    CHECK_THAT(e.err, Catch::Contains("true_gx"));
    CHECK_THAT(e.err, Catch::Contains("no static segment was found"));
    std::string data = std::string(R"({ "format": ")") + f +
                       R"(", "rate_hz": 100, "gyro_counts_per_deg_s": 131,
      "accel_counts_per_g": 16384, "train": )" +
                       (std::string(f) == "imutk" ? R"([{"acc": "acc.txt", "gyro": "gyr.txt"}])"
                                                  : "[\"" + fixtures::write_format(d, f) + "\"]") +
                       " }";
    cli::write_text(d / "cfg.json", R"({ "data": )" + data + R"(,
      "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
      "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"],
                 "layers": [ { "type": "dense", "out": 3, "activation": "none" } ] },
      "training": { "max_epochs": 1 } })");
    const cli::Result t =
        cli::run("train --config '" + (d / "cfg.json") + "' -o '" + (d / "m.json") + "'", d);
    CHECK(t.status == 1);
    CHECK_THAT(t.err, Catch::Contains("true_gx"));
    CHECK_FALSE(cli::exists(d / "m.json"));
  }
}

TEST_CASE("evaluate and train read a column file with truth columns", "[functional][formats]") {
  cli::TempDir d;
  REQUIRE(
      cli::run("simulate --scenario dynamic --duration-scale 0.05 --seed 3 -o '" + (d / "dyn.csv") + "'", d)
          .status == 0);
  // The simulated csv as a headerless column file (comma separated; the label field skipped).
  std::string text, line;
  std::istringstream src(cli::slurp(d / "dyn.csv"));
  bool header = true;
  while (std::getline(src, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      REQUIRE(line ==
              "t,gx,gy,gz,ax,ay,az,temp,label,true_gx,true_gy,true_gz,true_ax,true_ay,true_az,true_heading");
      continue;
    }
    text += line + "\n";
  }
  cli::write_text(d / "dyn.txt", text);
  const std::string names =
      " --column-names "
      "t,gx,gy,gz,ax,ay,az,temp,-,true_gx,true_gy,true_gz,true_ax,true_ay,true_az,true_heading";
  const cli::Result csv = cli::run("evaluate -m '" + kBlob + "' -i '" + (d / "dyn.csv") + "' --no-oracle", d);
  REQUIRE(csv.status == 0);
  const cli::Result col = cli::run(
      "evaluate -m '" + kBlob + "' --format column -i '" + (d / "dyn.txt") + "'" + names + " --no-oracle", d);
  INFO(col.err);
  REQUIRE(col.status == 0);
  // The same figures (the table's first line names the file).
  CHECK(col.out.substr(col.out.find('\n')) == csv.out.substr(csv.out.find('\n')));
  cli::write_text(d / "cfg.json", R"({ "data": { "format": "column", "train": ["dyn.txt"], "column_names":
      ["t","gx","gy","gz","ax","ay","az","temp","-","true_gx","true_gy","true_gz","true_ax","true_ay","true_az","true_heading"] },
      "target": { "kind": "rate", "columns": ["true_gx", "true_gy", "true_gz"] },
      "model": { "inputs": ["gx","gy","gz"], "outputs": ["gx","gy","gz"],
                 "layers": [ { "type": "dense", "out": 3, "activation": "none" } ] },
      "training": { "max_epochs": 1, "rate_hz": 200 } })");
  const cli::Result t = cli::run("train --config '" + (d / "cfg.json") + "' -o '" + (d / "m.json") + "'", d);
  INFO(t.err);
  CHECK(t.status == 0);
  CHECK(cli::exists(d / "m.json"));
}

TEST_CASE("calibrate records counts; apply and evaluate refuse other units", "[functional][formats]") {
  cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario six-position --duration-scale 0.2 -o '" + (d / "six.csv") + "'", d)
              .status == 0);
  const cli::Result c = cli::run("calibrate --method six-position -i '" + (d / "six.csv") +
                                     "' --gyro-units counts -o '" + (d / "cal.json") + "'",
                                 d);
  INFO(c.err);
  REQUIRE(c.status == 0);
  CHECK_THAT(c.out, Catch::Contains("counts, accel"));
  const nlohmann::json cal = nlohmann::json::parse(cli::slurp(d / "cal.json"));
  CHECK(cal["gyro"]["units"] == "counts");
  CHECK(cal["accel"]["units"] == "m/s2");
  CHECK(cal["quality"]["gyro"]["residual_rms_units"] == "counts");
  REQUIRE(cli::run("export -i '" + (d / "cal.json") + "' -o '" + (d / "cal.bin") + "'", d).status == 0);

  const cli::Result a = cli::run(
      "apply -m '" + (d / "cal.bin") + "' -i '" + (d / "six.csv") + "' -o '" + (d / "o.csv") + "'", d);
  CHECK(a.status == 1);
  CHECK(cli::lines(a.err) == 1);
  CHECK_THAT(a.err, Catch::Contains("gyro held in rad/s, but"));
  CHECK_THAT(a.err, Catch::Contains("--gyro-units counts"));
  CHECK_FALSE(cli::exists(d / "o.csv"));
  CHECK(cli::run("apply -m '" + (d / "cal.bin") + "' -i '" + (d / "six.csv") + "' --gyro-units counts -o '" +
                     (d / "o.csv") + "'",
                 d)
            .status == 0);
  const cli::Result e = cli::run("evaluate -m '" + (d / "cal.bin") + "' -i '" + (d / "six.csv") + "'", d);
  CHECK(e.status == 1);
  CHECK_THAT(e.err, Catch::Contains("gyro held in rad/s, but"));
  CHECK(cli::run("evaluate -m '" + (d / "cal.bin") + "' -i '" + (d / "six.csv") + "' --gyro-units counts", d)
            .status == 0);
}

TEST_CASE("apply without t: t = row / rate (or counter / rate) written out", "[functional][formats]") {
  cli::TempDir d;
  cli::write_text(d / "not.csv", "gx,gy,gz,ax,ay,az\n0,0,0,0,0,9.8\n0,0,0,0,0,9.8\n0,0,0,0,0,9.8\n");
  const cli::Result no =
      cli::run("apply -m '" + kBlob + "' -i '" + (d / "not.csv") + "' -o '" + (d / "o.csv") + "'", d);
  CHECK(no.status == 1);
  CHECK_THAT(no.err, Catch::Contains("no 't' column: pass --rate HZ"));
  REQUIRE(
      cli::run("apply -m '" + kBlob + "' -i '" + (d / "not.csv") + "' --rate 200 -o '" + (d / "o.csv") + "'",
               d)
          .status == 0);
  CHECK_THAT(cli::slurp(d / "o.csv"), Catch::Contains("t,gx,gy,gz,ax,ay,az,status\n0,"));
  CHECK_THAT(cli::slurp(d / "o.csv"), Catch::Contains("\n0.01,"));
  cli::write_text(d / "cnt.csv",
                  "counter,gx,gy,gz,ax,ay,az\n3,0,0,0,0,0,9.8\n4,0,0,0,0,0,9.8\n6,0,0,0,0,0,9.8\n");
  const cli::Result c = cli::run(
      "apply --force -m '" + kBlob + "' -i '" + (d / "cnt.csv") + "' --rate 100 -o '" + (d / "c.csv") + "'",
      d);
  REQUIRE(c.status == 0);
  CHECK_THAT(c.err, Catch::Contains("warning: "));
  CHECK_THAT(c.err, Catch::Contains("1 dropped samples in 1 counter gaps"));
  CHECK_THAT(cli::slurp(d / "c.csv"), Catch::Contains("\n0.03,6,"));
  // allan refuses the gap
  const cli::Result al = cli::run("allan -i '" + (d / "cnt.csv") + "' --rate 100 --no-fit", d);
  CHECK(al.status == 1);
  CHECK_THAT(al.err, Catch::Contains("Allan analysis needs uniform samples"));
}

TEST_CASE("--help of every reading command lists the shared input flags", "[functional][formats]") {
  cli::TempDir d;
  for (const char* cmd : {"calibrate", "apply", "allan", "train", "evaluate", "convert", "truth"}) {
    INFO(cmd);
    const cli::Result h = cli::run(std::string(cmd) + " --help", d);
    CHECK(h.status == 0);
    for (const char* flag :
         {"--format", "column", "--acc", "--gyro", "--rate", "--gyro-units", "--accel-units",
          "--gyro-counts-per-deg-s", "--accel-counts-per-g", "--column-names"})
      CHECK_THAT(h.out, Catch::Contains(flag));
  }
}
