// The simulated IMU: its deterministic errors (the truth a calibration must recover), the terms a
// linear model cannot remove, its noise, its temperature and the site it sits on. Everything is
// stored in SI units; the JSON file (docs/imu-spec.md) uses datasheet units named in each key and
// is converted on load. Per axis i, dT = T(t) - temperature.reference_c (deg C = K):
//   gyro_i  = [M_g w]_i + [G f]_i + b_g,i + bias_tempco_g,i dT + scale_tempco_g,i dT w_i
//             + scale_quadratic_g,i w_i^2 + noise_g,i          M = I + diag(scale_factor) + N
//   accel_i = [M_a f]_i           + b_a,i + bias_tempco_a,i dT + scale_tempco_a,i dT f_i
//             + scale_quadratic_a,i f_i^2 + noise_a,i          (linear part: thesis Eq. 2.5/2.6)
// then rounded to the LSB (2 range / 2^adc_bits) and clipped to +-range
// (sim/deterministic_errors.hpp computes the noise-free part).
// w: inertial angular rate in the body frame (rad/s), f: specific force in the body frame (m/s^2).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/calibration.hpp"
#include "sim/noise.hpp"

namespace imucal::host::sim {

struct SensorSpec {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // b, rad/s or m/s^2
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();  // diagonal of S, dimensionless
  Eigen::Matrix3d misalignment = Eigen::Matrix3d::Zero();  // N, off-diagonal only, dimensionless
  double white_density = 0.0;                              // ARW / VRW: rad/s/sqrt(Hz) or m/s^2/sqrt(Hz)
  double bias_instability = 0.0;  // B of IEEE Std 952 (Allan floor 0.664 B): rad/s or m/s^2
  FlickerBand flicker;            // correlation times of the flicker approximation
  double rate_random_walk = 0.0;  // rad/s^2/sqrt(Hz) or m/s^3/sqrt(Hz)
  double range = 0.0;             // saturation |value|, rad/s or m/s^2 (0: none)
  int adc_bits = 0;               // quantisation LSB = 2 range / 2^adc_bits (0: none)
  double resolution = 0.0;        // quantisation step, rad/s or m/s^2; > 0 overrides adc_bits' LSB
  // Beyond the linear model (all zero in xsens_mti_g710()):
  Eigen::Vector3d scale_quadratic = Eigen::Vector3d::Zero();  // k2: error k2_i x_i^2; 1/(rad/s) or 1/(m/s^2)
  Eigen::Vector3d bias_tempco = Eigen::Vector3d::Zero();      // d b_i / dT: rad/s/K or m/s^2/K
  Eigen::Vector3d scale_tempco = Eigen::Vector3d::Zero();     // d s_i / dT: 1/K (diagonal scale slope)

  Eigen::Matrix3d matrix() const;  // M = I + diag(scale_factor) + N
  double lsb() const;              // resolution when > 0, else 2 range / 2^adc_bits; 0 when not quantised
  AxisNoiseParams noise() const;
};

struct SiteSpec {
  double latitude_deg = 48.08;  // UniBw Munich
  double heading_deg = 30.0;    // rig yaw, right-handed about Up (ccw seen from above), 0 = body x East
  double gravity_m_s2 = 0.0;    // 0: WGS84 normal gravity at the latitude
  // The temperature lives in ImuSpec::temperature; the JSON key site.temperature_c is an alias of
  // temperature.start_c.
};

// The sensor's temperature over the recording (the temp column), deg C, t in s from the start:
//   T(t) = start_c + warmup_delta_c (1 - exp(-t / warmup_tau_s))
//          + swing_c sin(2 pi t / swing_period_s + swing_phase_deg pi / 180)
//          + ramp_delta_c min(t / ramp_duration_s, 1)          (a linear ramp, then held)
// The errors' temperature terms use dT = T(t) - reference_c (the calibration temperature).
struct TemperatureProfile {
  double start_c = 22.0;
  double warmup_delta_c = 0.0;  // self-heating after power-on, reached with time constant tau
  double warmup_tau_s = 900.0;
  double swing_c = 0.0;  // amplitude of a periodic swing (air conditioning, oven)
  double swing_period_s = 1200.0;
  double swing_phase_deg = 0.0;
  double ramp_delta_c = 0.0;        // a linear ramp (climatic chamber) of this many K ...
  double ramp_duration_s = 3600.0;  // ... over this time, then held
  double reference_c = 22.0;
  double at(double t_s) const;  // exactly start_c when warmup_delta_c = swing_c = ramp_delta_c = 0
  bool constant() const { return warmup_delta_c == 0.0 && swing_c == 0.0 && ramp_delta_c == 0.0; }
  std::string describe() const;  // one line, for the metadata
};

struct ImuSpec {
  std::string sensor_id = "xsens-mti-g-710";
  double rate_hz = 200.0;
  SensorSpec gyro;
  SensorSpec accel;
  Eigen::Matrix3d g_sensitivity = Eigen::Matrix3d::Zero();  // G, rad/s per m/s^2
  SiteSpec site;
  TemperatureProfile temperature;
  std::string preset = "xsens-mti-g-710";  // the preset the spec started from (JSON key "preset")

  Calibration truth() const;         // the linear part (M, b, G at reference_c), as a calibration reports it
  bool has_nonlinear_terms() const;  // any scale_quadratic / bias_tempco / scale_tempco != 0
  double gravity() const;            // m/s^2
  Eigen::Vector3d earth_rate_enu() const;  // Omega [0, cos lat, sin lat], rad/s
};

// Table 5.1 of the thesis plus the terms it does not list (docs/imu-spec.md); the nonlinear and
// temperature terms are zero and the temperature constant 22 deg C. Preset "xsens-mti-g-710".
ImuSpec xsens_mti_g710();
// Table 5.1 plus low-cost-MEMS-class nonlinear, g-sensitivity and temperature terms and a warm-up
// profile (docs/imu-spec.md). Preset "xsens-mti-g-710-nonlinear".
ImuSpec xsens_mti_g710_nonlinear();
// A low-cost consumer MEMS part of the MPU-6050 / BMI-160 class (docs/imu-spec.md): 16-bit,
// +-250 deg/s and +-2 g, 131 LSB/(deg/s) and 16384 LSB/g, gyro bias up to 20 deg/s, scale errors up
// to 3 %, datasheet noise densities. Preset "mpu6050-class".
ImuSpec mpu6050_class();
// A preset by name; throws InputError listing imu_preset_names() on an unknown name.
ImuSpec imu_preset(const std::string& name);
std::vector<std::string> imu_preset_names();

// A preset + the overrides of a JSON file. The base is the file's "preset" key if present, else
// `preset` if non-empty, else xsens-mti-g-710; a file "preset" different from a non-empty `preset`
// is an error. Throws InputError "FILE: key 'gyro.bias_deg_per_h': ..." on unknown keys, wrong
// types or lengths, or implausible values.
ImuSpec load_imu_spec(const std::string& path, const std::string& preset = "");
// A "preset" key in `j` replaces `base` by that preset before the other keys apply.
ImuSpec imu_spec_from_json(const nlohmann::json& j, const std::string& source,
                           ImuSpec base = xsens_mti_g710());
// The full spec in the file's units (every key, so it can be edited and loaded back).
nlohmann::json imu_spec_to_json(const ImuSpec& spec);

}  // namespace imucal::host::sim
