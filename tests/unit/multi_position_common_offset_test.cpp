// The multi-position gyro's common slow offset term (multi_position_gyro.hpp) on a case whose
// answer is known: with a prior too weak to matter, an offset of variance c common to every motion
// moves b_g one to one, so b_g's variance gains exactly c; and the response the term assumes holds:
// every motion sample shifted by d moves the fitted b_g by d. (No Monte Carlo: one simulated session.)
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "calib/multi_position.hpp"
#include "calib/multi_position_gyro.hpp"
#include "calib/multi_position_motions.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;
using calib::Motion;

TEST_CASE("multi-position gyro: a common slow offset moves b_g one to one", "[sigma][multi_position]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::MultiPositionScenario sc;
  sc.poses = 14;
  const Recording rec = sim::simulate_multi_position(spec, 3, sc);
  calib::MultiPositionOptions opt;
  opt.gravity = spec.gravity();
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  const auto mp = calib::calibrate_multi_position(rec, opt);
  calib::StaticPose init = mp.poses.front();
  init.gyro_var *= 1e10;  // a prior too weak to matter
  const std::vector<Motion> motions = calib::motions_between_poses(rec, mp.poses);
  const Eigen::Vector3d c(4e-10, 9e-10, 1.6e-9);  // (rad/s)^2
  const auto with = calib::fit_gyro("synthetic", init, motions, c, c);
  const auto without = calib::fit_gyro("synthetic", init, motions, Eigen::Vector3d::Zero());
  CHECK(with.common_offset_added);
  for (int i = 0; i < 3; ++i) {
    const double gain =
        std::pow(with.estimate.bias_sigma(i), 2) - std::pow(without.estimate.bias_sigma(i), 2);
    INFO("axis " << i << ": gain " << gain << " for c " << c(i));
    CHECK(gain == Approx(c(i)).epsilon(0.02));
  }
  // The response the term assumes: every motion sample shifted by d moves b_g by d.
  const Eigen::Vector3d d(2e-4, -1e-4, 3e-4);
  std::vector<Motion> shifted = motions;
  for (auto& m : shifted)
    for (auto& y : m.y) y += d;
  const auto moved = calib::fit_gyro("synthetic", init, shifted, Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) {
    CHECK(moved.estimate.bias(i) - without.estimate.bias(i) == Approx(d(i)).epsilon(0.02));
  }
}
