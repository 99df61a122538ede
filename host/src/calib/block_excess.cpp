#include "calib/block_excess.hpp"

#include <algorithm>

namespace imucal::host::calib {

double block_excess(const std::vector<double>& x, std::size_t begin, std::size_t end) {
  const std::size_t n = end - begin;
  if (n < 40 || end > x.size()) return 0.0;
  const std::size_t b = n / 4;
  double m[4];
  for (int i = 0; i < 4; ++i) {
    double s = 0.0;
    for (std::size_t k = 0; k < b; ++k) s += x[begin + std::size_t(i) * b + k];
    m[i] = s / double(b);
  }
  double avar = 0.0;
  for (int i = 0; i < 3; ++i) avar += (m[i + 1] - m[i]) * (m[i + 1] - m[i]);
  avar /= 6.0;
  double d2 = 0.0;
  for (std::size_t k = begin; k + 1 < end; ++k) d2 += (x[k + 1] - x[k]) * (x[k + 1] - x[k]);
  d2 /= 2.0 * double(n - 1);
  return avar - d2 / double(b);
}

double pooled_block_excess(const std::vector<double>& x,
                           const std::vector<std::pair<std::size_t, std::size_t>>& slices) {
  struct Slice {
    double excess, white;  // e_s and d_s^2 / b_s
  };
  std::vector<Slice> v;
  double plain = 0.0;
  for (const auto& [begin, end] : slices) {
    if (end <= begin || end - begin < 40 || end > x.size()) continue;
    const std::size_t n = end - begin, b = n / 4;
    double d2 = 0.0;
    for (std::size_t k = begin; k + 1 < end; ++k) d2 += (x[k + 1] - x[k]) * (x[k + 1] - x[k]);
    d2 /= 2.0 * double(n - 1);
    v.push_back({block_excess(x, begin, end), d2 / double(b)});
    plain += v.back().excess;
  }
  if (v.empty()) return 0.0;
  const double c = std::max(0.0, plain / double(v.size()));
  double sw = 0.0, swe = 0.0;
  for (const auto& s : v) {
    const double a = s.white + c;
    if (!(a > 0.0)) continue;
    const double w = 1.0 / (a * a);
    sw += w;
    swe += w * s.excess;
  }
  return sw > 0.0 ? swe / sw : 0.0;
}

}  // namespace imucal::host::calib
