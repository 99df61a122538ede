// `imucal allan` finds where a flicker band ends: a 4 h, 10 Hz gyro record of white noise and a
// flicker band of Gauss-Markov poles from 0.1 to 31.6 s (2 per decade, as the simulator's; the
// continuum's end ln(10^0.5) sum tau_i = 53 s, noise/flicker_band_kernel.hpp) gets
// `noise_fit.gx.flicker_band` with the end within a factor 2 of 53 s, an upper end at or above it, B within
// 15 % of the truth, and a console line naming the calibrate flag; `--no-band-end` gives the plain five terms
// (end null, not searched), which leave a larger residual; a record whose band reaches past it (poles to 10^5
// s) gets no end.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

const cli::TempDir& dir() {
  static const cli::TempDir d;
  return d;
}

std::string q(const std::string& p) { return "'" + p + "'"; }

constexpr double kPi = 3.14159265358979323846;
constexpr double kB = 2e-4;  // rad/s

// One gx value (rad/s) a line: white N (meeting the floor at 2.3 s, hiding the band's lower edge)
// + flicker poles 0.1 s .. tau_hi at 2 per decade.
std::string record(const std::string& name, double tau_hi, unsigned seed) {
  const std::string path = dir() / (name + ".txt");
  const double rate = 10.0, dt = 1.0 / rate, hours = 4.0, n_white = 2e-4;
  const double r = std::sqrt(10.0), s = kB * std::sqrt(std::log(r) / kPi);
  std::vector<double> a, drive, state;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double tau = 0.1; tau <= tau_hi * 1.0001; tau *= r) {
    a.push_back(std::exp(-dt / tau));
    drive.push_back(s * std::sqrt(1.0 - a.back() * a.back()));
    state.push_back(s * g(rng));
  }
  std::ofstream out(path);
  char line[32];
  for (std::size_t k = 0; k < static_cast<std::size_t>(hours * 3600.0 * rate); ++k) {
    double y = n_white * std::sqrt(rate) * g(rng);
    for (std::size_t i = 0; i < a.size(); ++i) {
      y += state[i];
      state[i] = a[i] * state[i] + drive[i] * g(rng);
    }
    std::snprintf(line, sizeof line, "%.9e\n", y);
    out << line;
  }
  return path;
}

std::string allan(const std::string& in, const std::string& out, const std::string& extra = "") {
  return "allan --format column --column-names gx --tau0 0.1 -i " + q(in) + " -o " + q(out) + extra;
}

}  // namespace

TEST_CASE("allan reports where the flicker band ends and the calibrate flag", "[allan][band]") {
  const std::string in = record("band32", 31.7, 5);
  const cli::Result r = cli::run(allan(in, dir() / "band.json"), dir());
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir() / "band.json"));
  const nlohmann::json& band = j["noise_fit"]["gx"]["flicker_band"];
  INFO(band.dump());
  REQUIRE(band["end_s"].is_number());
  CHECK(band["end_s"].get<double>() > 26.0);
  CHECK(band["end_s"].get<double>() < 106.0);
  REQUIRE(band["end_upper_s"].is_number());
  CHECK(band["end_upper_s"].get<double>() >= 53.0);
  CHECK(band["evidence"].get<double>() > band["evidence_needed"].get<double>());
  CHECK(j["noise"]["gx"]["bias_instability"]["value"].get<double>() == Approx(kB).epsilon(0.15));
  CHECK_THAT(r.out, Catch::Contains("flicker band ends near"));
  CHECK_THAT(r.out, Catch::Contains("--gyro-flicker-tau-max"));

  const cli::Result p = cli::run(allan(in, dir() / "plain.json", " --no-band-end"), dir());
  REQUIRE(p.status == 0);
  const nlohmann::json k = nlohmann::json::parse(cli::slurp(dir() / "plain.json"));
  CHECK(k["noise_fit"]["gx"]["flicker_band"]["end_s"].is_null());
  CHECK(k["noise_fit"]["gx"]["flicker_band"]["searched"] == false);
  CHECK_THAT(p.out, !Catch::Contains("flicker band"));
  // Without the end the five terms cannot follow the fall below the floor.
  INFO("rms relative residual: " << k["noise_fit"]["gx"]["rms_rel_residual"] << " without the end, "
                                 << j["noise_fit"]["gx"]["rms_rel_residual"] << " with it");
  CHECK(k["noise_fit"]["gx"]["rms_rel_residual"].get<double>() >
        2.0 * j["noise_fit"]["gx"]["rms_rel_residual"].get<double>());
}

TEST_CASE("allan takes no band end where the band reaches past the record", "[allan][band]") {
  const std::string in = record("band1e5", 1e5, 6);
  const cli::Result r = cli::run(allan(in, dir() / "wide.json"), dir());
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir() / "wide.json"));
  const nlohmann::json& band = j["noise_fit"]["gx"]["flicker_band"];
  INFO(band.dump());
  CHECK(band["end_s"].is_null());
  CHECK(band["searched"] == true);
  CHECK_THAT(r.out, Catch::Contains("flicker band end: none seen"));
  CHECK(j["noise"]["gx"]["bias_instability"]["value"].get<double>() == Approx(kB).epsilon(0.15));
}
