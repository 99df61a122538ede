// `imucal allan` end to end: csv and column input, rate vs angle data, JSON/CSV outputs, the
// Kalibr imu.yaml and the gnuplot PNG, and the error contract (one line naming file and line,
// non-zero exit, no partial output). Uses a short simulated recording written in process.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "io/recording.hpp"
#include "sim/simulate.hpp"

namespace fs = std::filesystem;
using namespace imucal::host;

namespace {

using Run = cli::Result;

// `imucal allan ARGS`, run in the test's working folder (the file names in ARGS are relative to it).
Run run(const std::string& args, const std::string& env = "") {
  static const cli::TempDir capture;
  return cli::run("allan " + args, capture, env);
}

nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

const std::string& sim_csv() {
  static const std::string path = [] {
    sim::ImuSpec spec = sim::xsens_mti_g710();
    spec.rate_hz = 50.0;
    sim::ScenarioOptions o;
    o.duration_s = 1200.0;
    write_csv("allan_cli_static.csv", sim::simulate(spec, "static", 7, o));
    return std::string("allan_cli_static.csv");
  }();
  return path;
}

}  // namespace

TEST_CASE("allan on a csv recording: JSON with all six axes, noise terms, Kalibr and PNG", "[allan][ext]") {
  fs::remove("allan_cli.json");
  const Run r = run("-i " + sim_csv() +
                    " --taus decade -o allan_cli.json --kalibr allan_cli.yaml --plot allan_cli.png");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = load("allan_cli.json");
  CHECK(j["format"] == "imucal.allan");
  CHECK(j["version"] == 1);
  CHECK(j["tau0"].get<double>() == Approx(0.02));  // from the `t` column
  for (const char* a : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    INFO(a);
    const auto& ax = j["axes"][a];
    REQUIRE(ax["tau"].size() == ax["oadev"].size());
    REQUIRE(ax["tau"].size() == ax["n"].size());
    CHECK(ax["tau"][0].get<double>() == Approx(0.02));
    CHECK(ax["n"][0].get<long>() == 60001 - 2);
    for (const char* term : {"quantization", "white", "bias_instability", "random_walk", "ramp"}) {
      const auto& t = j["noise"][a][term];
      CHECK(t.contains("value"));
      CHECK(t.contains("unit"));
      CHECK(t.contains("discrete"));
      CHECK(t.contains("discrete_unit"));
    }
  }
  CHECK(j["noise"]["gx"]["white"]["unit"] == "rad/s/sqrt(Hz)");
  CHECK(j["noise"]["gx"]["white"]["customary"].get<double>() == Approx(1.0).epsilon(0.05));
  CHECK(j["noise"]["ax"]["white"]["customary"].get<double>() == Approx(60.0).epsilon(0.05));
  CHECK(j["noise"]["ax"]["bias_instability"]["unit"] == "m/s^2");
  std::ifstream y("allan_cli.yaml");
  std::stringstream ys;
  ys << y.rdbuf();
  for (const char* k : {"gyroscope_noise_density:", "gyroscope_random_walk:", "accelerometer_noise_density:",
                        "accelerometer_random_walk:", "update_rate: 50"}) {
    CHECK(ys.str().find(k) != std::string::npos);
  }
  std::ifstream png("allan_cli.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  CHECK(std::string(sig + 1, 3) == "PNG");
  CHECK(fs::file_size("allan_cli.png") > 10000);
}

TEST_CASE("allan: csv output, chosen columns, deg/s units, several deviations", "[allan][ext]") {
  Run r = run("-i " + sim_csv() +
              " --columns gz --taus 0.02,0.2,2 --deviation adev --deviation tdev"
              " --no-fit -o allan_cli.csv");
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::ifstream in("allan_cli.csv");
  std::string comment, header, row;
  std::getline(in, comment);
  std::getline(in, header);
  CHECK(comment.rfind("#", 0) == 0);
  CHECK(header == "axis,tau_s,adev,n_adev,tdev,n_tdev");
  int rows = 0;
  double first_adev = 0.0;
  while (std::getline(in, row)) {
    ++rows;
    if (rows == 1) {
      CHECK(row.rfind("gz,0.02,", 0) == 0);
      first_adev = std::stod(row.substr(8));
    }
  }
  CHECK(rows == 3);
  // The same column declared in deg/s is that much larger in rad/s.
  r = run("-i " + sim_csv() + " --columns gz --gyro-units deg/s --taus 0.02 --deviation adev --no-fit");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["axes"]["gz"]["adev"][0].get<double>() == Approx(first_adev * M_PI / 180.0).epsilon(1e-12));
}

