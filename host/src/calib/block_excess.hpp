// The variance of a segment mean beyond white noise, from one column slice x[begin, end) of
// n >= 40 samples at a constant input, cut into 4 blocks of b = n / 4 samples (means m_1..m_4):
//   A = sum_i (m_i+1 - m_i)^2 / 6          the Allan variance at tau = b samples
//   d^2 = sum_k (x_k+1 - x_k)^2 / (2 (n - 1))  the Allan variance at one sample (white level)
//   excess = A - d^2 / b                    (not clipped at 0: pooled by the caller); 0 when n < 40
// Units: the column's, squared (see correlated_noise.hpp for why it is the pose mean's excess).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace imucal::host::calib {

double block_excess(const std::vector<double>& x, std::size_t begin, std::size_t end);

// The excess pooled over several slices [begin, end) of one column (static segments of one
// recording, the same slow noise): each slice's excess e_s weighted by the inverse variance of its
// Allan estimate (3 differences of block means: var ~ 2 A_s^2 / 3, A_s = d_s^2 / b_s + c), c from
// an unweighted first pass (>= 0), then sum w_s e_s / sum w_s, not clipped. A single slice's
// excess rests on 3 differences (chi-squared, 3 dof: a 1-sigma of 82 %): pooling keeps the sigma
// it feeds from scattering (heavy tails in z). Slices of fewer than 40 samples are skipped; none: 0.
double pooled_block_excess(const std::vector<double>& x,
                           const std::vector<std::pair<std::size_t, std::size_t>>& slices);

}  // namespace imucal::host::calib
