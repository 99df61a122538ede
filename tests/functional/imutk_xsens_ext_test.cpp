// imu_tk's Xsens MTi sample data (../shared/data/ext/imutk-xsens, PROVENANCE.md): raw 16-bit counts,
// 50 s static then ~37 hand-placed poses. The multi-position fit (calib/multi_position.hpp) must
// find the poses and land within 0.3 % of the datasheet sensitivities quoted there:
// accel diag(415, 413, 415) counts per m/s^2, gyro diag(4778, 4758, 4766) counts per rad/s.
// Its result is also held to 1e-9 (relative) of the golden values below (kBefore), and
// the scan (multi_position_gyro_start.hpp) to the candidate of the full scan.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/multi_position.hpp"
#include "calib/multi_position_gyro_start.hpp"
#include "calib/multi_position_motions.hpp"
#include "cli_run.hpp"
#include "io/readers/read_recording.hpp"
#include "model/calibration.hpp"

// multi_position_motions.hpp brings ceres/rotation.h and with it glog's CHECK (abort, not counted):
// Catch's CHECK instead.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;

namespace {
const std::string kDir = std::string(IMUCAL_EXT_DATA) + "/imutk-xsens/";

// The fit on this data (`imucal calibrate` above, the JSON's shortest round-trip digits): a change
// of the method has to change these on purpose. The fast start-value scan gives the full scan's
// result byte for byte (commit d945f6a's, checked with cmp); the gyro values moved once, on purpose,
// with the direction residual's degrees of freedom SSR/(2N - 12) (was SSR/(3N - 9)): gyro 1-sigma
// about 1.3x, the estimates by the prior's new weight; and again with the bias prior's flicker over
// the session (calib/session_flicker.hpp: sigma_0^2 = var/n + c F_s, the prior's weight): gyro M
// moved by <= 0.054 counts per rad/s (<= 0.01 of its 1-sigma), b by <= 0.054 counts; and again with
// the prior paying for the scatter of its flicker level c (session_flicker.hpp: + F_s^2 var(c) /
// (W + (c + sigma_c) F_s); here c is 0 on x, sigma_c 0.43 counts^2): the prior's sigma 0.37-1.5 ->
// 1.06-1.86 counts, b's 1-sigma 1.1-2.5x, b moved by <= 1.34 counts (1.5 of its new 1-sigma), M by
// <= 0.66 counts per rad/s (<= 0.11 of its 1-sigma, which grew <= 0.7 %), the direction residual
// rms 0.00512 -> 0.00494 rad; and again with the motions taking the turns' leaked ends and C_g's
// covariance the sandwich with the correlated residuals (multi_position_motions.hpp,
// multi_position_gyro.hpp): M moved by <= 0.50 counts per rad/s (<= 0.08 of its 1-sigma; the
// diagonal <= 0.07), b by <= 0.08 counts, M's 1-sigma grew <= 2.2 % (white_share 0.984: the accel
// noise in the directions is 1.6 % of this hand-held recording's residual variance), the direction
// residual rms 0.00494 -> 0.00497 rad. M row-major (counts per m/s^2, per rad/s), b counts, 1-sigma
// the same units.
struct Golden {
  double accel_m[9], accel_b[3], accel_m_sigma[9], accel_b_sigma[3];
  double gyro_m[9], gyro_b[3], gyro_m_sigma[9], gyro_b_sigma[3];
  double accel_rms, gyro_rms;  // m/s^2, rad
};
const Golden kBefore = {
    {414.4243716314539, 1.401919609641317, 3.828047368290844, -0.0, 412.03009282619445, 8.803163419916624,
     0.0, -0.0, 414.6200043594143},
    {33123.83448891024, 33275.14323785965, 32364.50567346135},
    {0.02606448769542089, 0.050693823131161934, 0.19117483487801862, 0.0, 0.013824142675254794,
     0.048777320827829936, 0.0, 0.0, 0.015796972165096984},
    {0.24274644863284836, 0.22111021449119742, 0.1484953968348459},
    {4778.6590038386275, -28.00716095991296, -6.1396851918940705, -44.4556601672018, 4765.176127031815,
     256.1576441373719, -121.15459730465106, 11.901102777627436, 4773.740447777198},
    {32775.57943235645, 32459.53024549074, 32512.039705526324},
    {3.943911358644388, 5.803719555518949, 6.967798908109126, 6.01736395623687, 3.895301673096764,
     8.289680152183275, 6.5064411390057915, 6.124573772646649, 5.5905660391766325},
    {0.8967063530735012, 1.425579194390053, 1.0256164632324476},
    0.0009780072099460075,
    0.004968543695533153};

// |a - b| <= 1e-9 max(|a|, |b|), or both 0.
bool same_to_1e9(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

Recording xsens() {
  readers::ReadOptions ro;
  ro.acc_path = kDir + "xsens_acc.mat";
  ro.gyro_path = kDir + "xsens_gyro.mat";
  return readers::read_recording("imutk", "", ro);
}

calib::MultiPositionOptions xsens_options() {
  calib::MultiPositionOptions opt;
  opt.gravity = 9.81744;
  opt.detect.init_static_s = 50.0;
  return opt;
}
}  // namespace

TEST_CASE("imutk-xsens: multi-position sensitivities within 0.3 % of the datasheet",
          "[ext][multi_position]") {
  readers::ReadOptions ro;
  ro.acc_path = kDir + "xsens_acc.mat";
  ro.gyro_path = kDir + "xsens_gyro.mat";
  const Recording rec = readers::read_recording("imutk", "", ro);
  REQUIRE(rec.rows() == 51175);
  CHECK(rec.metadata.at("accel_units") == "counts");
  calib::MultiPositionOptions opt;
  opt.gravity = 9.81744;
  opt.detect.init_static_s = 50.0;
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, opt);
  const double acc_ref[3] = {415, 413, 415}, gyr_ref[3] = {4778, 4758, 4766};
  std::printf("imutk-xsens: %zu poses (k = %g), accel rms %.4g m/s2, gyro rms %.4g rad\n", r.poses.size(),
              r.multiplier, r.accel_residual_rms, r.gyro_residual_rms);
  for (const auto& t : r.search)
    std::printf("  k %g poses %zu cond %g rms %g dof %g\n", t.multiplier, t.poses, t.condition,
                t.residual_rms, t.residual_dof_rms);
  for (int i = 0; i < 3; ++i) {
    std::printf("  axis %d: accel M %.3f (+-%.3f) b %.2f | gyro M %.2f (+-%.2f) b %.2f\n", i,
                r.accel.matrix(i, i), r.accel.matrix_sigma(i, i), r.accel.bias(i), r.gyro.matrix(i, i),
                r.gyro.matrix_sigma(i, i), r.gyro.bias(i));
    CHECK(std::abs(r.accel.matrix(i, i) / acc_ref[i] - 1) < 0.003);
    CHECK(std::abs(r.gyro.matrix(i, i) / gyr_ref[i] - 1) < 0.003);
  }
  CHECK(r.poses.size() >= 30);
  CHECK(r.accel_residual_rms < 0.05);
}

