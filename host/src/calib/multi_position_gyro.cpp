#include "calib/multi_position_gyro.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <utility>

#include "calib/flicker_offsets.hpp"
#include "calib/inverse_sigma.hpp"
#include "calib/multi_position_direction_jacobian.hpp"
#include "calib/multi_position_gyro_start.hpp"
#include "calib/multi_position_solver.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

// (u_end - R^T u_start) / s with R the integrated gyro rotation over one motion, s its 1-sigma;
// the Jacobian written out (multi_position_direction_jacobian.hpp; it was automatic differentiation,
// ~8x the time, the same to rounding: multi_position_direction_jacobian_test).
class GravityDirectionResidual final : public ceres::SizedCostFunction<3, 9, 3> {
 public:
  GravityDirectionResidual(const Motion& m, double inv_sigma) : motion_(m), inv_sigma_(inv_sigma) {}
  bool Evaluate(double const* const* p, double* r, double** jac) const override {
    double* jc = jac != nullptr ? jac[0] : nullptr;
    double* jb = jac != nullptr ? jac[1] : nullptr;
    gravity_direction_residual_and_jacobian(motion_, p[0], p[1], r, jc, jb);
    for (int i = 0; i < 3; ++i) r[i] *= inv_sigma_;
    if (jc != nullptr)
      for (int i = 0; i < 27; ++i) jc[i] *= inv_sigma_;
    if (jb != nullptr)
      for (int i = 0; i < 9; ++i) jb[i] *= inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(const Motion& m, double inv_sigma) {
    return new GravityDirectionResidual(m, inv_sigma);
  }

 private:
  const Motion& motion_;
  double inv_sigma_;
};

// (b_g - gbar_0) / sigma_0.
struct BiasPrior {
  Eigen::Vector3d b0, sigma;
  template <typename T>
  bool operator()(const T* bias, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = (bias[i] - T(b0(i))) / T(sigma(i));
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& b0, const Eigen::Vector3d& sigma) {
    return new ceres::AutoDiffCostFunction<BiasPrior, 3, 3>(new BiasPrior{b0, sigma});
  }
};

// b_g and C_g (row-major): the Ceres parameter blocks. ceres::Covariance orders the blocks by
// address, which sets the last bits of the 1-sigma: b_g first, as the fit has always had them.
struct GyroParams {
  double bias[3];
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c;
};

GyroBiasPrior bias_prior_from(const StaticPose& p0, const Eigen::Vector3d& excess) {
  GyroBiasPrior prior;
  prior.mean = p0.gyro_mean;
  for (int i = 0; i < 3; ++i) {
    prior.sigma_white(i) = std::sqrt(p0.gyro_var(i) / double(p0.samples()));
    prior.sigma(i) = std::sqrt(prior.sigma_white(i) * prior.sigma_white(i) + std::max(0.0, excess(i)));
    prior.sigma(i) = std::max(prior.sigma(i), 1e-9 * (std::abs(prior.mean(i)) + 1e-6));
  }
  return prior;
}

// The standardised Jacobian J of the motions' and the prior's residuals at the fit (rows: 3 per
// motion, then the prior's 3; columns: C_g row-major, b_g); empty when it cannot be evaluated.
Eigen::MatrixXd standardised_jacobian(ceres::Problem& pb,
                                      const std::vector<ceres::ResidualBlockId>& motion_ids,
                                      ceres::ResidualBlockId prior_id, GyroParams& gp) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {gp.c.data(), gp.bias};
  eo.residual_blocks = motion_ids;
  eo.residual_blocks.push_back(prior_id);
  ceres::CRSMatrix crs;
  if (!pb.Evaluate(eo, nullptr, nullptr, nullptr, &crs)) return {};
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[std::size_t(r)]; k < crs.rows[std::size_t(r) + 1]; ++k)
      j(r, crs.cols[std::size_t(k)]) = crs.values[std::size_t(k)];
  return j.cols() == 12 ? j : Eigen::MatrixXd();
}

