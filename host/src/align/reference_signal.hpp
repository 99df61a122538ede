// The reference's rate signal as a function of its own time tau (s since its first stamp), for the
// clock fit: v(tau) and dv/dtau from cubic splines (cubic_spline.hpp) of the samples.
//   rate, quaternion: v = the spline of the 3 rate channels (rad/s), dv = its derivative (rad/s^2)
//   quaternion:       v = 2 Im(q^* q') / |q|^2 (body rate, rad/s), dv = 2 Im(q^* q'') / |q|^2 (the
//                     real part q'^* q' drops out), q the spline of the 4 components
//   angle:            v = d angle / dtau (1 channel, rad/s), dv = d2 angle / dtau2 (rad/s^2)
// covered(tau): tau at least 4 samples inside both ends (the natural spline's end error), and no gap there (a
// step above 5 median steps), where the spline is an interpolation and not a bridge.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "align/cubic_spline.hpp"
#include "align/reference_series.hpp"

namespace imucal::host::align {

class ReferenceSignal {
 public:
  // margin_s: also keep this far (s) from both ends (a smoothed signal's one-sided kernel).
  explicit ReferenceSignal(const ReferenceSeries& ref, double margin_s = 0.0);
  int dims() const { return dims_; }  // 3 (rate, quaternion) or 1 (angle)
  bool covered(double tau, std::size_t& hint) const;
  // v and dv at tau (hint from covered() or a previous call).
  void eval(double tau, std::size_t& hint, Eigen::Vector3d& v, Eigen::Vector3d& dv) const;
  // |v| at each reference sample (rad/s), for the coarse correlation.
  std::vector<double> sample_norms() const;
  const std::vector<double>& times() const { return spline_.knots(); }

 private:
  CubicSpline spline_;
  int dims_;
  bool quaternion_;
  double max_step_;
  double margin_;
};

}  // namespace imucal::host::align
