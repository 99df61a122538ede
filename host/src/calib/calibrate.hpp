// Classical calibration of a gyro + accel from recordings (thesis 3.1-3.3): segments (labels or
// automatic), site (gravity, Earth rate), poses, then one of
//   six-position  Eq. 3.1/3.2: accel bias + scale (K = g), gyro bias, gyro scale from rotations
//   rate-test     the above + Eq. 3.3 off-diagonals (gyro K = rate ref, accel K = g)
//   lsq           the full 12 parameters per sensor, Eq. 3.6-3.10 (corrected), weighted by samples
// to M = I + S + N and b (measured = M true + b, rad/s and m/s^2) with quality: method, gravity and
// latitude used (and where from), segments, per-axis residual RMS, condition number, 1-sigma
// uncertainties (white + correlated noise, correlated_noise.hpp; and the white-noise-only
// sigma_white), each with units.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "calib/correlated_noise.hpp"
#include "calib/linear_fit.hpp"
#include "calib/observations.hpp"
#include "calib/segments.hpp"
#include "calib/site.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

enum class Method { kSixPosition, kRateTest, kLsq };
Method parse_method(const std::string& name);  // "six-position" | "rate-test" | "lsq", else InputError
std::string method_name(Method m);
SegmentSource parse_segment_source(const std::string& name);  // "auto" | "label"

struct CalibrateOptions {
  Method method = Method::kLsq;
  std::optional<double> latitude_deg;         // deg; unset: metadata latitude_deg, else no Earth rate
  std::optional<double> gravity_m_s2;         // m/s^2; unset: metadata, else WGS84(lat), else 9.80665
  double rate_ref_rad_s = 1.0;                // K of the rate test
  double rate_tolerance = 0.05;               // detected rates must be within this fraction of K
  double rate_spread = kSameLabelRateSpread;  // segments of one label: largest / smallest rate - 1
  SegmentSource segments = SegmentSource::kDefault;
  double window_s = 1.0;  // detection window
  // The bias's rate random walk K per axis (imucal allan's K of a long static run), for the sigmas
  // only (random_walk_noise.hpp): rad/s/sqrt(s) and m/s^2/sqrt(s); 0 = not modelled.
  Eigen::Vector3d gyro_rate_random_walk = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_rate_random_walk = Eigen::Vector3d::Zero();
  // lsq sigmas: where the flicker's band ends, s (flicker_band_kernel.hpp; a long static run's Allan
  // deviation is 0.81 of its flat floor there); 0 = unbounded (the bias then takes the larger of the
  // independent and the common excess, linear_fit.hpp).
  double gyro_flicker_tau_max_s = 0.0;
  double accel_flicker_tau_max_s = 0.0;
  // lsq sigmas with the band's end: the flicker's floor c = (2 ln2 / pi) B^2 per axis and its 1-sigma
  // from a long static run (imucal allan's B, --noise-from), units^2, instead of the level the
  // static segments give (a few blocks: c's own error, at ~1 degree of freedom, then dominates the
  // sigma); 0 = measure it from the segments.
  Eigen::Vector3d gyro_flicker_floor = Eigen::Vector3d::Zero(),
                  gyro_flicker_floor_sigma = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_flicker_floor = Eigen::Vector3d::Zero(),
                  accel_flicker_floor_sigma = Eigen::Vector3d::Zero();
};

struct CalibrationResult {
  Calibration calibration;  // what goes to CAL.json (quality filled)
  Site site;
  std::vector<Segment> segments;
  std::vector<Pose> poses;
  SensorEstimate gyro, accel;
  FitQuality gyro_quality, accel_quality;
  CorrelatedNoise correlated;  // the excess added to every pose mean's variance
  // Output axes whose 1-sigma leaves the flicker out, white noise (and a given random walk) only
  // (quality.<sensor>.sigma.no_flicker_axes; linear_fit.hpp sigma_has_flicker).
  std::array<bool, 3> gyro_no_flicker{}, accel_no_flicker{};
};

// The prefix of the quality note that names them (calibrate_recordings prints it).
inline constexpr const char* kNoFlickerNote = "sigma without flicker: ";
// The prefix of the quality note naming the axes whose flicker excess is taken at its 1-sigma
// bound (correlated_noise.hpp at_bound; calibrate_recordings prints it).
inline constexpr const char* kExcessBoundNote = "flicker excess at its bound: ";
// The prefix of the quality note naming the output axes whose pose means miss the linear model by
// more than their noise: misfit_ratio > kMisfitRatio and misfit_p < kMisfitP (linear_fit.hpp;
// calibrate_recordings prints it as a warning). The ratio's threshold, not p alone: the pose
// means' variance model is up to ~1.2x optimistic on simulated sensors with nothing systematic
// (six-position + rate-test, lsq, 30 seeds x 3 axes each of the Xsens and mpu6050-class presets:
// median ratio 1.00-1.17, largest 3.03, p < 1e-3 on 12 of 360, none above 4), while the nonlinear
// preset gives 8.6-34 and a real session with hand-held poses (imucal-ferraris session B, accel)
// 18-29.
inline constexpr const char* kMisfitNote = "pose misfit: ";
// The prefix of the quality note naming the sensor axes quantised coarser than a pose's noise (its
// spread below half the step between the samples' values; calibrate_recordings prints it as a
// warning): the means carry up to half a step of rounding error the 1-sigma does not cover.
inline constexpr const char* kQuantisedNote = "quantised coarser than the noise: ";
inline constexpr double kMisfitRatio = 4.0;
inline constexpr double kMisfitP = 1e-3;

// Throws InputError (one line naming the file(s)) on missing columns, missing poses, rates off the
// reference or unobservable parameters.
CalibrationResult calibrate_detailed(const std::vector<Recording>& recs, const CalibrateOptions& opt);
Calibration calibrate(const std::vector<Recording>& recs, const CalibrateOptions& opt);

}  // namespace imucal::host::calib
