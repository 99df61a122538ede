#include "calib/ferraris_sigma.hpp"

#include <algorithm>
#include <cmath>

#include "calib/block_excess.hpp"
#include "calib/flicker_kernel.hpp"
#include "calib/random_walk_noise.hpp"

namespace imucal::host::calib {
namespace {

constexpr int kMeans = 6 * kFerrarisSections;
using Jacobian = Eigen::Matrix<double, kFerrarisParams, kMeans>;
using SectionCov = Eigen::Matrix<double, kFerrarisSections, kFerrarisSections>;

Jacobian jacobian(const FerrarisSections& s, double rate_hz, double gravity, double rotation_rad) {
  Jacobian j;
  for (int c = 0; c < 6; ++c) {
    for (int k = 0; k < kFerrarisSections; ++k) {
      const double x = s.mean(c, k), h = 1e-6 * std::max(1.0, std::abs(x));
      FerrarisSections lo = s, hi = s;
      lo.mean(c, k) = x - h;
      hi.mean(c, k) = x + h;
      j.col(c * kFerrarisSections + k) =
          (ferraris_param_vector(ferraris_closed_form(hi, rate_hz, gravity, rotation_rad)) -
           ferraris_param_vector(ferraris_closed_form(lo, rate_hz, gravity, rotation_rad))) /
          (2.0 * h);
    }
  }
  return j;
}

// The flicker covariance of the section means per unit c (see the header).
SectionCov flicker_per_c(const FerrarisSections& s) {
  SectionCov k;
  for (int a = 0; a < kFerrarisSections; ++a)
    for (int b = 0; b < kFerrarisSections; ++b)
      k(a, b) = flicker_window_kernel(s.t_start[a], s.t_end[a], s.t_start[b], s.t_end[b]);
  double n = 0.0;
  for (int a = 0; a < 6; ++a) n += s.samples[std::size_t(a)];
  Eigen::Matrix<double, kFerrarisSections, 1> u = Eigen::Matrix<double, kFerrarisSections, 1>::Zero();
  for (int a = 0; a < 6; ++a) u(a) = s.samples[std::size_t(a)] / n;
  const double kbar = u.dot(k * u);  // the static mean's own k: its variance is then c
  return SectionCov::Ones() + (k - SectionCov::Constant(kbar)) / (2.0 * std::log(2.0));
}

SectionCov walk_per_k2(const FerrarisSections& s) {
  SectionCov w;
  for (int a = 0; a < kFerrarisSections; ++a)
    for (int b = 0; b < kFerrarisSections; ++b)
      w(a, b) = walk_window_cov(s.t_start[a], s.t_end[a], s.t_start[b], s.t_end[b]);
  return w;
}

}  // namespace

FerrarisNoise ferraris_noise(const std::array<const std::vector<double>*, 6>& channels,
                             const std::array<std::pair<std::size_t, std::size_t>, 6>& static_rows) {
  FerrarisNoise n{};
  for (int c = 0; c < 6; ++c) {
    const std::vector<double>& x = *channels[static_cast<std::size_t>(c)];
    double d2 = 0.0, pairs = 0.0;
    std::vector<double> excess;
    for (const auto& [b, e] : static_rows) {
      for (std::size_t k = b; k + 1 < e; ++k) d2 += (x[k + 1] - x[k]) * (x[k + 1] - x[k]);
      pairs += e > b ? double(e - b - 1) : 0.0;
      if (e - b >= 40) excess.push_back(block_excess(x, b, e));
    }
    FerrarisChannelNoise& ch = n[static_cast<std::size_t>(c)];
    ch.white = pairs > 0.0 ? d2 / (2.0 * pairs) : 0.0;
    if (!excess.empty()) {
      double mean = 0.0;
      for (double e : excess) mean += e / double(excess.size());
      ch.flicker_c = std::max(0.0, mean);
      if (excess.size() >= 2) {
        double ss = 0.0;
        for (double e : excess) ss += (e - mean) * (e - mean);
        ch.flicker_c_sigma = std::sqrt(ss / (double(excess.size()) * double(excess.size() - 1)));
      }
    }
  }
  return n;
}

FerrarisSigma ferraris_sigma(const FerrarisSections& s, const FerrarisNoise& noise, double rate_hz,
                             double gravity, double rotation_rad) {
  const Jacobian j = jacobian(s, rate_hz, gravity, rotation_rad);
  const SectionCov flicker = flicker_per_c(s), walk = walk_per_k2(s);
  FerrarisSigma out;
  out.sigma.setZero();
  out.sigma_white.setZero();
  for (int c = 0; c < 6; ++c) {
    const FerrarisChannelNoise& ch = noise[static_cast<std::size_t>(c)];
    SectionCov white = SectionCov::Zero();
    for (int k = 0; k < kFerrarisSections; ++k)
      white(k, k) = s.samples[k] > 0.0 ? ch.white / s.samples[k] : 0.0;
    const auto jc = j.middleCols<kFerrarisSections>(c * kFerrarisSections);
    for (int p = 0; p < kFerrarisParams; ++p) {
      const auto row = jc.row(p);
      const double w = (row * white * row.transpose()).value();
      const double rw = ch.random_walk * ch.random_walk * (row * walk * row.transpose()).value();
      const double f_raw = (row * flicker * row.transpose()).value();
      const double f = std::isfinite(f_raw) ? std::max(0.0, f_raw) : f_raw;  // a NaN reaches the caller
      out.sigma_white(p) += w;
      out.sigma(p) += w + rw + flicker_excess_with_level_error(w + rw, ch.flicker_c, ch.flicker_c_sigma, f);
    }
  }
  out.sigma = out.sigma.cwiseSqrt();
  out.sigma_white = out.sigma_white.cwiseSqrt();
  return out;
}

}  // namespace imucal::host::calib
