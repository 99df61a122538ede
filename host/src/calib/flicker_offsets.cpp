// Flicker offsets of windows against a reference window; see flicker_offsets.hpp.
#include "calib/flicker_offsets.hpp"

#include "calib/flicker_kernel.hpp"

namespace imucal::host::calib {

Eigen::MatrixXd flicker_offset_factors(const std::vector<double>& a, const std::vector<double>& b, double r0,
                                       double r1) {
  const auto n = static_cast<Eigen::Index>(a.size());
  const double krr = flicker_window_kernel(r0, r1, r0, r1);
  Eigen::VectorXd kr(n);
  for (Eigen::Index p = 0; p < n; ++p)
    kr(p) = flicker_window_kernel(a[std::size_t(p)], b[std::size_t(p)], r0, r1);
  Eigen::MatrixXd g(n, n);
  for (Eigen::Index p = 0; p < n; ++p)
    for (Eigen::Index q = p; q < n; ++q) {
      g(p, q) =
          flicker_window_kernel(a[std::size_t(p)], b[std::size_t(p)], a[std::size_t(q)], b[std::size_t(q)]) -
          kr(p) - kr(q) + krr;
      g(q, p) = g(p, q);
    }
  return g;
}

}  // namespace imucal::host::calib
