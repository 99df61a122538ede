// `imucal truth` in process (protocol/protocol_truth.hpp): round trips against the simulator's
// truth (simulate with truth, strip it, rebuild it from the scenario's protocol) and refusals of
// protocols that do not match the recording, naming the segment.
// Tolerances on the rows that get truth: accel 1e-9 m/s^2 (gravity in the pose is exact); gyro on
// statics at a known heading 1e-9 rad/s; elsewhere (statics after a rate hold, rate holds) the
// horizontal Earth rate Omega cos(lat) the protocol cannot know, plus 1e-9 rad/s; on the rows
// between two holds joined by a `ramp` (start t0 fitted, ramp_fit.hpp) that plus the largest slope
// of the cycloid times 5 sigma_t0, 2 |w1 - w0| / D x 5 sigma_t0 (a truth error of |w'| dt0), plus
// 0.002 |w1 - w0| for a bias of t0 beyond sigma_t0 seen with the nonlinear preset (rate-test's
// -1 -> +1 rad/s reversals: t0 3 ms = 8 sigma_t0 early, a truth error of 1.3e-3 rad/s = 0.0006
// |w1 - w0|: the preset's even-order scale error, which the holds' two-point calibration at +-w
// leaves mid-ramp, shifts t0 by +-2-3 ms with the reversal's direction; the linear preset's
// reversal t0 agree within 0.4 ms; step-rates: within 4 sigma_t0, checked).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/earth.hpp"
#include "protocol/protocol_truth.hpp"
#include "sim/imu_spec.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
namespace pr = imucal::host::protocol;

namespace {

const double kHorizontalEarth = kEarthRateRadPerS * std::cos(48.08 * kDegToRad);

// The protocol without its ramps: the transitions masked.
nlohmann::json without_ramps(nlohmann::json j) {
  for (auto& seg : j["segments"]) seg.erase("ramp");
  return j;
}

// A transition row (no label) still moving: its simulated rate more than kSettled from that of the
// nearest labelled row. The last samples of a smooth ramp are within 1e-6 rad/s of the hold (the
// step-rates s-curve 20 ms before its hold: 4e-7 rad/s, 1e-3 of one sample's white noise), which no
// detector can tell from it; truth given there is held to max_gyro's tolerance, that of the rows
// after a rate hold (the horizontal Earth rate + 1e-9 rad/s), not the known-heading 1e-9.
constexpr double kSettled = 1e-6;  // rad/s
bool moving(const Recording& rec, const std::vector<std::string>& label, std::size_t i) {
  std::size_t j = i;
  for (std::size_t d = 1; d < label.size(); ++d) {
    if (i + d < label.size() && !label[i + d].empty()) {
      j = i + d;
      break;
    }
    if (i >= d && !label[i - d].empty()) {
      j = i - d;
      break;
    }
  }
  if (j == i) return true;
  for (int c = 0; c < 3; ++c)
    if (std::abs(rec.col(kTruthColumns[c])[i] - rec.col(kTruthColumns[c])[j]) > kSettled) return true;
  return false;
}

struct RoundTrip {
  std::size_t truth_rows = 0, labelled_rows = 0, steady = 0;
  std::size_t truth_on_transitions = 0;  // truth given on a row still moving (moving())
  std::size_t labelled_without_truth = 0;
  std::size_t ramps = 0, ramp_rows = 0;  // rows between holds joined by a ramp, given truth
  double max_ramp_ratio = 0.0;           // |protocol - simulator| gyro / its tolerance there
  double max_t0_error = 0.0;             // |t0 - the simulator's| / sigma_t0 (ramp_t0 given)
  double rate_hz = 0.0;
  double max_gyro = 0.0, max_accel = 0.0, max_gyro_known_heading = 0.0;  // |protocol - simulator|
};

RoundTrip round_trip(const std::string& scenario, const sim::ScenarioOptions& o, const pr::MatchOptions& mo,
                     const std::vector<double>& ramp_t0 = {}) {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710-nonlinear");
  const Recording rec = sim::simulate(spec, scenario, 7, o);
  const pr::Protocol p = pr::parse_protocol(sim::scenario_protocol(spec, scenario, o), "sim.protocol.json");
  const Recording bench = sim::without_truth(rec);
  REQUIRE_FALSE(bench.has("true_gx"));
  const pr::TruthResult r = pr::protocol_truth(bench, p, mo);
  const Recording& out = r.recording;
  RoundTrip rt;
  rt.steady = p.steady_count();
  rt.rate_hz = spec.rate_hz;
  const auto& heading = out.col(kTrueHeadingColumn);
  const auto& label = rec.text.at("label");
  const auto& t = rec.col(kTimeColumn);
  rt.ramps = r.ramps.size();
  for (std::size_t k = 0; k < r.ramps.size() && k < ramp_t0.size(); ++k)
    rt.max_t0_error = std::max(rt.max_t0_error, std::abs(r.ramps[k].t0 - ramp_t0[k]) / r.ramps[k].sigma_t0);
  for (std::size_t i = 0; i < out.rows(); ++i) {
    rt.labelled_rows += label[i].empty() ? 0 : 1;
    if (!std::isfinite(out.col(kTruthColumns[0])[i])) {
      rt.labelled_without_truth += label[i].empty() ? 0 : 1;
      continue;
    }
    ++rt.truth_rows;
    const pr::RampTruth* ramp = nullptr;
    for (const pr::RampTruth& x : r.ramps) {
      if (t[i] > x.gap_start && t[i] < x.gap_end) ramp = &x;
    }
    if (ramp) {
      ++rt.ramp_rows;
      const double d = p.segments[ramp->segment].ramp->duration_s;
      const double dw = std::abs(ramp->w1 - ramp->w0);
      const double tol = 2.0 * dw / d * 5.0 * ramp->sigma_t0 + 0.002 * dw + kHorizontalEarth + 1e-9;
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(out.col(kTruthColumns[c])[i] - rec.col(kTruthColumns[c])[i]);
        rt.max_ramp_ratio = std::max(rt.max_ramp_ratio, e / tol);
      }
      for (int c = 3; c < 6; ++c)
        rt.max_accel =
            std::max(rt.max_accel, std::abs(out.col(kTruthColumns[c])[i] - rec.col(kTruthColumns[c])[i]));
      continue;
    }
    if (label[i].empty()) rt.truth_on_transitions += moving(rec, label, i) ? 1 : 0;
    for (int c = 0; c < 6; ++c) {
      const double d = std::abs(out.col(kTruthColumns[c])[i] - rec.col(kTruthColumns[c])[i]);
      if (c < 3) {
        rt.max_gyro = std::max(rt.max_gyro, d);
        if (std::isfinite(heading[i])) rt.max_gyro_known_heading = std::max(rt.max_gyro_known_heading, d);
      } else {
        rt.max_accel = std::max(rt.max_accel, d);
      }
    }
  }
  return rt;
}

}  // namespace

