// The multi-position gyro bias 1-sigma's flicker level c comes from the initial rest's own blocks
// (calib/session_flicker.hpp), a few degrees of freedom at a short rest (calib/multi_position.hpp,
// kMinRestForBiasSigmaS: ~4.5 at 30 s, ~9 at 120 s on the simulated mpu6050 class; the 1-sigma is
// widened for c's scatter). A rest shorter than 100 s is not silent: the result carries the
// warning with the degrees of freedom, CAL.json's notes have it, and a 120 s rest has none. Nor is
// a session with too few motions for the gyro fit's 12 parameters (kMinGyroResidualDof).
#include <string>

#include "calib/multi_position.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

namespace {

calib::MultiPositionResult session(double rest_s, int poses = 14) {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  sim::MultiPositionScenario sc;
  sc.init_static_s = rest_s;
  sc.poses = poses;
  const Recording rec = sim::simulate_multi_position(spec, 5, sc);
  calib::MultiPositionOptions opt;
  opt.gravity = spec.gravity();
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  return calib::calibrate_multi_position(rec, opt);
}

bool notes_have(const calib::MultiPositionResult& r, const std::string& text) {
  for (const auto& n : r.calibration.quality.at("notes"))
    if (n.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("multi-position warns when the initial rest is too short for the gyro bias sigma",
          "[sigma][coverage][multi_position]") {
  const auto short_rest = session(30.0);
  INFO(short_rest.rest_warning);
  REQUIRE_FALSE(short_rest.rest_warning.empty());
  REQUIRE(short_rest.rest_warning.find("hold the sensor still for >= 100 s before the first turn") !=
          std::string::npos);
  REQUIRE(short_rest.rest_warning.find("degrees of freedom") != std::string::npos);
  REQUIRE(notes_have(short_rest, "initial rest"));
  const auto long_rest = session(120.0);
  REQUIRE(long_rest.rest_warning.empty());
  REQUIRE_FALSE(notes_have(long_rest, "initial rest"));
}

TEST_CASE("multi-position warns when too few motions leave the gyro fit few degrees of freedom",
          "[sigma][multi_position]") {
  const auto few = session(120.0, 9);
  INFO(few.dof_warning);
  REQUIRE_FALSE(few.dof_warning.empty());
  CHECK(few.dof_warning.find("degrees of freedom in the gyro fit's direction residual") != std::string::npos);
  CHECK(few.dof_warning.find("record 12 or more poses") != std::string::npos);
  CHECK(notes_have(few, "motions leave"));
  const auto enough = session(120.0, 14);
  CHECK(enough.dof_warning.empty());
  CHECK_FALSE(notes_have(enough, "motions leave"));
}