TEST_CASE("imutk-xsens: the documented imucal calibrate command", "[ext][cli][multi_position]") {
  cli::TempDir d;
  const cli::Result r = cli::run("calibrate --method multi-position --format imutk --acc '" + kDir +
                                     "xsens_acc.mat' --gyro '" + kDir +
                                     "xsens_gyro.mat' --gravity 9.81744 "
                                     "--init-static 50 -o '" +
                                     d / "cal.json" + "'",
                                 d);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("40 static poses") && Catch::Contains("gravity residual rms") &&
                        Catch::Contains("m/s2"));
  const Calibration cal = read_calibration(d / "cal.json");
  CHECK(cal.accel.units == "counts");
  CHECK(std::abs(cal.accel.matrix(1, 1) / 413.0 - 1) < 0.003);
  CHECK(std::abs(cal.gyro.matrix(2, 2) / 4766.0 - 1) < 0.003);
  CHECK(cal.quality["poses"].size() == 40);
  CHECK(cal.quality["accel"]["residual_rms_units"] == "m/s2");
  CHECK(cal.quality["gyro"]["sigma"]["matrix"][0][0].get<double>() > 0);
}

TEST_CASE("imutk-xsens: the multi-position fit unchanged to 1e-9 (M, b, their 1-sigma, residuals)",
          "[ext][multi_position]") {
  const calib::MultiPositionResult r = calib::calibrate_multi_position(xsens(), xsens_options());
  REQUIRE(r.poses.size() == 40);
  for (int k = 0; k < 9; ++k) {
    const int i = k / 3, j = k % 3;
    INFO("M(" << i << ", " << j << ")");
    CHECK(same_to_1e9(r.accel.matrix(i, j), kBefore.accel_m[k]));
    CHECK(same_to_1e9(r.accel.matrix_sigma(i, j), kBefore.accel_m_sigma[k]));
    CHECK(same_to_1e9(r.gyro.matrix(i, j), kBefore.gyro_m[k]));
    CHECK(same_to_1e9(r.gyro.matrix_sigma(i, j), kBefore.gyro_m_sigma[k]));
  }
  for (int i = 0; i < 3; ++i) {
    INFO("b(" << i << ")");
    CHECK(same_to_1e9(r.accel.bias(i), kBefore.accel_b[i]));
    CHECK(same_to_1e9(r.accel.bias_sigma(i), kBefore.accel_b_sigma[i]));
    CHECK(same_to_1e9(r.gyro.bias(i), kBefore.gyro_b[i]));
    CHECK(same_to_1e9(r.gyro.bias_sigma(i), kBefore.gyro_b_sigma[i]));
  }
  CHECK(same_to_1e9(r.accel_residual_rms, kBefore.accel_rms));
  CHECK(same_to_1e9(r.gyro_residual_rms, kBefore.gyro_rms));
}

TEST_CASE("imutk-xsens: the gyro start scan picks the full scan's candidate", "[ext][multi_position]") {
  const Recording rec = xsens();
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, xsens_options());
  const std::vector<calib::Motion> motions = calib::motions_between_poses(rec, r.poses);
  const Eigen::Vector3d b0 = r.poses.front().gyro_mean;
  // The full scan: every candidate's motion_cost, the least, the first on a tie.
  Eigen::Matrix3d full = Eigen::Matrix3d::Identity();
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Matrix3d& c : calib::gyro_start_candidates()) {
    const double cost = calib::motion_cost(motions, c, b0);
    if (cost < best) {
      best = cost;
      full = c;
    }
  }
  CHECK(calib::gyro_scale_and_sign_start(motions, b0) == full);
  CHECK(full(0, 0) > 0);  // 10^-3.7 rad/s per count, all signs +
  CHECK(std::abs(std::log10(full(0, 0)) + 3.7) < 1e-9);
}