TEST_CASE("truth round trip: six-position, rate-test, step-rates, heading-steps") {
  pr::MatchOptions mo;
  struct Case {
    std::string scenario;
    double scale;
    std::vector<double> rates;
    double max_lost_s;  // labelled rows without truth, s per steady segment (detector's ends, guards, cuts)
  };
  for (const Case& c : {Case{"six-position", 0.1, {}, 4.5}, Case{"rate-test", 0.2, {}, 4.5},
                        Case{"step-rates", 0.25, {-1.0, -0.5, -0.45, 0.2, 0.25, 1.0}, 4.5},
                        Case{"heading-steps", 0.05, {}, 4.5}}) {
    sim::ScenarioOptions o;
    o.duration_scale = c.scale;
    o.step_rates = c.rates;
    INFO(c.scenario);
    mo.window_s = c.scenario == "step-rates" ? 0.5 : 1.0;  // its end rests are 2.5 s
    const RoundTrip rt = round_trip(c.scenario, o, mo);
    CHECK(rt.truth_on_transitions == 0);
    CHECK(rt.truth_rows - rt.ramp_rows <= rt.labelled_rows);
    CHECK(double(rt.labelled_without_truth) <= c.max_lost_s * rt.rate_hz * double(rt.steady));
    CHECK(rt.max_accel < 1e-9);
    CHECK(rt.max_gyro_known_heading < 1e-9);
    CHECK(rt.max_gyro < kHorizontalEarth + 1e-9);
    CHECK(rt.max_ramp_ratio <= 1.0);
    if (c.scenario == "rate-test" || c.scenario == "step-rates") {
      CHECK(rt.ramps > 0);
      CHECK(rt.ramp_rows > 0);
    }
  }
}

TEST_CASE("truth on the ramps between step-rates holds: t0 fitted within 4 sigma, truth within 5 sigma_t0") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.25;
  o.step_rates = {-1.0, -0.9, -0.85, 0.0, 0.05, 1.0};
  pr::MatchOptions mo;
  mo.window_s = 0.5;
  mo.guard_s = 0.5;
  // The simulator's ramp starts (scenarios.cpp step_rates): 2.5 s rest, 5 s spin-up, 30 s holds, 2 s ramps.
  std::vector<double> t0 = {2.5};
  for (int k = 1; k < 6; ++k) t0.push_back(t0.back() + (k == 1 ? 5.0 : 2.0) + 30.0);
  t0.push_back(t0.back() + 2.0 + 30.0);  // spin-down into the closing static
  const RoundTrip rt = round_trip("step-rates", o, mo, t0);
  CHECK(rt.ramps == 7);
  CHECK(rt.max_t0_error < 4.0);
  CHECK(rt.max_ramp_ratio <= 1.0);
  // The pieces may keep the last rows of a ramp's flat tail (a 5 s cycloid is 4e-7 of its step
  // off the level 20 ms before its end): within the holds' tolerance.
  CHECK(rt.max_gyro < kHorizontalEarth + 1e-6);
  CHECK(rt.max_accel < 1e-9);
  // Nearly every row has truth: only the rests' ends the match trims stay masked.
  CHECK(double(rt.truth_rows) > 0.99 * double(rt.labelled_rows));
}

