// The truth-less checks of `imucal evaluate` (eval/truthless_checks.hpp) on simulated recordings:
// a perfect sensor (the truth copied into gx..az) gives |a| = g, |w| = Earth rate, the commanded
// rates and the known angles; a 1 % gyro scale error shows up as 1 % on the holds and 0.1 deg
// on 10 deg heading steps; without a protocol only the statics are checked, and says so.
#include <catch2/catch.hpp>
#include <cmath>

#include "eval/truthless_checks.hpp"
#include "io/channels.hpp"
#include "sim/imu_spec.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;
namespace pr = imucal::host::protocol;

namespace {

// The simulator's truth as the sensor's samples (scaled gyro), truth columns dropped.
Recording perfect(const std::string& scenario, const sim::ScenarioOptions& o, double gyro_scale,
                  pr::Protocol* protocol) {
  const sim::ImuSpec spec = sim::imu_preset("xsens-mti-g-710");
  Recording rec = sim::simulate(spec, scenario, 2, o);
  for (int c = 0; c < 6; ++c) {
    rec.col(kSensorColumns[c]) = rec.col(kTruthColumns[c]);
    if (c < 3)
      for (double& v : rec.col(kSensorColumns[c])) v *= gyro_scale;
  }
  if (protocol)
    *protocol = pr::parse_protocol(sim::scenario_protocol(spec, scenario, o), "sim.protocol.json");
  return sim::without_truth(rec);
}

const eval::TruthlessCheck& find(const eval::TruthlessReport& r, const std::string& name) {
  for (const auto& c : r.rows.at(0).checks)
    if (c.name == name) return c;
  FAIL("no check " << name);
  throw 0;
}

}  // namespace

TEST_CASE("truth-less checks on a perfect sensor: |a| = g, |w| = Earth rate, rates, angles") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  pr::Protocol p;
  const Recording rate = perfect("rate-test", o, 1.0, &p);
  const eval::TruthlessReport r = eval::truthless_checks(rate, {}, &p, pr::MatchOptions{});
  CHECK(find(r, "static |a| = g").segments == 6);
  CHECK(find(r, "static |a| = g").max_abs < 1e-6);           // ug
  CHECK(find(r, "static |w| = Earth rate").max_abs < 1e-6);  // deg/h
  CHECK(find(r, "rate hold = commanded").segments == 15);
  // The horizontal Earth rate (10 deg/h) turns with the table: its mean over a hold is small.
  CHECK(find(r, "rate hold = commanded").max_abs < 10.0 / 3600.0);  // deg/s
  CHECK(r.not_possible.size() == 1);

  pr::Protocol ph;
  o.duration_scale = 0.05;
  const Recording steps = perfect("heading-steps", o, 1.0, &ph);
  const eval::TruthlessReport rh = eval::truthless_checks(steps, {}, &ph, pr::MatchOptions{});
  CHECK(find(rh, "rotation = known angle").segments == 36);
  CHECK(find(rh, "rotation = known angle").max_abs < 1e-3);  // deg
}

TEST_CASE("truth-less checks see a 1 % gyro scale error") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  pr::Protocol p;
  const eval::TruthlessReport r =
      eval::truthless_checks(perfect("rate-test", o, 1.01, &p), {}, &p, pr::MatchOptions{});
  CHECK(find(r, "rate hold = commanded").max_rel_pct == Approx(1.0).margin(0.01));
  pr::Protocol ph;
  o.duration_scale = 0.05;
  const eval::TruthlessReport rh =
      eval::truthless_checks(perfect("heading-steps", o, 1.01, &ph), {}, &ph, pr::MatchOptions{});
  CHECK(find(rh, "rotation = known angle").max_abs == Approx(0.1).margin(0.002));
}

TEST_CASE("without a protocol only the statics are checked") {
  sim::ScenarioOptions o;
  o.duration_scale = 0.1;
  const eval::TruthlessReport r =
      eval::truthless_checks(perfect("six-position", o, 1.0, nullptr), {}, nullptr, pr::MatchOptions{});
  CHECK(find(r, "static |a| = g").segments == 6);
  CHECK(find(r, "static |a| = g").max_abs < 1e-6);
  REQUIRE(r.not_possible.size() == 2);
  CHECK_THAT(r.not_possible[0], Catch::Contains("needs --protocol"));
  CHECK_THAT(eval::truthless_table(r), Catch::Contains("ug") && Catch::Contains("deg/h"));
}
