// `imucal experiment` end to end on scaled-down configs (--scale): --list, the refusal of an
// unknown name, a failing step named with its log and no output folder, and each experiment kind
// checked on its tables: Table 5.2 estimates within the classical chain's sigma of the truth;
// imucal's best within a factor of the oracle where the thesis-style network is far off.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

using nlohmann::json;

namespace {

json run_experiment(const std::string& name, const std::string& scale, const cli::TempDir& dir) {
  const auto r =
      cli::run("experiment " + name + " -q --nice 0 --scale " + scale + " -o '" + (dir / name) + "'", dir);
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const json doc = json::parse(cli::slurp(dir / (name + "/experiment.json")));
  CHECK(doc.at("format") == "imucal.experiment");
  CHECK(doc.at("version") == 1);
  CHECK(doc.at("name") == name);
  CHECK(doc.at("scale").at("factor").get<double>() > 0);
  CHECK(doc.at("seconds").get<double>() > 0);
  // The contract with `imucal report`: units on every column, numbers or null or text in cells,
  // every step's log and outputs present, every figure's csv with its columns.
  for (const auto& t : doc.at("tables")) {
    for (const auto& c : t.at("columns")) CHECK(c.at("unit").is_string());
    for (const auto& row : t.at("rows")) {
      CHECK(row.size() == t.at("columns").size());
      for (const auto& v : row) CHECK((v.is_number() || v.is_string() || v.is_null()));
    }
  }
  for (const auto& s : doc.at("steps")) {
    CHECK(cli::exists(dir / (name + "/" + s.at("log").get<std::string>())));
    for (const auto& o : s.at("outputs")) CHECK(cli::exists(dir / (name + "/" + o.get<std::string>())));
  }
  for (const auto& f : doc.at("figures")) {
    const std::string csv = cli::slurp(dir / (name + "/" + f.at("csv").get<std::string>()));
    const std::string header = csv.substr(0, csv.find('\n'));
    CHECK(header.find(f.at("x").at("column").get<std::string>()) == 0);
    for (const auto& y : f.at("y"))
      CHECK(header.find(y.at("column").get<std::string>()) != std::string::npos);
    CHECK(csv.find('#') == std::string::npos);
  }
  return doc;
}

const json& table(const json& doc, const std::string& id) {
  for (const auto& t : doc.at("tables"))
    if (t.at("id") == id) return t;
  FAIL("no table " << id);
  static json none;
  return none;
}

int column(const json& t, const std::string& name) {
  for (std::size_t i = 0; i < t.at("columns").size(); ++i)
    if (t.at("columns")[i].at("name") == name) return int(i);
  FAIL("no column " << name);
  return -1;
}

}  // namespace

TEST_CASE("experiment --list names every experiment with its thesis section") {
  cli::TempDir dir;
  const auto r = cli::run("experiment --list", dir);
  REQUIRE(r.status == 0);
  for (const char* s :
       {"spst ", "5.2", "Table 5.2", "static-lstm", "5.3.1", "dynamic-lstm", "5.3.2", "fnn-lm", "5.3.3",
        "step-rates", "5.3.4", "strapdown", "5.5.1", "heading-steps", "5.5.2", "Table 5.8"})
    CHECK(r.out.find(s) != std::string::npos);
}

TEST_CASE("experiment refuses an unknown name, a missing -o and a failing step, leaving no folder") {
  cli::TempDir dir;
  auto r = cli::run("experiment spts -o '" + (dir / "out") + "'", dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("unknown experiment 'spts' (did you mean 'spst'?)") != std::string::npos);
  CHECK(cli::lines(r.err) == 1);
  CHECK(!cli::exists(dir / "out"));
  r = cli::run("experiment spst", dir);
  CHECK(r.status == 2);
  // A config whose second step fails: the error names the step and its log; no DIR.
  std::filesystem::create_directories(dir / "cfgs");
  cli::write_text(dir / "cfgs/broken.json",
                  R"({"format": "imucal.experiment-config", "version": 1, "name": "broken",
    "title": "t", "thesis_section": "5.2", "description": "d",
    "steps": [{"name": "sim", "run": "simulate --scenario six-position --duration-scale 0.05 -o sim/six.csv", "outputs": ["sim/six.csv"]},
              {"name": "cal", "run": "calibrate --method lsq -i sim/missing.csv -o cal/x.json", "outputs": ["cal/x.json"]}]})");
  r = cli::run("experiment broken -q --experiments-dir '" + (dir / "cfgs") + "' -o '" + (dir / "out") + "'",
               dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("step 2 'cal'") != std::string::npos);
  CHECK(r.err.find("logs/02-cal.log") != std::string::npos);
  CHECK(cli::lines(r.err) == 1);
  CHECK(!cli::exists(dir / "out"));
  CHECK(cli::exists(dir / "out.failed/logs/02-cal.log"));
  // An existing DIR is refused before anything runs.
  std::filesystem::create_directories(dir / "exists");
  r = cli::run("experiment spst -o '" + (dir / "exists") + "'", dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("exists already") != std::string::npos);
}

