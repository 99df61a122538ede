// Static-pose detection (calib/static_detector.hpp): poses with their times and gravity
// directions, the noise floor from the initial static period, the geometry condition and the
// orientations it asks for.
#include <catch2/catch.hpp>

#include <cmath>

#include "calib/static_detector.hpp"
#include "io/errors.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

TEST_CASE("static detector finds every simulated pose with its time span", "[static_detector]") {
  sim::MultiPositionScenario sc;
  sc.poses = 12;
  const Recording rec = sim::simulate_multi_position(sim::xsens_mti_g710(), 5, sc);
  StaticDetectOptions o;
  o.init_static_s = 20.0;
  const StaticNoise n = static_noise(rec, o);
  CHECK(n.init_end == 4001);  // 200 Hz, t <= 20 s
  CHECK(n.window == 201);
  const auto poses = detect_static_poses(rec, n, 5.0, o);
  REQUIRE(poses.size() == 13);
  CHECK(poses[0].t_start == 0.0);
  CHECK(poses[0].t_end == Approx(sc.init_static_s).margin(0.6));
  for (std::size_t i = 1; i < poses.size(); ++i) {
    // Pose i is held from 30 + i * 2.5 + (i - 1) * 4 s for 4 s; the centred 1 s window trims ~0.5 s at each
    // end.
    const double start = sc.init_static_s + double(i) * sc.turn_s + double(i - 1) * sc.hold_s;
    CHECK(poses[i].t_start == Approx(start).margin(0.7));
    CHECK(poses[i].t_end == Approx(start + sc.hold_s).margin(0.7));
    CHECK(poses[i].accel_mean.norm() == Approx(9.81).epsilon(0.02));
  }
}

TEST_CASE("static detector needs the initial static time", "[static_detector]") {
  const Recording rec = sim::simulate_multi_position(sim::xsens_mti_g710(), 5, {});
  StaticDetectOptions o;
  CHECK_THROWS_WITH(static_noise(rec, o), Catch::Contains("--init-static"));
  o.init_static_s = 1e6;
  CHECK_THROWS_WITH(static_noise(rec, o), Catch::Contains("some motion after it"));
}

TEST_CASE("pose geometry: condition and the orientations to add", "[static_detector]") {
  std::vector<Eigen::Vector3d> six;
  for (int a = 0; a < 3; ++a)
    for (int s : {1, -1}) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u(a) = s;
      six.push_back(u);
    }
  CHECK(std::isinf(pose_geometry_condition(six)));  // fewer than 9 poses
  // Twelve poses, none with -Y up (all y >= 0): the fit leans on the tilted ones.
  std::vector<Eigen::Vector3d> half;
  for (int i = 0; i < 12; ++i) {
    const double az = 2 * M_PI * i / 12.0, el = (i % 3) * 0.5;
    half.push_back(Eigen::Vector3d(std::cos(az) * std::cos(el), std::abs(std::sin(el)) + 0.05,
                                   std::sin(az) * std::cos(el))
                       .normalized());
  }
  const double c = pose_geometry_condition(half);
  CHECK(std::isfinite(c));
  const auto s = suggest_orientations(half, c / 2);
  REQUIRE_FALSE(s.empty());
  CHECK_THAT(s.front(), Catch::Contains("-Y up"));
  CHECK(orientation_advice(s).rfind("add a pose with -Y up", 0) == 0);
  // The six cardinal poses leave the cross terms unobservable: the advice asks for tilted poses.
  const auto t = suggest_orientations(six, 200.0);
  REQUIRE_FALSE(t.empty());
  CHECK_THAT(orientation_advice(t), Catch::Contains("tilted"));
}