// A slow bias offset d common to every motion (flicker, drift over the session: var c per axis,
// not in the direction residuals' scatter) moves the fit like a shift of the motion residuals' b_g:
//   d theta / d d = H^-1 J_m^T J_m,b,  H = J^T J (all residuals, standardised),
// so cov(theta) gains K diag(c) K^T, K = H^-1 J_m^T J_m,b (12 x 3, theta = [C_g row-major, b_g]).
Eigen::Matrix<double, 12, 12> common_offset_covariance(ceres::Problem& pb,
                                                       const std::vector<ceres::ResidualBlockId>& motion_ids,
                                                       ceres::ResidualBlockId prior_id, GyroParams& gp,
                                                       const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 12, 12> out = Eigen::Matrix<double, 12, 12>::Zero();
  const Eigen::MatrixXd j = standardised_jacobian(pb, motion_ids, prior_id, gp);
  if (j.cols() != 12) return out;
  const Eigen::Index nm = Eigen::Index(3 * motion_ids.size());
  const Eigen::MatrixXd jm = j.topRows(nm);
  const Eigen::Matrix<double, 12, 12> h = j.transpose() * j;
  const Eigen::Matrix<double, 12, 3> rhs = jm.transpose() * jm.rightCols(3);
  const Eigen::Matrix<double, 12, 3> k = h.ldlt().solve(rhs);
  if (!k.allFinite()) return out;
  out = k * c.cwiseMax(0.0).asDiagonal() * k.transpose();
  return out;
}

// R_p^T of a motion at the fit (the body at the motion's start seen from its end: r's R^T).
Eigen::Matrix3d motion_rotation_transposed(const Motion& m, const GyroParams& gp) {
  double q[4];
  integrate_motion(m, gp.c.data(), gp.bias, q);
  const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
  double rt[9];
  ceres::QuaternionToRotation(qc, rt);  // row-major, q normalised
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rt);
}

// C_g's covariance with the residuals' correlations in it (see multi_position_gyro.hpp):
//   cov = H^-1 (w J_m^T J_m + J_0^T J_0 + J_m^T S J_m) H^-1,  H = J^T J,
// S = S_dir + S_flk the standardised residual covariance the poses' directions (the accel noise,
// multi_position_direction_noise.hpp) and the flicker's motion-to-motion bias offsets
// (flicker_offsets.hpp) give, and w = max(0, 1 - tr((I - J_m H^-1 J_m^T) S) / (2 N - 12)) the
// share of the residuals' variance left to the independent (gyro white) part. du: D_p per pose
// (motion p runs from pose p to p + 1). false without them or when a matrix is not finite.
bool matrix_covariance(ceres::Problem& pb, const std::vector<ceres::ResidualBlockId>& motion_ids,
                       ceres::ResidualBlockId prior_id, GyroParams& gp, const std::vector<Motion>& motions,
                       const std::vector<Eigen::MatrixXd>& du, const StaticPose& rest,
                       const Eigen::Vector3d& c, double inv_s, Eigen::Matrix<double, 9, 9>& out,
                       double& white_share) {
  const auto nm = static_cast<Eigen::Index>(motions.size());
  if (nm == 0 || du.size() != motions.size() + 1 || 2 * nm <= 12) return false;
  const Eigen::MatrixXd j = standardised_jacobian(pb, motion_ids, prior_id, gp);
  if (j.rows() != 3 * nm + 3) return false;
  const Eigen::MatrixXd jm = j.topRows(3 * nm), j0 = j.bottomRows(3);
  const Eigen::Matrix<double, 12, 12> hi = (j.transpose() * j).inverse();
  // Directions: r_p moves by (D_p+1 - R_p^T D_p) z.
  Eigen::MatrixXd dr(3 * nm, du.front().cols());
  for (Eigen::Index p = 0; p < nm; ++p) {
    const std::size_t i = static_cast<std::size_t>(p);
    if (du[i].rows() != 3 || du[i].cols() != dr.cols() || du[i + 1].cols() != dr.cols()) return false;
    dr.middleRows(3 * p, 3) = inv_s * (du[i + 1] - motion_rotation_transposed(motions[i], gp) * du[i]);
  }
  Eigen::MatrixXd s = dr * dr.transpose();
  // Flicker: r_p moves by J_p,b (mean bias over motion p - mean over the rest).
  std::vector<double> a, b;
  for (const Motion& m : motions) {
    a.push_back(m.t_start);
    b.push_back(m.t_end);
  }
  const Eigen::MatrixXd g = flicker_offset_factors(a, b, rest.t_start, rest.t_end);
  const Eigen::Vector3d h = c.cwiseMax(0.0) / (2.0 * std::log(2.0));
  for (Eigen::Index p = 0; p < nm; ++p)
    for (Eigen::Index q = 0; q < nm; ++q)
      s.block(3 * p, 3 * q, 3, 3) +=
          jm.block(3 * p, 9, 3, 3) * (h * g(p, q)).asDiagonal() * jm.block(3 * q, 9, 3, 3).transpose();
  const Eigen::MatrixXd resid = Eigen::MatrixXd::Identity(3 * nm, 3 * nm) - jm * hi * jm.transpose();
  white_share = std::max(0.0, 1.0 - (resid * s).trace() / static_cast<double>(2 * nm - 12));
  const Eigen::Matrix<double, 12, 12> meat =
      white_share * (jm.transpose() * jm) + j0.transpose() * j0 + jm.transpose() * s * jm;
  out = (hi * meat * hi).topLeftCorner<9, 9>();
  return out.allFinite();
}