TEST_CASE("a ramp whose profile does not match the recording is refused, naming the segment") {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710");
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  const Recording bench = sim::without_truth(sim::simulate(spec, "rate-test", 3, o));
  const nlohmann::json j = sim::scenario_protocol(spec, "rate-test", o);
  pr::MatchOptions mo;
  CHECK_NOTHROW(pr::protocol_truth(bench, pr::parse_protocol(j, "P.json"), mo));

  nlohmann::json shorter = j;  // the first reversal (-1 -> +1 rad/s) takes 10 s, not 5
  shorter["segments"][2]["ramp"]["duration_s"] = 5.0;
  CHECK_THROWS_WITH(
      pr::protocol_truth(bench, pr::parse_protocol(shorter, "P.json"), mo),
      Catch::Contains("P.json: segment 3 (rate +x at 57.2958 deg/s, 9 s): the ramp from segment 2") &&
          Catch::Contains("does not follow the profile"));

  nlohmann::json profile = j;  // only the cycloid is known
  profile["segments"][2]["ramp"]["profile"] = "linear";
  CHECK_THROWS_WITH(pr::parse_protocol(profile, "P.json"),
                    Catch::Contains("segments[2].ramp.profile") && Catch::Contains("cycloidal"));

  nlohmann::json same = j;  // a ramp between equal rates
  same["segments"][2]["rate_rad_s"] = -1.0;
  CHECK_THROWS_WITH(pr::parse_protocol(same, "P.json"), Catch::Contains("the same rate"));

  nlohmann::json axis = j;  // the spin-up from the x_up rest about +y
  for (int k = 1; k <= 5; ++k) axis["segments"][k]["axis"] = "+y";
  CHECK_THROWS_WITH(
      pr::parse_protocol(axis, "P.json"),
      Catch::Contains("segments[1].ramp") && Catch::Contains("the up axis of the static's pose"));

  nlohmann::json masked = without_ramps(j);  // no ramps: the transitions stay masked
  const pr::TruthResult r = pr::protocol_truth(bench, pr::parse_protocol(masked, "P.json"), mo);
  CHECK(r.ramps.empty());
}

TEST_CASE("a protocol that does not match is refused, naming the segment") {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710");
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  const Recording bench = sim::without_truth(sim::simulate(spec, "rate-test", 3, o));
  nlohmann::json j = without_ramps(sim::scenario_protocol(spec, "rate-test", o));
  pr::MatchOptions mo;

  nlohmann::json missing = j;  // the third hold left out: 20 steady segments for 21 found
  missing["segments"].erase(3);
  CHECK_THROWS_WITH(pr::protocol_truth(bench, pr::parse_protocol(missing, "P.json"), mo),
                    Catch::Contains("P.json: segment 4 (rate +x at 57.2958 deg/s, 9 s)") &&
                        Catch::Contains("expected the rate's sign +") &&
                        Catch::Contains("has 21 steady segments for the protocol's 20"));

  nlohmann::json pose = j;  // the first rest is x_up, not y_up
  pose["segments"][0]["pose"] = "y_up";
  CHECK_THROWS_WITH(
      pr::protocol_truth(bench, pr::parse_protocol(pose, "P.json"), mo),
      Catch::Contains("segment 1 (static y_up") && Catch::Contains("expected the pose y_up, found x_up"));

  nlohmann::json sign = j;  // the first hold is -1 rad/s
  sign["segments"][1]["rate_rad_s"] = 1.0;
  CHECK_THROWS_WITH(
      pr::protocol_truth(bench, pr::parse_protocol(sign, "P.json"), mo),
      Catch::Contains("segment 2 (rate +x at 57.2958 deg/s") && Catch::Contains("rate's sign +"));

  nlohmann::json kind = j;  // a static where the recording holds a rate
  kind["segments"][1] = {{"kind", "static"}, {"pose", "x_up"}};
  CHECK_THROWS_WITH(pr::protocol_truth(bench, pr::parse_protocol(kind, "P.json"), mo),
                    Catch::Contains("segment 2 (static x_up)") && Catch::Contains("found a rate segment") &&
                        Catch::Contains("--static-rate"));

  nlohmann::json extra = j;  // one static too many at the end
  extra["segments"].push_back({{"kind", "static"}, {"pose", "z_up"}});
  CHECK_THROWS_WITH(pr::protocol_truth(bench, pr::parse_protocol(extra, "P.json"), mo),
                    Catch::Contains("segment 22 (static z_up)") && Catch::Contains("found none"));

  nlohmann::json horizontal = j;  // rate holds about a horizontal axis are not modelled
  horizontal["segments"][1]["axis"] = nlohmann::json::array({1.0, 1.0, 0.0});
  CHECK_THROWS_WITH(pr::protocol_truth(bench, pr::parse_protocol(horizontal, "P.json"), mo),
                    Catch::Contains("expected a vertical table axis"));
}
