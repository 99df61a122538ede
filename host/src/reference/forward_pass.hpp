// The host's double-precision forward pass over a Model: the same per-sample path as the target
// runtime (imucal::correct_sample of common/correction.hpp, the same templated kernels), run in
// double with libm activations. The reference the float runtime is held to (tests/hil/
// nn_parity_test.cpp), and the forward pass a trainer can check itself against.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "imucal/correction.hpp"
#include "imucal/model.hpp"

namespace imucal::host {

struct Sample7 {
  double gyro[3];
  double accel[3];
  double temp;  // NaN when absent
};

class ForwardPass {
 public:
  // Throws InputError when the model's matrices are singular or its network is inconsistent.
  explicit ForwardPass(const Model& m);

  // One sample: corrected gyro/accel out, IMUCAL_SAMPLE_* flags returned. Same semantics as
  // imucal::Runtime::correct (flags, NaN outputs, state untouched by a flagged sample).
  std::uint32_t correct(const Sample7& in, double gyro_out[3], double accel_out[3]);

  // Zeroes the LSTM state (h, c), as Runtime::reset().
  void reset();

 private:
  CorrectionParams<double> cal_{};
  SampleLimits<double> limits_{};
  nn::NetworkParams<double> net_{};
  std::vector<double> weights_;
  std::unique_ptr<nn::NetworkState<double>> state_;
};

}  // namespace imucal::host
