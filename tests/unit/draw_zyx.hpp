// Three random draws as a vector, one draw a statement: the order of a call's arguments is
// unspecified (gcc evaluates them right to left, clang left to right), so a test that wrote
// Vector3d(d(rng), d(rng), d(rng)) simulated different data on each compiler. z is drawn first,
// then y, then x: the order gcc gave the former one-line form, so gcc's data are unchanged.
#pragma once

#include <Eigen/Core>

namespace imucal::testing {

template <class Dist, class Rng>
Eigen::Vector3d draw_zyx(Dist& d, Rng& rng) {
  const double z = d(rng);
  const double y = d(rng);
  const double x = d(rng);
  return Eigen::Vector3d(x, y, z);
}

}  // namespace imucal::testing
