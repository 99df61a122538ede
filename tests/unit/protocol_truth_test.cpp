// `imucal truth` in process (protocol/protocol_truth.hpp): round trips against the simulator's
// truth (simulate with truth, strip it, rebuild it from the scenario's protocol) and refusals of
// protocols that do not match the recording, naming the segment.
// Tolerances on the rows that get truth: accel 1e-9 m/s^2 (gravity in the pose is exact); gyro on
// statics at a known heading 1e-9 rad/s; elsewhere (statics after a rate hold, rate holds) the
// horizontal Earth rate Omega cos(lat) the protocol cannot know, plus 1e-9 rad/s.
#include <catch2/catch.hpp>
#include <cmath>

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

struct RoundTrip {
  std::size_t truth_rows = 0, labelled_rows = 0, truth_on_transitions = 0, steady = 0;
  double rate_hz = 0.0;
  double max_gyro = 0.0, max_accel = 0.0, max_gyro_known_heading = 0.0;  // |protocol - simulator|
};

RoundTrip round_trip(const std::string& scenario, const sim::ScenarioOptions& o, const pr::MatchOptions& mo) {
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
  for (std::size_t i = 0; i < out.rows(); ++i) {
    rt.labelled_rows += label[i].empty() ? 0 : 1;
    if (!std::isfinite(out.col(kTruthColumns[0])[i])) continue;
    ++rt.truth_rows;
    rt.truth_on_transitions += label[i].empty() ? 1 : 0;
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

const double kHorizontalEarth = kEarthRateRadPerS * std::cos(48.08 * kDegToRad);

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
    CHECK(rt.truth_rows <= rt.labelled_rows);
    CHECK(double(rt.labelled_rows - rt.truth_rows) <= c.max_lost_s * rt.rate_hz * double(rt.steady));
    CHECK(rt.max_accel < 1e-9);
    CHECK(rt.max_gyro_known_heading < 1e-9);
    CHECK(rt.max_gyro < kHorizontalEarth + 1e-9);
  }
}

TEST_CASE("a protocol that does not match is refused, naming the segment") {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710");
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  const Recording bench = sim::without_truth(sim::simulate(spec, "rate-test", 3, o));
  nlohmann::json j = sim::scenario_protocol(spec, "rate-test", o);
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
