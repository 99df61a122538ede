// A sensor's error model as a fitter's parameter vector, for the Ceres tests (calib_ceres_test.cpp)
// and its own check (error_model_test.cpp); templated so ceres::Jet runs through it. All-zero
// parameters mean identity: p = [E(9, row-major), b(3)], M = I + E (E = S + N of error_model.hpp),
//   measured = (I + E) x + b                                   (Eq. 2.11 in this parameterisation)
// Only tests used it, so it lives here rather than in common/include/imucal/error_model.hpp.
#pragma once

#include <cstddef>

namespace imucal {

inline constexpr std::size_t kSensorParams = 12;  // E (9) then b (3)

// Fitter form (Ceres-style functor body): measured = (I + E) x + b.
template <typename T>
inline void sensor_forward_params(const T* p, const T x[3], T y[3]) noexcept {
  for (int r = 0; r < 3; ++r) {
    y[r] = x[r] + p[3 * r + 0] * x[0] + p[3 * r + 1] * x[1] + p[3 * r + 2] * x[2] + p[9 + r];
  }
}

// Matrix M = I + E from a fitter parameter vector.
template <typename T>
inline void params_to_matrix(const T* p, T m[9]) noexcept {
  for (int i = 0; i < 9; ++i) m[i] = p[i] + ((i % 4 == 0) ? T(1) : T(0));
}

}  // namespace imucal
