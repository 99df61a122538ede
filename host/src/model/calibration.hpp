// A classical calibration on the host, in double precision, and its JSON file
// (`imucal.calibration`, version 1; see docs/interfaces.md):
//   measured = M * true + b            (accelerometer, Eq. 2.11)
//   measured = M * true + G * f + b    (gyroscope, Eq. 2.12; G the g-sensitivity, rad/s per m/s^2)
// M = I + S + N: S the scale-factor errors on the diagonal, N the off-diagonal non-orthogonality
// / misalignment / cross-coupling terms. Values are in the recording's units (`units`). The model
// in both directions is common/'s (model/classical_params.hpp hands a Calibration to it).
// Optional temperature terms (degree >= 1; common/include/imucal/temperature.hpp, JSON key
// "temperature": model/temperature_json.hpp): then M, b are the values at temperature.t_ref and
//   measured = b + beta(dT) + (M true [+ G f]) ./ (1 + kappa(dT)),  dT = clamp(T) - T_ref (deg C).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "imucal/model.hpp"

namespace imucal::host {

struct SensorCal {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();  // M
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();        // b
  std::string units;                                     // "rad/s", "deg/s", "m/s2", "g", "counts"
  double range = 0.0;  // |measured| at which the sensor saturates (0: unknown), same units

  Eigen::Vector3d scale_factor() const { return matrix.diagonal() - Eigen::Vector3d::Ones(); }
};

struct Calibration {
  SensorCal gyro{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), "rad/s", 0.0};
  SensorCal accel{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), "m/s2", 0.0};
  Eigen::Matrix3d g_sensitivity = Eigen::Matrix3d::Zero();  // G
  bool has_g_sensitivity = false;
  std::string sensor_id = "unknown";
  double rate_hz = 0.0;                  // sample rate of the recordings it was fitted on (0: unknown)
  TemperatureTerms<double> temperature;  // degree 0: none
  nlohmann::json quality = nlohmann::json::object();  // method, residuals, segments used, ...
};

nlohmann::json calibration_to_json(const Calibration& cal);
// [x, y, z] and [[row0], [row1], [row2]]: how every imucal JSON file writes vectors and matrices.
nlohmann::json vector3_json(const Eigen::Vector3d& v);
nlohmann::json matrix3_json(const Eigen::Matrix3d& m);
// Accepts `imucal.calibration` and `imucal.model` documents (the calibration part of the latter).
// Throws InputError naming `source` and the key on any defect.
Calibration calibration_from_json(const nlohmann::json& j, const std::string& source);
Calibration read_calibration(const std::string& path);
void write_calibration(const std::string& path, const Calibration& cal);  // atomic

// The float model the target loads (nn section empty), and back.
Model calibration_to_model(const Calibration& cal);
Calibration model_to_calibration(const Model& m);

}  // namespace imucal::host