TEST_CASE("experiment --all runs every config of a folder into its own subfolder and writes the index") {
  cli::TempDir dir;
  std::filesystem::create_directories(dir / "cfgs");
  for (const char* name : {"a-six", "b-six"})
    cli::write_text(dir / (std::string("cfgs/") + name + ".json"),
                    std::string(R"({"format": "imucal.experiment-config", "version": 1, "name": ")") + name +
                        R"(", "title": "t", "thesis_section": "5.2", "description": "d",
      "steps": [{"name": "sim", "run": "simulate --scenario six-position --duration-scale ${S:0.1} --truth cal/truth.json -o sim/six.csv",
                 "outputs": ["sim/six.csv", "cal/truth.json"]},
                {"name": "cal", "run": "calibrate --method six-position -i sim/six.csv -o cal/six.json", "outputs": ["cal/six.json"]}],
      "tables": [{"kind": "calibration", "truth": "cal/truth.json", "estimate": "cal/six.json"}]})");
  const auto r = cli::run(
      "experiment --all -q --nice 0 --experiments-dir '" + (dir / "cfgs") + "' -o '" + (dir / "all") + "'",
      dir);
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const json index = json::parse(cli::slurp(dir / "all/experiments.json"));
  CHECK(index.at("format") == "imucal.experiment-set");
  REQUIRE(index.at("experiments").size() == 2);
  CHECK(index.at("experiments")[0].at("name") == "a-six");
  for (const char* name : {"a-six", "b-six"}) {
    const json doc = json::parse(cli::slurp(dir / (std::string("all/") + name + "/experiment.json")));
    CHECK(doc.at("tables").size() == 3);
    const auto& accel = doc.at("tables")[1];
    for (const auto& row : accel.at("rows")) CHECK(std::fabs(row[3].get<double>()) < 100.0);  // ug, of 5000
  }
}

TEST_CASE("spst reproduces Table 5.2 within the classical chain's sigma") {
  cli::TempDir dir;
  const json doc = run_experiment("spst", "0.25", dir);
  for (const char* id : {"table_5_2_gyro_bias", "table_5_2_accel_bias", "table_5_2_scale"}) {
    const json& t = table(doc, id);
    const int truth = column(t, "truth"), err = column(t, "error"), sig = column(t, "1-sigma"),
              th = column(t, "thesis");
    REQUIRE(t.at("rows").size() >= 3);
    for (const auto& row : t.at("rows")) {
      INFO(row.dump());
      REQUIRE(row[std::size_t(sig)].is_number());
      // 4 sigma: the fit's sigma covers white and correlated noise (docs/calibration.md)
      CHECK(std::fabs(row[std::size_t(err)].get<double>()) < 4 * row[std::size_t(sig)].get<double>());
      // the thesis's value is within 1 % of the simulated truth (it simulated the same budget)
      CHECK(std::fabs(row[std::size_t(th)].get<double>() - row[std::size_t(truth)].get<double>()) <
            0.011 * std::fabs(row[std::size_t(truth)].get<double>()));
    }
  }
  CHECK(table(doc, "table_5_2_gyro_bias").at("columns")[1].at("unit") == "deg/h");
  CHECK(table(doc, "table_5_2_accel_bias").at("columns")[1].at("unit") == "ug");
}

TEST_CASE("step-rates: imucal's best near the oracle on every unseen test, the thesis-style network not") {
  cli::TempDir dir;
  const json doc = run_experiment("step-rates", "0.25", dir);
  const json& t = table(doc, "unseen_tests_gyro");
  REQUIRE(t.at("rows").size() == 4);
  const int net = column(t, "thesis-style network"), best = column(t, "imucal best"),
            oracle = column(t, "oracle"), raw = column(t, "raw");
  for (const auto& row : t.at("rows")) {
    INFO(row.dump());
    const double o = row[std::size_t(oracle)].get<double>();
    CHECK(row[std::size_t(best)].get<double>() < 1.5 * o);
    CHECK(row[std::size_t(raw)].get<double>() > 5 * o);
    CHECK(row[std::size_t(net)].get<double>() > 2 * row[std::size_t(best)].get<double>());
  }
}

