// `imucal calibrate` behind its flags: reads the recordings (any --format, io/readers/) and runs the
// method asked for (the calibration's units are those the recordings are held in) -- six-position | rate-test
// | lsq (calibrate.hpp), multi-position (multi_position.hpp), ferraris (ferraris.hpp) or holds (hold_fit.hpp:
// the structured model on hold means against truth columns) -- and renders the
// console summary. Gravity, m/s^2: --gravity, else the recording's metadata gravity_m_s2, else per method
// (multi-position and ferraris: kStandardGravity; the classical methods: see calibrate.hpp).
// Multi-position's initial static time, s: --init-static, else metadata init_static_s, else 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/readers/read_recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

struct CalibrateRequest {
  std::string method;                   // six-position | rate-test | lsq | multi-position | ferraris | holds
  std::vector<std::string> inputs;      // recordings (-i)
  std::string output;                   // CAL.json, named in the summary
  std::optional<double> latitude_deg;   // deg
  std::optional<double> gravity_m_s2;   // m/s^2
  double rate_ref_rad_s = 1.0;          // rate test K
  double rate_tolerance = 0.05;         // classical: bias-corrected rates within this fraction of K
  std::string segments;                 // "" (labels if present) | auto | label
  std::string format = "csv";           // csv | imutk | imucal | cuyo | xsens | euroc | column
  readers::ReadOptions read;            // units, rate, imutk files (io/readers/read_recording.hpp)
  std::optional<double> rate_hz;        // Hz (also ferraris' sample rate)
  std::optional<double> init_static_s;  // multi-position, s
  double min_pose_s = 1.0;              // multi-position, s
  double window_s = 1.0;                // multi-position, s
  double rotation_deg = -360.0;         // ferraris, deg
  std::string sections;                 // ferraris: JSON section list ("": the labels)
  int temp_degree = 0;  // lsq: temperature terms of this degree (0 none, 1..3; temperature_fit.hpp)
  std::optional<double> temp_ref_c;  // their T_ref, deg C (unset: middle of the fitted range)
  double hold_window_s = 10.0;       // holds: window length, s (hold_fit.hpp)
  double hold_guard_s = 0.5;         // holds: left out at each end of a hold, s
  std::string accel_from;            // holds: CAL.json whose accelerometer part is used ("": fit it)
  // Saturation ranges in the recordings' units (unset: metadata gyro_range / accel_range, else the
  // simulator's imu_spec metadata when held in SI, else none); written to the calibration.
  std::optional<double> gyro_range, accel_range;
  // six-position / rate-test / lsq sigmas: the bias's rate random walk K, every axis (a long static
  // run's Allan K, imucal allan), the recordings' units / sqrt(s); 0 = not modelled.
  double gyro_rate_random_walk = 0.0, accel_rate_random_walk = 0.0;
  // lsq sigmas: where the flicker's band ends, s (calibrate.hpp); 0 = unbounded.
  double gyro_flicker_tau_max_s = 0.0, accel_flicker_tau_max_s = 0.0;
  // six-position / rate-test / lsq: the four above from an imucal allan JSON (noise_from_allan.hpp;
  // "": none); refused beside any of them, with other methods, or with recordings not in SI.
  std::string noise_from;
  // lsq with the band's end: the flicker floor per axis and its 1-sigma (calibrate.hpp), units^2;
  // set by --noise-from (0: measured from the static segments).
  Eigen::Vector3d gyro_flicker_floor = Eigen::Vector3d::Zero(),
                  gyro_flicker_floor_sigma = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_flicker_floor = Eigen::Vector3d::Zero(),
                  accel_flicker_floor_sigma = Eigen::Vector3d::Zero();
};

struct CalibrateOutcome {
  Calibration calibration;  // to write to `output`
  std::string summary;      // the lines to print once it is written
};

// The prefix of the warning (console and quality.notes) when det M_g and det M_a have opposite
// signs: the gyro and accel axes of opposite handedness, most often a turn's direction mislabelled.
inline constexpr const char* kHandednessNote = "opposite handedness: ";

// Throws InputError (one line naming the file) on unreadable input or a failed calibration.
// Every method's result is checked for opposite handedness (kHandednessNote).
CalibrateOutcome calibrate_recordings(const CalibrateRequest& req);

}  // namespace imucal::host::calib
