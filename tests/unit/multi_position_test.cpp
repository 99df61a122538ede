// Multi-position calibration (calib/multi_position.hpp) round trip on simulated hand-held data
// (sim/multi_position_scenario.hpp) with the Xsens MTi-G-710 spec's errors and noise: scale to
// 100 ppm and misalignment to 0.2 mrad (its ARW, 1 deg/sqrt(h), limits the gyro: hence 50 poses and a
// full extra turn in each motion; with 40 plain quarter-to-half turns the gyro scale scatters ~150 ppm). The
// fit's accel frame is fixed by an upper-triangular M_a^-1, so the truth is compared in that frame:
// M_a,true^-1 = Q U (QR), ours ~ U^-1, M_g ~ M_g,true Q.
#include <Eigen/Dense>

#include "calib/multi_position.hpp"
#include "io/errors.hpp"
#include "sim/gaussian_rng.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

namespace {

struct Errors {
  double scale_ppm = 0, misalign_mrad = 0;
};

// E = ref^-1 fit - I: diagonal = scale error, off-diagonal = misalignment (rad).
Errors compare(const Eigen::Matrix3d& ref, const Eigen::Matrix3d& fit) {
  const Eigen::Matrix3d e = ref.inverse() * fit - Eigen::Matrix3d::Identity();
  Errors r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j)
        r.scale_ppm = std::max(r.scale_ppm, std::abs(e(i, i)) * 1e6);
      else
        r.misalign_mrad = std::max(r.misalign_mrad, std::abs(e(i, j)) * 1e3);
    }
  return r;
}

// QR with a positive diagonal of U.
void qr_positive(const Eigen::Matrix3d& c, Eigen::Matrix3d& q, Eigen::Matrix3d& u) {
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(c);
  q = qr.householderQ();
  u = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i) {
    if (u(i, i) < 0) {
      u.row(i) *= -1;
      q.col(i) *= -1;
    }
  }
}

}  // namespace

TEST_CASE("multi-position round trip recovers scale to 100 ppm and misalignment to 0.2 mrad",
          "[multi_position]") {
  sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::MultiPositionScenario sc;  // 50 s static, 50 poses, 2.5 s turns of one extra full turn each
  sc.init_static_s = 50.0;
  sc.poses = 50;
  sc.turn_s = 2.5;
  sc.extra_turns = 1;
  const Recording rec = sim::simulate_multi_position(spec, 42, sc);
  calib::MultiPositionOptions opt;
  opt.gravity = spec.gravity();
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, opt);

  CHECK(r.poses.size() == std::size_t(sc.poses + 1));
  Eigen::Matrix3d q, u;
  qr_positive(spec.accel.matrix().inverse(), q, u);
  const Errors ea = compare(u.inverse(), r.accel.matrix);
  const Errors eg = compare(spec.gyro.matrix() * q, r.gyro.matrix);
  INFO("accel scale " << ea.scale_ppm << " ppm, misalignment " << ea.misalign_mrad << " mrad");
  INFO("gyro scale " << eg.scale_ppm << " ppm, misalignment " << eg.misalign_mrad << " mrad");
  INFO("accel residual " << r.accel_residual_rms << " m/s2, gyro residual " << r.gyro_residual_rms << " rad");
  INFO("accel bias " << r.accel.bias.transpose() << " truth " << spec.accel.bias.transpose());
  INFO("gyro bias " << r.gyro.bias.transpose() << " truth " << spec.gyro.bias.transpose());
  INFO("sigma gyro M " << r.gyro.matrix_sigma << " accel " << r.accel.matrix_sigma);
  CHECK(ea.scale_ppm < 100);
  CHECK(ea.misalign_mrad < 0.2);
  CHECK(eg.scale_ppm < 100);
  CHECK(eg.misalign_mrad < 0.2);
  CHECK((r.accel.bias - spec.accel.bias).norm() < 2e-3);
  CHECK((r.gyro.bias - spec.gyro.bias).norm() < 2e-4);  // rad/s; the flicker bias wanders ~5e-5
  // The reported sigmas are finite and non-zero where estimated.
  CHECK(r.accel.matrix_sigma(0, 0) > 0);
  CHECK(r.gyro.matrix_sigma.allFinite());
  CHECK(r.calibration.quality["accel"]["residual_rms_units"] == "m/s2");
}

TEST_CASE("multi-position names the orientations to add instead of returning NaN", "[multi_position]") {
  sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::MultiPositionScenario sc;
  sc.poses = 6;  // the six cardinal poses only: the cross terms of the accel are unobservable
  const Recording rec = sim::simulate_multi_position(spec, 1, sc);
  calib::MultiPositionOptions opt;
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  try {
    calib::calibrate_multi_position(rec, opt);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK_THAT(m, Catch::Contains("add a pose with"));
    CHECK_THAT(m, Catch::Contains("simulate:multi-position"));
  }
}

TEST_CASE("multi-position requires the initial static time", "[multi_position]") {
  const Recording rec = sim::simulate_multi_position(sim::xsens_mti_g710(), 3, {});
  calib::MultiPositionOptions opt;
  CHECK_THROWS_WITH(calib::calibrate_multi_position(rec, opt), Catch::Contains("--init-static"));
}

TEST_CASE("a seed gives the same simulated poses whatever the compiler", "[multi_position][sim]") {
  // The first random pose (index 6, after the six cardinal ones) is the up-vector (x, y, z) / |.| of
  // three normal draws of stream 7 taken in the order z, y, x after the six cardinal poses' yaws.
  // They were once the arguments of one call, whose order of evaluation C++ leaves open: gcc drew
  // z first, clang x first, so one seed simulated two different sessions (and multi_position's
  // round trip above checked another realisation in the clang build).
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::MultiPositionScenario sc;
  sc.poses = 6;
  sc.noise = false;
  const Recording rec = sim::simulate_multi_position(spec, 42, sc);
  sim::GaussianRng rng(42, 7);
  for (int i = 0; i < 6; ++i) rng.uniform_open();  // the yaws of poses 0..5
  const double z = rng.normal();
  const double y = rng.normal();
  const double x = rng.normal();
  const Eigen::Vector3d up = Eigen::Vector3d(x, y, z).normalized();
  const long n0 = std::lround(sc.init_static_s * spec.rate_hz);
  const long turn = std::lround(sc.turn_s * spec.rate_hz), hold = std::lround(sc.hold_s * spec.rate_hz);
  const auto k = static_cast<std::size_t>(n0 + 6 * (turn + hold) - 1);  // last sample of pose 6's hold
  REQUIRE(rec.numeric.at("true_az").size() > k);
  // At rest the true specific force is g times the body up-vector (m/s^2).
  const Eigen::Vector3d f(rec.numeric.at("true_ax")[k], rec.numeric.at("true_ay")[k],
                          rec.numeric.at("true_az")[k]);
  INFO("true f " << f.transpose() << " m/s2, expected " << (spec.gravity() * up).transpose());
  CHECK((f - spec.gravity() * up).norm() < 1e-9);
}
