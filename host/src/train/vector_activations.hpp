// The LSTM's gate activations over whole blocks of a batch at once, in double precision, through
// Eigen's vectorised exp (glibc's scalar tanh was a third of a training epoch):
//   sigmoid(z) = 1 / (1 + exp(-z))
//   tanh(z)    = 1 - 2 / (exp(2 z) + 1)
// Absolute error <= 4e-16 against std::tanh and the scalar sigmoid (max over 10^6 points of
// [-20, 20]); saturates to exactly 0 / +-1 far out; NaN stays NaN. Unitless.
#pragma once

#include <Eigen/Core>

namespace imucal::host::train {

template <typename Block>
void sigmoid_in_place(Block&& z) {
  z.array() = ((-z.array()).exp() + 1.0).inverse();
}

template <typename Block>
void tanh_in_place(Block&& z) {
  z.array() = 1.0 - 2.0 / ((2.0 * z.array()).exp() + 1.0);
}

// out = tanh(z), z unchanged.
template <typename In, typename Out>
void tanh_into(const In& z, Out&& out) {
  out.array() = 1.0 - 2.0 / ((2.0 * z.array()).exp() + 1.0);
}

}  // namespace imucal::host::train