std::string axis_advice(const Eigen::Vector3d& turned) {
  std::string s;
  const double top = turned.maxCoeff();
  for (int i = 0; i < 3; ++i) {
    if (turned(i) < 0.2 * top) {
      s += (s.empty() ? "" : "; ") + std::string("turn the unit about its ") + "XYZ"[i] +
           " axis between poses (tilt it so that " + "XYZ"[(i + 1) % 3] + " or " + "XYZ"[(i + 2) % 3] +
           " goes up)";
    }
  }
  return s;
}

}  // namespace

GyroResult fit_gyro(const std::string& source, const StaticPose& initial, const std::vector<Motion>& motions,
                    const Eigen::Vector3d& prior_excess, const Eigen::Vector3d& common_excess,
                    const std::vector<Eigen::MatrixXd>& direction_sensitivity) {
  GyroResult res;
  res.prior = bias_prior_from(initial, prior_excess);
  const Eigen::Vector3d& b0 = res.prior.mean;
  GyroParams gp;
  gp.c = gyro_scale_and_sign_start(motions, b0);
  for (int i = 0; i < 3; ++i) gp.bias[i] = b0(i);
  // Pass 1 with unit direction weights gives the direction residual's variance s^2 = SSR / (2 N - 12)
  // (two unit vectors: their difference lies in the tangent plane, 2 dof per motion; 12 parameters);
  // pass 2 weights the directions by 1 / s, so that both terms are in units of their own 1-sigma
  // and the covariance needs no scaling (scaling it all by s^2 would shrink the prior's part).
  const std::size_t nm = motions.size();
  res.motions = nm;
  double inv_s = 1.0;
  ceres::Solver::Summary gsum;
  std::size_t iterations = 0;
  for (int pass = 0; pass < 2; ++pass) {
    ceres::Problem pb;
    for (const auto& m : motions) {
      pb.AddResidualBlock(GravityDirectionResidual::Create(m, inv_s), nullptr, gp.c.data(), gp.bias);
    }
    pb.AddResidualBlock(BiasPrior::Create(b0, res.prior.sigma), nullptr, gp.bias);
    ceres::Solve(multi_position_solver_options(), &pb, &gsum);
    iterations += gsum.iterations.size();
    const Eigen::Vector3d b(gp.bias[0], gp.bias[1], gp.bias[2]);
    const double ssr = motion_cost(motions, gp.c, b);
    if (pass == 0 && 2 * nm > 12 && ssr > 0) inv_s = 1.0 / std::sqrt(ssr / double(2 * nm - 12));
  }
  ceres::Problem gpb;
  std::vector<ceres::ResidualBlockId> motion_ids;
  for (const auto& m : motions) {
    motion_ids.push_back(
        gpb.AddResidualBlock(GravityDirectionResidual::Create(m, inv_s), nullptr, gp.c.data(), gp.bias));
  }
  const ceres::ResidualBlockId prior_id =
      gpb.AddResidualBlock(BiasPrior::Create(b0, res.prior.sigma), nullptr, gp.bias);
  res.iterations = iterations;
  const Eigen::Vector3d bgv(gp.bias[0], gp.bias[1], gp.bias[2]);
  const double gyro_ssr = motion_cost(motions, gp.c, bgv);
  res.residual_rms = nm ? std::sqrt(gyro_ssr / double(3 * nm)) : 0.0;
  res.direction_sigma = 1.0 / inv_s;
  const double gyro_s2 = 1.0;  // the residuals are standardised
  const Eigen::Matrix3d cgm = gp.c;
  res.estimate.matrix = cgm.inverse();
  res.estimate.bias = bgv;
  res.turned = turned_about_axes(motions, cgm, bgv);
  res.turn_advice = axis_advice(res.turned);
  bool gyro_cov_ok = false;
  {
    ceres::Covariance::Options co;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> blocks = {{gp.c.data(), gp.c.data()},
                                                                   {gp.bias, gp.bias}};
    if (cov.Compute(blocks, &gpb)) {
      double cc[81], cb[9];
      cov.GetCovarianceBlock(gp.c.data(), gp.c.data(), cc);
      cov.GetCovarianceBlock(gp.bias, gp.bias, cb);
      Eigen::Matrix<double, 9, 9> full;
      for (int i = 0; i < 81; ++i) full(i / 9, i % 9) = cc[i] * gyro_s2;
      Eigen::Vector3d bvar;
      for (int i = 0; i < 3; ++i) bvar(i) = cb[4 * i] * gyro_s2;
      if (!common_excess.isZero(0.0)) {
        const Eigen::Matrix<double, 12, 12> add =
            common_offset_covariance(gpb, motion_ids, prior_id, gp, common_excess);
        full += add.topLeftCorner<9, 9>();
        bvar += add.diagonal().tail<3>();
        res.common_offset_added = true;
      }
      // C_g: the residuals' correlations (shared poses, the accel fit, the flicker) in place of
      // H^-1 plus the common offset, where the directions' sensitivities are given.
      Eigen::Matrix<double, 9, 9> correlated;
      if (matrix_covariance(gpb, motion_ids, prior_id, gp, motions, direction_sensitivity, initial,
                            common_excess, inv_s, correlated, res.white_share)) {
        full = correlated;
        res.correlated_residuals = true;
      }
      res.estimate.matrix_sigma = inverse_sigma(cgm, full);
      for (int i = 0; i < 3; ++i) res.estimate.bias_sigma(i) = std::sqrt(std::max(0.0, bvar(i)));
      gyro_cov_ok = res.estimate.matrix_sigma.allFinite();
    }
  }
  if (!gyro_cov_ok || !res.estimate.matrix.allFinite() || nm < 4) {
    throw InputError(source + ": multi-position: the gyro is not observable from " + std::to_string(nm) +
                     " motions between poses" +
                     (res.turn_advice.empty() ? std::string() : ": " + res.turn_advice));
  }
  return res;
}

}  // namespace imucal::host::calib
