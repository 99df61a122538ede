// The multi-position gyro fit's motions and residual covariance (multi_position_motions.hpp,
// multi_position_direction_noise.hpp, multi_position_gyro.hpp), on simulated MPU-6050 sessions:
// 1. The motions take the turns' leaked ends: never into the initial rest, never into a pose's
//    quiet middle half, and the direction residual falls by far against edge-to-edge motions.
// 2. D_p = d u_p / d z (the accel noise in the gravity directions, through the accel fit) equals
//    central differences of the refitted directions.
// 3. The sandwich reduces to H^-1 when nothing is correlated (no direction noise, no flicker).
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "calib/multi_position.hpp"
#include "calib/multi_position_accel.hpp"
#include "calib/multi_position_direction_noise.hpp"
#include "calib/multi_position_gyro.hpp"
#include "calib/multi_position_motions.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

// After the project headers: Ceres brings glog, whose CHECK would otherwise replace Catch's.
#include <catch2/catch.hpp>

using namespace imucal::host;
using calib::Motion;

namespace {

struct Session {
  Recording rec;
  calib::MultiPositionResult mp;
  double gravity = 0.0;
};

Session session(std::uint64_t seed) {
  Session s;
  const sim::ImuSpec spec = sim::mpu6050_class();
  sim::MultiPositionScenario sc;
  s.rec = sim::simulate_multi_position(spec, seed, sc);
  calib::MultiPositionOptions opt;
  s.gravity = opt.gravity = spec.gravity();
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  s.mp = calib::calibrate_multi_position(s.rec, opt);
  return s;
}

// The motions as they were before the leaked ends: last sample of pose p to the first of p + 1.
std::vector<Motion> edge_to_edge(const Recording& rec, const std::vector<calib::StaticPose>& poses) {
  const auto& t = rec.col("t");
  std::vector<Motion> out;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    Motion m;
    for (std::size_t k = poses[i].end - 1; k <= poses[i + 1].begin; ++k) {
      m.y.emplace_back(rec.col("gx")[k], rec.col("gy")[k], rec.col("gz")[k]);
      if (k < poses[i + 1].begin) m.dt.push_back(t[k + 1] - t[k]);
    }
    m.u_start = poses[i].gravity_dir;
    m.u_end = poses[i + 1].gravity_dir;
    out.push_back(m);
  }
  return out;
}

}  // namespace

TEST_CASE("multi-position motions take the turns' leaked ends, not the rest or a pose's middle",
          "[multi_position][sigma]") {
  const Session s = session(5);
  const auto& poses = s.mp.poses;
  const auto& t = s.rec.col("t");
  const std::vector<Motion> motions = calib::motions_between_poses(s.rec, poses);
  REQUIRE(motions.size() + 1 == poses.size());
  CHECK(motions.front().t_start == t[poses.front().end - 1]);  // not into the initial rest
  int extended = 0;
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const calib::StaticPose& a = poses[i];
    const calib::StaticPose& b = poses[i + 1];
    const std::size_t na = a.end - a.begin, nb = b.end - b.begin;
    CHECK(motions[i].t_start >= t[a.end - na / 4]);  // outside the quiet middle half
    CHECK(motions[i].t_start <= t[a.end - 1]);
    CHECK(motions[i].t_end <= t[b.begin + nb / 4 - 1]);
    CHECK(motions[i].t_end >= t[b.begin]);
    extended += motions[i].t_start < t[a.end - 1];
    extended += motions[i].t_end > t[b.begin];
  }
  INFO(extended << " of " << 2 * motions.size() - 1 << " motion ends extended");
  CHECK(extended >= int(motions.size()));  // the simulated turns leak into most poses
  // The residual of the fitted gyro: the leak was most of it.
  const auto leaked = calib::fit_gyro("sim", poses.front(), edge_to_edge(s.rec, poses));
  const auto taken = calib::fit_gyro("sim", poses.front(), motions);
  std::printf("direction residual rms: edge to edge %.3g rad, with the leaked ends %.3g rad\n",
              leaked.residual_rms, taken.residual_rms);
  CHECK(taken.residual_rms < leaked.residual_rms / 3.0);
}

TEST_CASE("the gravity directions' sensitivity to the accel pose means matches central differences",
          "[multi_position][sigma]") {
  const Session s = session(7);
  const std::vector<calib::StaticPose>& poses = s.mp.poses;
  calib::AccelFit fit;
  REQUIRE(calib::fit_accel(poses, s.gravity, fit));
  const std::vector<Eigen::MatrixXd> d = calib::direction_sensitivity(poses, fit);
  REQUIRE(d.size() == poses.size());
  // Central differences at +-0.01 sigma of a few pose-mean components, each a full refit.
  const double step = 0.01;
  double worst = 0.0, scale = 0.0;
  for (std::size_t j : {std::size_t(0), std::size_t(3), poses.size() - 1}) {
    for (int k = 0; k < 3; ++k) {
      const double sd = std::sqrt(poses[j].accel_var(k) / double(poses[j].samples()));
      std::vector<Eigen::Vector3d> dirs[2];
      for (int side = 0; side < 2; ++side) {
        std::vector<calib::StaticPose> moved = poses;
        moved[j].accel_mean(k) += (side == 0 ? step : -step) * sd;
        calib::AccelFit f;
        REQUIRE(calib::fit_accel(moved, s.gravity, f));
        dirs[side] = calib::gravity_dirs(moved, f);
      }
      for (std::size_t p = 0; p < poses.size(); ++p) {
        const Eigen::Vector3d fd = (dirs[0][p] - dirs[1][p]) / (2.0 * step);
        const Eigen::Vector3d an = d[p].col(Eigen::Index(3 * j) + k);
        worst = std::max(worst, (fd - an).cwiseAbs().maxCoeff());
        scale = std::max(scale, an.cwiseAbs().maxCoeff());
      }
    }
  }
  INFO("worst difference " << worst << " against a largest entry of " << scale);
  CHECK(scale > 0.0);
  CHECK(worst < 2e-3 * scale);
}

TEST_CASE("the gyro sandwich is H^-1 when no residuals are correlated", "[multi_position][sigma]") {
  const Session s = session(9);
  const auto& poses = s.mp.poses;
  const std::vector<Motion> motions = calib::motions_between_poses(s.rec, poses);
  const std::vector<Eigen::MatrixXd> no_noise(poses.size(),
                                              Eigen::MatrixXd::Zero(3, Eigen::Index(3 * poses.size())));
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto h = calib::fit_gyro("sim", poses.front(), motions);
  const auto sandwich = calib::fit_gyro("sim", poses.front(), motions, zero, zero, no_noise);
  CHECK_FALSE(h.correlated_residuals);
  CHECK(sandwich.correlated_residuals);
  CHECK(sandwich.white_share == Approx(1.0));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      CHECK(sandwich.estimate.matrix_sigma(i, j) == Approx(h.estimate.matrix_sigma(i, j)).epsilon(1e-6));
  // The session's own fit carries the correlations, and they leave the white part a share below 1.
  CHECK(s.mp.gyro_white_share < 1.0);
  CHECK(s.mp.gyro_white_share >= 0.0);
}
