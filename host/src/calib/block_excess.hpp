// The variance of a segment mean beyond white noise, from one column slice x[begin, end) of
// n >= 40 samples at a constant input, cut into 4 blocks of b = n / 4 samples (means m_1..m_4):
//   A = sum_i (m_i+1 - m_i)^2 / 6          the Allan variance at tau = b samples
//   d^2 = sum_k (x_k+1 - x_k)^2 / (2 (n - 1))  the Allan variance at one sample (white level)
//   excess = A - d^2 / b                    (not clipped at 0: pooled by the caller); 0 when n < 40
// Units: the column's, squared (see correlated_noise.hpp for why it is the pose mean's excess).
#pragma once

#include <cstddef>
#include <vector>

namespace imucal::host::calib {

double block_excess(const std::vector<double>& x, std::size_t begin, std::size_t end);

}  // namespace imucal::host::calib
