// `imucal simulate --protocol-out --no-truth`, `imucal truth` and `imucal evaluate` on a recording
// without truth, through the command: outputs, the segment and ramp tables, masked rows, refusals (one line,
// exit 1, no output file).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

TEST_CASE("simulate --protocol-out --no-truth, then truth and a truth-less evaluate") {
  cli::TempDir d;
  const std::string rec = d / "rec.csv", proto = d / "p.json", out = d / "rec_truth.csv";
  auto r = cli::run("simulate --scenario six-position --duration-scale 0.1 --no-truth --protocol-out '" +
                        proto + "' -o '" + rec + "'",
                    d);
  REQUIRE(r.status == 0);
  const std::string csv = cli::slurp(rec);
  const std::string header =
      csv.substr(csv.find("\nt,") + 1, csv.find('\n', csv.find("\nt,") + 1) - csv.find("\nt,") - 1);
  CHECK(header == "t,gx,gy,gz,ax,ay,az,temp,label");
  const auto p = nlohmann::json::parse(cli::slurp(proto));
  CHECK(p["format"] == "imucal.protocol");
  CHECK(p["segments"].size() == 6);

  r = cli::run("truth -i '" + rec + "' --protocol '" + proto + "' -o '" + out + "'", d);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("true gyro [deg/s]") && Catch::Contains("true accel [m/s^2]") &&
                        Catch::Contains("static x_down") &&
                        Catch::Contains("Earth rate full (heading 30 deg)") &&
                        Catch::Contains("the other rows are NaN (masked)"));
  const std::string t = cli::slurp(out);
  CHECK(t.find("true_gx") != std::string::npos);
  CHECK(t.find(",nan,nan,nan,nan,nan,nan,nan") != std::string::npos);
  CHECK(t.find("# truth_source=protocol") != std::string::npos);

  r = cli::run("truth -i '" + out + "' --protocol '" + proto + "' -o '" + (d / "again.csv") + "'", d);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("already has truth columns") && Catch::Contains("--replace"));
  CHECK_FALSE(cli::exists(d / "again.csv"));

  r = cli::run("evaluate -i '" + rec + "' --protocol '" + proto + "'", d);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out,
             Catch::Contains("no truth columns") && Catch::Contains("static |a| = g") &&
                 Catch::Contains("not possible: rate hold = commanded rate: the protocol has no rate hold"));
  r = cli::run("evaluate -i '" + rec + "' --json '" + (d / "e.json") + "'", d);
  CHECK(r.status == 1);
  CHECK_FALSE(cli::exists(d / "e.json"));

  // A protocol with a pose the recording does not have: refused, one line, no output.
  nlohmann::json wrong = p;
  wrong["segments"][2]["pose"] = "y_up";
  cli::write_text(d / "wrong.json", wrong.dump());
  r = cli::run("truth -i '" + rec + "' --protocol '" + (d / "wrong.json") + "' -o '" + (d / "w.csv") + "'",
               d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("segment 3 (static y_up") &&
                        Catch::Contains("expected the pose y_up, found x_up"));
  CHECK_FALSE(cli::exists(d / "w.csv"));

  r = cli::run("simulate --scenario dynamic --duration-scale 0.05 --protocol-out '" + (d / "dyn.json") +
                   "' -o '" + (d / "dyn.csv") + "'",
               d);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("has no bench protocol"));
  CHECK_FALSE(cli::exists(d / "dyn.csv"));
}

TEST_CASE("truth on the ramps of a step-rates protocol; --no-ramps masks them; a wrong ramp is refused") {
  cli::TempDir d;
  const std::string rec = d / "rec.csv", proto = d / "p.json";
  auto r = cli::run(
      "simulate --scenario step-rates --rates=-1:1:3 --duration-scale 0.25 --no-truth --protocol-out '" +
          proto + "' -o '" + rec + "'",
      d);
  REQUIRE(r.status == 0);
  const auto p = nlohmann::json::parse(cli::slurp(proto));
  REQUIRE(p["segments"].size() == 5);  // rest, -1, 0 (a static), +1 rad/s, rest
  CHECK(p["segments"][1]["ramp"]["profile"] == "cycloidal");
  CHECK(p["segments"][1]["ramp"]["duration_s"] == 5.0);
  CHECK(p["segments"][2]["ramp"]["duration_s"] == 2.0);
  CHECK(p["segments"][4]["ramp"]["duration_s"] == 5.0);

  const std::string flags = " --window 0.5 --guard 0.5";
  r = cli::run("truth -i '" + rec + "' --protocol '" + proto + "' -o '" + (d / "t.csv") + "'" + flags, d);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("sigma_t0_ms") && Catch::Contains("4 ramps fitted: t0 - gap start"));
  r = cli::run(
      "truth -i '" + rec + "' --protocol '" + proto + "' -o '" + (d / "m.csv") + "'" + flags + " --no-ramps",
      d);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("ramps fitted") == std::string::npos);
  auto nan_rows = [](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = text.find(",nan,nan,nan"); at != std::string::npos;
         at = text.find(",nan,nan,nan", at + 1))
      ++n;
    return n;
  };
  const std::size_t with = nan_rows(cli::slurp(d / "t.csv")), without = nan_rows(cli::slurp(d / "m.csv"));
  CHECK(with < without);
  CHECK(without - with > 200 * 14 / 2);  // the ramps (5 + 2 + 2 + 5 s at 200 Hz), less the guards

  nlohmann::json wrong = p;  // the 2 s ramp between -1 and 0 rad/s said to take 1 s
  wrong["segments"][2]["ramp"]["duration_s"] = 1.0;
  cli::write_text(d / "wrong.json", wrong.dump());
  r = cli::run(
      "truth -i '" + rec + "' --protocol '" + (d / "wrong.json") + "' -o '" + (d / "w.csv") + "'" + flags, d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err,
             Catch::Contains("segment 3 (static z_up") && Catch::Contains("does not follow the profile"));
  CHECK_FALSE(cli::exists(d / "w.csv"));
}
