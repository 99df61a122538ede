#include "calib/multi_position_threshold.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

// The poses' gravity directions when they are too few for the accel fit: from the ellipsoid start
// when it exists, else from the raw means when they are in m/s^2 (raw counts carry an unknown
// offset: no directions then).
std::vector<Eigen::Vector3d> rough_gravity_dirs(const Recording& rec, const std::vector<StaticPose>& poses,
                                                double g) {
  std::vector<Eigen::Vector3d> dirs;
  AccelFit start{};
  const bool si = rec.metadata.count("accel_units") == 0 || rec.metadata.at("accel_units") != "counts";
  if (poses.size() >= 6 && ellipsoid_start(poses, g, start)) {
    dirs = gravity_dirs(poses, start);
  } else if (si) {
    for (const auto& p : poses) dirs.push_back(p.accel_mean.normalized());
  }
  return dirs;
}

// Tries every multiplier; fills choice.search and, when a usable one exists, the best of them.
// Returns the gravity directions at the multiplier that found the most poses (for the advice).
std::vector<Eigen::Vector3d> search_multipliers(const Recording& rec, const StaticNoise& noise,
                                                const MultiPositionOptions& opt, ThresholdChoice& choice) {
  double best_score = std::numeric_limits<double>::infinity();
  std::size_t most_poses = 0;
  std::vector<Eigen::Vector3d> most_dirs;
  for (double k : opt.multipliers) {
    ThresholdTrial tr;
    tr.multiplier = k;
    tr.threshold = k * noise.init_variance_norm;
    std::vector<StaticPose> poses = detect_static_poses(rec, noise, k, opt.detect);
    tr.poses = poses.size();
    AccelFit fit{};
    if (poses.size() >= 9 && fit_accel(poses, opt.gravity, fit)) {
      const auto dirs = gravity_dirs(poses, fit);
      tr.condition = pose_geometry_condition(dirs);
      tr.residual_rms = std::sqrt(fit.ssr / double(poses.size()));
      tr.residual_dof_rms = poses.size() > 9 ? std::sqrt(fit.ssr / double(poses.size() - 9))
                                             : std::numeric_limits<double>::infinity();
      tr.usable = poses.size() >= opt.min_poses && tr.condition < opt.condition_limit;
      if (tr.usable && tr.residual_dof_rms < best_score) {
        best_score = tr.residual_dof_rms;
        choice.fit = fit;
        choice.poses = poses;
        choice.multiplier = k;
        choice.threshold = tr.threshold;
      }
      if (poses.size() > most_poses) {
        most_poses = poses.size();
        most_dirs = dirs;
      }
    } else if (poses.size() > most_poses) {
      most_poses = poses.size();
      most_dirs = rough_gravity_dirs(rec, poses, opt.gravity);
    }
    choice.search.push_back(tr);
  }
  return most_dirs;
}

// No usable multiplier: the best-conditioned candidate that is not hopeless, with a warning.
void fall_back_to_best_conditioned(const Recording& rec, const StaticNoise& noise,
                                   const MultiPositionOptions& opt, ThresholdChoice& choice) {
  const ThresholdTrial* pick = nullptr;
  for (const auto& tr : choice.search) {
    if (tr.poses >= opt.min_poses && tr.condition < opt.condition_refuse &&
        (!pick || tr.condition < pick->condition)) {
      pick = &tr;
    }
  }
  if (!pick) return;
  choice.poses = detect_static_poses(rec, noise, pick->multiplier, opt.detect);
  fit_accel(choice.poses, opt.gravity, choice.fit);
  choice.multiplier = pick->multiplier;
  choice.threshold = pick->threshold;
  choice.warning =
      "ill-conditioned pose geometry (condition " + format_number(std::round(pick->condition)) + " > " +
      format_number(opt.condition_limit) + "): " +
      orientation_advice(suggest_orientations(gravity_dirs(choice.poses, choice.fit), opt.condition_limit));
}

[[noreturn]] void refuse_without_poses(const Recording& rec, const MultiPositionOptions& opt,
                                       const std::vector<ThresholdTrial>& search,
                                       const std::vector<Eigen::Vector3d>& most_dirs) {
  std::size_t max_poses = 0;
  for (const auto& t : search) max_poses = std::max(max_poses, t.poses);
  const std::string advice = most_dirs.empty()
                                 ? std::string("add poses with each axis up and down and tilted between them")
                                 : orientation_advice(suggest_orientations(most_dirs, opt.condition_limit));
  throw InputError(rec.source + ": multi-position: no detection threshold gives >= " +
                   std::to_string(opt.min_poses) + " well-placed static poses (found at most " +
                   std::to_string(max_poses) + "; hold each pose >= " + format_number(opt.detect.min_pose_s) +
                   " s)" + (advice.empty() ? std::string() : ": " + advice));
}

}  // namespace

ThresholdChoice choose_threshold(const Recording& rec, const StaticNoise& noise,
                                 const MultiPositionOptions& opt) {
  ThresholdChoice choice;
  const std::vector<Eigen::Vector3d> most_dirs = search_multipliers(rec, noise, opt, choice);
  if (choice.poses.empty()) fall_back_to_best_conditioned(rec, noise, opt, choice);
  if (choice.poses.empty()) refuse_without_poses(rec, opt, choice.search, most_dirs);
  return choice;
}

}  // namespace imucal::host::calib
