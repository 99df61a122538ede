// The gyro fit's written-out Jacobian (calib/multi_position_direction_jacobian.hpp) against the
// automatic differentiation it replaced (ceres::Jet through gravity_direction_residual, the same
// derivative: ~1e-15 of the largest entry, required < 1e-13) and against central finite differences
// (~1e-8 of it, the step's truncation and rounding; required < 1e-6), and its residual against
// gravity_direction_residual<double> bit for bit. Motions: random axes and rates (0.05-12 rad/s,
// so steps of 1e-4..0.12 rad straddle the 0.1 rad series switch), a still stretch (bias only) and
// one zero-rate step, jittered dt at 100 Hz; raw counts (C_g ~ 2e-4 rad/s per count, b ~ 3e4) and
// SI (C_g ~ I, b ~ 1e-2 rad/s). And the step quaternion's series (below 0.1 rad) against
// ceres::AngleAxisToQuaternion (sincos) to 5e-16 per component.
#include <ceres/jet.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "calib/multi_position_direction_jacobian.hpp"
#include "calib/multi_position_motions.hpp"

// ceres/rotation.h brings glog's CHECK (abort): Catch's instead.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;
using calib::Motion;

namespace {

using Jet = ceres::Jet<double, 12>;

struct Case {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c;
  Eigen::Vector3d b;
  std::vector<Motion> motions;
};

Case make_case(double scale, double bias, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case cs;
  Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) += 0.02 * n(rng);
  cs.c = scale * c;
  cs.b = Eigen::Vector3d(bias * (1 + 0.1 * n(rng)), bias * (1 + 0.1 * n(rng)), bias * (1 + 0.1 * n(rng)));
  const Eigen::Matrix3d c_inv = Eigen::Matrix3d(cs.c).inverse();
  const double rates[] = {0.05, 0.8, 3.0, 12.0};
  for (double rate : rates) {
    Motion m;
    const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const int steps = 60 + int(60 * u(rng));
    for (int k = 0; k <= steps; ++k) {
      // Still for the first 10 samples (bias only), one zero-rate step, then turning.
      const double w = k < 10 ? 0.0 : rate * (0.7 + 0.3 * std::sin(0.1 * k));
      Eigen::Vector3d y = c_inv * (w * axis + 0.01 * rate * Eigen::Vector3d(n(rng), n(rng), n(rng))) + cs.b;
      if (k < 2) y = cs.b;
      m.y.push_back(y);
      if (k < steps) m.dt.push_back(0.01 * (1.0 + 0.02 * n(rng)));
    }
    m.u_start = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    m.u_end = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    cs.motions.push_back(std::move(m));
  }
  return cs;
}

// d r / d theta, theta = [c row-major (9), b (3)], by automatic differentiation.
Eigen::Matrix<double, 3, 12> autodiff_jacobian(const Motion& m, const Case& cs) {
  Jet c[9], b[3], r[3];
  for (int i = 0; i < 9; ++i) c[i] = Jet(cs.c.data()[i], i);
  for (int i = 0; i < 3; ++i) b[i] = Jet(cs.b(i), 9 + i);
  calib::gravity_direction_residual(m, c, b, r);
  Eigen::Matrix<double, 3, 12> j;
  for (int i = 0; i < 3; ++i) j.row(i) = r[i].v.transpose();
  return j;
}

// The same by central differences, step 1e-6 of each parameter's size.
Eigen::Matrix<double, 3, 12> numeric_jacobian(const Motion& m, const Case& cs) {
  Eigen::Matrix<double, 3, 12> j;
  for (int p = 0; p < 12; ++p) {
    double th[12];
    for (int i = 0; i < 9; ++i) th[i] = cs.c.data()[i];
    for (int i = 0; i < 3; ++i) th[9 + i] = cs.b(i);
    const double size = p < 9 ? cs.c.cwiseAbs().maxCoeff() : std::max(std::abs(th[p]), 1e-3);
    const double h = 1e-6 * size;
    double rp[3], rm[3];
    th[p] += h;
    calib::gravity_direction_residual(m, th, th + 9, rp);
    th[p] -= 2 * h;
    calib::gravity_direction_residual(m, th, th + 9, rm);
    for (int i = 0; i < 3; ++i) j(i, p) = (rp[i] - rm[i]) / (2 * h);
  }
  return j;
}

Eigen::Matrix<double, 3, 12> written_jacobian(const Motion& m, const Case& cs, double r[3]) {
  double jc[27], jb[9];
  calib::gravity_direction_residual_and_jacobian(m, cs.c.data(), cs.b.data(), r, jc, jb);
  Eigen::Matrix<double, 3, 12> j;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 9; ++k) j(i, k) = jc[9 * i + k];
    for (int k = 0; k < 3; ++k) j(i, 9 + k) = jb[3 * i + k];
  }
  return j;
}

// Each column block (C_g, b_g) compared relative to its own largest entry.
double worst_relative(const Eigen::Matrix<double, 3, 12>& a, const Eigen::Matrix<double, 3, 12>& ref) {
  const double sc = ref.leftCols(9).cwiseAbs().maxCoeff(), sb = ref.rightCols(3).cwiseAbs().maxCoeff();
  return std::max((a - ref).leftCols(9).cwiseAbs().maxCoeff() / sc,
                  (a - ref).rightCols(3).cwiseAbs().maxCoeff() / sb);
}

void check_case(const Case& cs) {
  for (const Motion& m : cs.motions) {
    double r[3], r_ref[3], r_only[3];
    const Eigen::Matrix<double, 3, 12> j = written_jacobian(m, cs, r);
    calib::gravity_direction_residual(m, cs.c.data(), cs.b.data(), r_ref);
    calib::gravity_direction_residual_and_jacobian(m, cs.c.data(), cs.b.data(), r_only, nullptr, nullptr);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(r[i] == r_ref[i]);
      REQUIRE(r_only[i] == r_ref[i]);
    }
    const double vs_auto = worst_relative(j, autodiff_jacobian(m, cs));
    const double vs_numeric = worst_relative(j, numeric_jacobian(m, cs));
    INFO("steps " << m.dt.size() << ": vs autodiff " << vs_auto << ", vs central differences " << vs_numeric);
    REQUIRE(vs_auto < 1e-13);
    REQUIRE(vs_numeric < 1e-6);
  }
}

}  // namespace

TEST_CASE("multi-position direction Jacobian: raw counts", "[multi_position][jacobian]") {
  for (unsigned seed = 1; seed <= 3; ++seed) check_case(make_case(2e-4, 3.2e4, seed));
}

TEST_CASE("multi-position direction Jacobian: SI units", "[multi_position][jacobian]") {
  for (unsigned seed = 11; seed <= 13; ++seed) check_case(make_case(1.0, 1e-2, seed));
}

TEST_CASE("multi-position step quaternion: the series below 0.1 rad is sincos to rounding",
          "[multi_position][jacobian]") {
  // theta from 0 and 1e-10 rad to just below the switch (0.1 rad), random axes.
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double theta = i == 0 ? 0.0 : i == 1 ? 0.0999999999 : 0.1 * std::pow(10.0, -9.0 * u(rng));
    const Eigen::Vector3d a = theta * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    double dq[4], ref[4];
    calib::step_quaternion(a.data(), dq);
    ceres::AngleAxisToQuaternion(a.data(), ref);
    for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(dq[k] - ref[k]));
  }
  INFO("worst component difference " << worst);
  REQUIRE(worst < 5e-16);
}