TEST_CASE("allan: angle data gives the same deviations as the rate it integrates", "[allan][ext]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::ofstream rate("allan_cli_rate.txt"), angle("allan_cli_angle.txt");
  rate << "# rate\n";
  angle << "# angle\n" << 0.0 << '\n';
  double th = 0.0;
  rate.precision(17);
  angle.precision(17);
  for (int i = 0; i < 5000; ++i) {
    const double y = 0.01 * g(rng);
    rate << y << '\n';
    th += y * 0.1;
    angle << th << '\n';
  }
  rate.close();
  angle.close();
  const Run a =
      run("--format column -i allan_cli_rate.txt --rate 10 --taus all --deviation oadev --deviation totdev "
          "--no-fit -o allan_cli_a.json");
  const Run b =
      run("--format column -i allan_cli_angle.txt --data-type angle --tau0 0.1 --taus all --deviation oadev "
          "--deviation totdev --no-fit -o allan_cli_b.json");
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const auto ja = load("allan_cli_a.json")["axes"]["value"], jb = load("allan_cli_b.json")["axes"]["value"];
  REQUIRE(ja["tau"] == jb["tau"]);
  CHECK(ja["n"] == jb["n"]);
  for (const char* d : {"oadev", "totdev"}) {
    for (std::size_t i = 0; i < ja["tau"].size(); ++i) {
      if (ja[d][i].is_null()) continue;
      CHECK(ja[d][i].get<double>() == Approx(jb[d][i].get<double>()).epsilon(1e-9));
    }
  }
}

TEST_CASE("allan: bad input is one line naming file and line, and no output is left", "[allan][ext]") {
  std::ofstream("allan_cli_bad.txt") << "# c\n1.0\n2.0\nabc\n";
  fs::remove("allan_cli_bad.json");
  Run r = run("--format column -i allan_cli_bad.txt --tau0 1 -o allan_cli_bad.json");
  CHECK(r.status != 0);
  CHECK(r.err == "imucal: allan_cli_bad.txt:4: expected one finite number per line, got 'abc'\n");
  CHECK(!fs::exists("allan_cli_bad.json"));

  r = run("--format column -i allan_cli_rate.txt -o allan_cli_bad.json");
  CHECK(r.status != 0);
  CHECK(r.err.find("--rate HZ or --tau0 S") != std::string::npos);
  CHECK(!fs::exists("allan_cli_bad.json"));

  r = run("--format column -i allan_cli_rate.txt --tau0 0.1 --taus 0.15 -o allan_cli_bad.json");
  CHECK(r.status != 0);
  CHECK(r.err.find("not a whole multiple") != std::string::npos);

  // Too short for the fit: named, with the way out.
  std::ofstream("allan_cli_short.txt") << "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n";
  r = run("--format column -i allan_cli_short.txt --tau0 1 -o allan_cli_bad.json");
  CHECK(r.status != 0);
  CHECK(r.err.rfind("imucal: allan_cli_short.txt: axis 'value': noise fit:", 0) == 0);
  CHECK(r.err.find("--no-fit") != std::string::npos);
  CHECK(run("--format column -i allan_cli_short.txt --tau0 1 --no-fit").status == 0);

  // A gap in the `t` column is named by its line.
  std::ofstream("allan_cli_gap.csv") << "t,gx\n0,1\n0.1,2\n0.2,3\n0.5,4\n0.6,5\n";
  r = run("-i allan_cli_gap.csv --no-fit -o allan_cli_bad.json");
  CHECK(r.status != 0);
  CHECK(r.err.rfind("imucal: allan_cli_gap.csv:5: column 't': step 0.3 s", 0) == 0);
  CHECK(!fs::exists("allan_cli_bad.json"));

  // Without gnuplot on PATH: a clear error, and neither the JSON nor the PNG is written.
  r = run("--format column -i allan_cli_rate.txt --tau0 0.1 -o allan_cli_bad.json --plot allan_cli_bad.png",
          "PATH=/nonexistent");
  CHECK(r.status != 0);
  CHECK(r.err.find("gnuplot not found") != std::string::npos);
  CHECK(!fs::exists("allan_cli_bad.json"));
  CHECK(!fs::exists("allan_cli_bad.png"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("allan --help names the units", "[allan][ext]") {
  const Run r = run("--help");
  CHECK(r.status == 0);
  for (const char* s : {"rad/s", "m/s^2", "Hz", "0.664", "oadev", "totdev", "--kalibr", "--plot"}) {
    CHECK(r.out.find(s) != std::string::npos);
  }
}
