#include "calib/block_excess.hpp"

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

}  // namespace imucal::host::calib
