// The noise-free output of the simulated IMU (sim/imu_spec.hpp), SI units, per axis i,
// dT = temp_c - spec.temperature.reference_c (K):
//   gyro_i  = [M_g w]_i + [G f]_i + b_g,i + bias_tempco_g,i dT + scale_tempco_g,i dT w_i +
//   scale_quadratic_g,i w_i^2 accel_i = [M_a f]_i           + b_a,i + bias_tempco_a,i dT + scale_tempco_a,i
//   dT f_i + scale_quadratic_a,i f_i^2
// w: true inertial rate in the body frame (rad/s), f: true specific force (m/s^2), temp_c: deg C.
// No noise, no quantisation, no clipping. The linear part is common/'s imucal::forward_classical
// (correction.hpp: imucal::sensor_forward per sensor, G f only when G is non-zero) on the spec's
// truth(); the other terms are added only when non-zero, so a linear spec gives exactly
// sensor_forward's bits.
#pragma once

#include "imucal/correction.hpp"
#include "sim/imu_spec.hpp"

namespace imucal::host::sim {

// The spec's terms unpacked once, for per-sample use.
class DeterministicErrors {
 public:
  explicit DeterministicErrors(const ImuSpec& spec);
  void output(const double w[3], const double f[3], double temp_c, double gyro_out[3],
              double accel_out[3]) const;

 private:
  struct Extra {  // the non-linear / temperature terms of one sensor
    bool any = false;
    double k2[3], bias_tc[3], scale_tc[3];
  };
  static Extra extra_of(const SensorSpec& s);
  static void add_extra(const Extra& e, const double x[3], double dT, double y[3]);

  ClassicalModel<double> linear_;  // M, b, G of the spec at reference_c
  double reference_c_;
  Extra gyro_, accel_;
};

void deterministic_output(const ImuSpec& spec, const double w[3], const double f[3], double temp_c,
                          double gyro_out[3], double accel_out[3]);

}  // namespace imucal::host::sim
