#include "calib/multi_position_quality.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace imucal::host::calib {

using nlohmann::json;

json multi_position_quality(const MultiPositionOptions& opt, const StaticNoise& noise,
                            const MultiPositionResult& res, const AccelResult& accel,
                            const GyroResult& gyro) {
  const Calibration& cal = res.calibration;
  const std::size_t np = res.poses.size();
  const std::size_t nm = gyro.motions;
  const std::string au = cal.accel.units == "counts" ? "counts per m/s2" : "1 (dimensionless)";
  const std::string gu = cal.gyro.units == "counts" ? "counts per rad/s" : "1 (dimensionless)";
  json q;
  q["method"] = "multi-position";
  q["reference"] = "Tedaldi, Pretto, Menegatti, ICRA 2014 (imu_tk); Ceres Levenberg-Marquardt";
  q["gravity_m_s2"] = opt.gravity;
  q["init_static_s"] = opt.detect.init_static_s;
  q["window_samples"] = noise.window;
  q["init_accel_variance_norm"] = noise.init_variance_norm;
  q["threshold_multiplier"] = res.multiplier;
  q["threshold"] = res.threshold;
  q["threshold_units"] = "|accel variance| in (" + cal.accel.units + ")^2";
  json search = json::array();
  for (const auto& s : res.search) {
    const json dof_rms = std::isfinite(s.residual_dof_rms) ? json(s.residual_dof_rms) : json(nullptr);
    search.push_back({{"multiplier", s.multiplier},
                      {"poses", s.poses},
                      {"condition", std::isfinite(s.condition) ? json(s.condition) : json(nullptr)},
                      {"residual_rms_m_s2", s.residual_rms},
                      {"residual_dof_rms_m_s2", dof_rms},
                      {"usable", s.usable}});
  }
  q["threshold_search"] = search;
  json poses = json::array();
  // Each pose's gravity magnitude residual |f| - g, f = M_a^-1 (mean - b_a) in m/s^2 (the report's plot).
  const Eigen::Matrix3d accel_inverse = res.accel.matrix.inverse();
  for (const auto& p : res.poses) {
    const double f = (accel_inverse * (p.accel_mean - res.accel.bias)).norm();
    poses.push_back({{"start_s", p.t_start},
                     {"end_s", p.t_end},
                     {"samples", p.samples()},
                     {"gravity_dir", vector3_json(p.gravity_dir)},
                     {"gravity_residual_m_s2", f - opt.gravity}});
  }
  q["poses"] = poses;
  q["pose_geometry_condition"] = res.geometry_condition;
  q["accel"] = {{"residual_rms", res.accel_residual_rms},
                {"residual_rms_units", "m/s2"},
                {"residual_over", "g - |f| at every static pose's mean"},
                {"poses", np},
                {"iterations", accel.iterations},
                {"sigma",
                 {{"bias", vector3_json(res.accel.bias_sigma)},
                  {"bias_units", cal.accel.units},
                  {"matrix", matrix3_json(res.accel.matrix_sigma)},
                  {"matrix_units", au},
                  {"from",
                   "ceres::Covariance x residual variance SSR/(P-9), propagated to M = C^-1; bias variance "
                   "+ common_excess"},
                  {"common_excess", vector3_json(res.accel_common_excess)},
                  {"common_excess_units", "(" + cal.accel.units + ")^2"}}},
                {"frame", "accel frame: C_a = M_a^-1 upper triangular (z along the accel z axis)"}};
  q["gyro"] = {
      {"residual_rms", res.gyro_residual_rms},
      {"residual_rms_units", "rad (|u_end - R^T u_start| per component)"},
      {"motions", nm},
      {"turned_rad", vector3_json(gyro.turned)},
      {"iterations", gyro.iterations},
      {"bias_prior",
       {{"mean", vector3_json(gyro.prior.mean)},
        {"sigma", vector3_json(gyro.prior.sigma)},
        {"sigma_white", vector3_json(gyro.prior.sigma_white)},
        {"from",
         "initial static period, about the mean bias over the rest of the session: sigma = sqrt(W + "
         "c F_s + F_s^2 flicker_c_sigma^2 / (W + (c + flicker_c_sigma) F_s)), W = var / n, c the flicker's "
         "Allan level "
         "(flicker_c, from the rest's blocks; flicker_c_sigma its 1-sigma, flicker_c_dof = 2 c^2 / "
         "flicker_c_sigma^2 its degrees of freedom: the last term is what c's scatter adds), F_s the "
         "flicker kernel's factor of the rest against the rest of the session (flicker_session_factor); "
         "sigma_white = sqrt(W)"},
        {"flicker_c", vector3_json(res.gyro_flicker.c)},
        {"flicker_c_sigma", vector3_json(res.gyro_flicker.c_sigma)},
        {"flicker_c_dof", vector3_json(res.gyro_flicker.c_dof)},
        {"flicker_c_units", "(" + cal.gyro.units + ")^2"},
        {"flicker_session_factor", res.gyro_flicker.f_session}}},
      {"direction_sigma", gyro.direction_sigma},
      {"sigma",
       {{"bias", vector3_json(res.gyro.bias_sigma)},
        {"bias_units", cal.gyro.units},
        {"matrix", matrix3_json(res.gyro.matrix_sigma)},
        {"matrix_units", gu},
        {"from",
         gyro.correlated_residuals
             ? "bias: ceres::Covariance with each direction residual divided by its 1-sigma "
               "(direction_sigma = sqrt(SSR / (2N - 12)), pass 1) and the prior by sigma_0, + a slow offset "
               "common to every motion (variance = flicker_c) through the fit's response K c K^T; matrix: "
               "the sandwich H^-1 (w J^T J + prior + J^T S J) H^-1 with S the direction residuals' "
               "covariance from the accel pose means' white noise (shared poses, the accel fit) and from "
               "each motion's flicker bias offset against the initial rest, w = white_share, propagated "
               "to M = C^-1"
             : "ceres::Covariance with each direction residual divided by its 1-sigma "
               "(direction_sigma = sqrt(SSR / (2N - 12)), pass 1) and the prior by sigma_0, + a slow offset "
               "common to every motion (variance = flicker_c) through the fit's response "
               "K c K^T, propagated to M = C^-1"},
        {"white_share", gyro.white_share}}}};
  json notes = json::array();
  notes.push_back("the Earth's rate is not modelled (integration intervals are short)");
  if (!gyro.turn_advice.empty()) notes.push_back("weak gyro excitation: " + gyro.turn_advice);
  if (!res.warning.empty()) notes.push_back(res.warning);
  if (!res.rest_warning.empty()) notes.push_back(res.rest_warning);
  if (!res.dof_warning.empty()) notes.push_back(res.dof_warning);
  q["warning"] = res.warning.empty() ? json(nullptr) : json(res.warning);
  q["notes"] = notes;
  return q;
}

}  // namespace imucal::host::calib
