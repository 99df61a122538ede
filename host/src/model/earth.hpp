// Earth constants for calibration and simulation (WGS84).
//   Earth rotation rate          Omega = 7.2921150e-5 rad/s (15.041 deg/h)
//   in the local ENU frame:      omega_ie^n = Omega * [0, cos(lat), sin(lat)]
//   normal gravity (Somigliana): g(lat) = g_e (1 + k sin^2 lat) / sqrt(1 - e^2 sin^2 lat), m/s^2
// At 48 deg latitude the vertical component Omega sin(lat) is 11.2 deg/h and g = 9.8089 m/s^2.
// kPi, kDegToRad and kStandardGravity (the standard 9.80665 m/s^2) come with io/units.hpp.
#pragma once

#include <cmath>

#include "io/units.hpp"

namespace imucal::host {

inline constexpr double kEarthRateRadPerS = 7.2921150e-5;

inline double normal_gravity(double latitude_deg) {
  const double ge = 9.7803253359;  // equatorial normal gravity, m/s^2
  const double k = 0.00193185265241;
  const double e2 = 0.00669437999013;
  const double s = std::sin(latitude_deg * kDegToRad);
  return ge * (1.0 + k * s * s) / std::sqrt(1.0 - e2 * s * s);
}

// Vertical (up) component of the Earth's rate at a latitude, rad/s.
inline double earth_rate_vertical(double latitude_deg) {
  return kEarthRateRadPerS * std::sin(latitude_deg * kDegToRad);
}

}  // namespace imucal::host