TEST_CASE("strapdown and heading-steps: classical and oracle heading errors small, tables complete") {
  cli::TempDir dir;
  const json s = run_experiment("strapdown", "0.1", dir);
  const json& t = table(s, "table_5_7_final");
  REQUIRE(t.at("rows").size() == 3);
  for (const auto& row : t.at("rows")) {
    INFO(row.dump());
    CHECK(row[std::size_t(column(t, "classical lsq"))].get<double>() < 2.0);              // deg
    CHECK(row[std::size_t(column(t, "oracle (true error model)"))].get<double>() < 2.0);  // deg
  }
  CHECK(table(s, "table_5_6").at("rows").size() == 8);
  // The thesis's 80/20 is train/test: the network is the trained one (the last epoch), never the
  // initial weights a validation part can keep when its loss never falls below theirs.
  for (const char* m : {"strapdown/models/thesis-strapdown.json"}) {
    const json tr = json::parse(cli::slurp(dir / m)).at("training");
    INFO(m << ": " << tr.dump());
    CHECK(tr.at("best_epoch") == tr.at("epochs"));
    CHECK(tr.at("samples").at("validation") == 0);
    CHECK(tr.at("samples").at("test").get<double>() > 0);
  }
  const json h = run_experiment("heading-steps", "0.1", dir);
  const json pass1 = json::parse(cli::slurp(dir / "heading-steps/models/thesis-pass1.json")).at("training");
  CHECK(pass1.at("best_epoch") == pass1.at("epochs"));
  CHECK(pass1.at("samples").at("validation") == 0);
  const json& e = table(h, "rate_error");
  const auto& row = e.at("rows")[0];
  CHECK(row[std::size_t(column(e, "imucal best"))].get<double>() <
        1.5 * row[std::size_t(column(e, "oracle"))].get<double>());
}

TEST_CASE(
    "static-lstm, dynamic-lstm, fnn-lm: the classical chain near the oracle; the 60-neuron FNN fits the "
    "runtime") {
  cli::TempDir dir;
  const json st = run_experiment("static-lstm", "0.2", dir);
  const json& g = table(st, "static_gyro_bias");
  for (const auto& row : g.at("rows"))
    CHECK(std::fabs(row[std::size_t(column(g, "imucal best (classical lsq)"))].get<double>()) <
          30.0);  // deg/h, raw 700
  const json fl = run_experiment("fnn-lm", "0.3", dir);
  CHECK(cli::exists(dir / "fnn-lm/models/fnn-lm.bin"));
  const json model = json::parse(cli::slurp(dir / "fnn-lm/models/fnn-lm.json"));
  CHECK(model.at("nn").at("layers")[0].at("out") == 60);
  // lsq's excess over the oracle on the RMS of 1 s error means of a short run (one realization of
  // the noise): within 1.5 oracle + 5, or within 3 of the calibration's own 1-sigma on that axis
  // at an assumed 1 g / 1 rad/s input (bias and the matrix row's largest entry, in quadrature).
  const json cal = json::parse(cli::slurp(dir / "fnn-lm/cal/classical-lsq.cal.json")).at("quality");
  const auto own_sigma = [&](const char* sensor, int axis, double input, double to_unit) {
    const json& s = cal.at(sensor).at("sigma");
    double m = 0.0;
    for (const auto& v : s.at("matrix")[std::size_t(axis)]) m = std::max(m, v.get<double>());
    return std::hypot(s.at("bias")[std::size_t(axis)].get<double>(), m * input) * to_unit;
  };
  const double gyro_sigma = own_sigma("gyro", 0, 1.0, 180.0 / 3.14159265358979323846 * 3600.0);  // deg/h
  const double accel_sigma = own_sigma("accel", 1, 9.80665, 1e6 / 9.80665);                      // ug
  for (const char* id : {"dynamic_gyro", "dynamic_accel"}) {
    const json& t = table(fl, id);
    const double sigma = std::string(id) == "dynamic_gyro" ? gyro_sigma : accel_sigma;
    for (const auto& row : t.at("rows")) {
      INFO(row.dump() << " own 1-sigma " << sigma);
      const double lsq = row[std::size_t(column(t, "imucal best (classical lsq)"))].get<double>();
      const double oracle = row[std::size_t(column(t, "oracle"))].get<double>();
      CHECK(lsq < std::max(1.5 * oracle + 5.0, oracle + 3.0 * sigma));
    }
  }
  const json dl = run_experiment("dynamic-lstm", "0.3", dir);
  CHECK(table(dl, "table_5_5").at("rows").size() == 10);
}
