// The sensor units of the host, once: their names (as recordings, flags and calibration files spell
// them) and the factors that take them to SI.
//   gyro   rad/s  (SI)
//          deg/s  x kDegToRad = pi / 180                      -> rad/s
//          counts raw ADC values, kept as counts (the calibration's M is then in counts per rad/s)
//   accel  m/s2   (SI, m/s^2)
//          g      x kStandardGravity = 9.80665 m/s^2 per g   -> m/s^2 (the definition of 1 g)
//          counts raw ADC values, kept as counts (M in counts per m/s^2)
// GyroUnit / AccelUnit are the blob's units codes (imucal::GyroUnits / AccelUnits of
// common/include/imucal/blob_layout.hpp): a name's index in kGyroUnitNames / kAccelUnitNames is
// its code. Reporting conversions: rad/s -> deg/h (x 180 / pi x 3600), m/s^2 -> ug (/ 9.80665e-6).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "imucal/blob_layout.hpp"

namespace imucal::host {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;                     // rad per deg
inline constexpr double kRadToDeg = 180.0 / kPi;                     // deg per rad
inline constexpr double kStandardGravity = 9.80665;                  // m/s^2 per g
inline constexpr double kDegPerHourPerRadPerS = kRadToDeg * 3600.0;  // (deg/h) per (rad/s)
// ug per m/s^2. Written as 1 / 9.80665e-6 (not 1e6 / kStandardGravity, which is 1 ulp larger) so
// the evaluation's figures stay bit for bit what they were; the assert ties it to kStandardGravity.
inline constexpr double kUgPerMPerS2 = 1.0 / 9.80665e-6;
static_assert(kUgPerMPerS2 * kStandardGravity > 1e6 - 1e-6 && kUgPerMPerS2 * kStandardGravity < 1e6 + 1e-6,
              "kUgPerMPerS2 must be 1e6 / kStandardGravity");

using GyroUnit = imucal::GyroUnits;    // kRadPerS, kDegPerS, kCounts
using AccelUnit = imucal::AccelUnits;  // kMPerS2, kG, kCounts

inline constexpr std::array<const char*, 3> kGyroUnitNames = {"rad/s", "deg/s", "counts"};  // by code
inline constexpr std::array<const char*, 3> kAccelUnitNames = {"m/s2", "g", "counts"};      // by code

// The name of a unit ("?" for a code outside the table).
std::string unit_name(GyroUnit u);
std::string unit_name(AccelUnit u);
// The unit of a name; nullopt when the name is none of the table's.
std::optional<GyroUnit> gyro_unit_from_name(const std::string& name);
std::optional<AccelUnit> accel_unit_from_name(const std::string& name);
// The table's names for a message: "rad/s, deg/s or counts", "m/s2, g or counts".
std::string gyro_unit_names_text();
std::string accel_unit_names_text();

// The factor that takes a value in `u` to SI: 1 (rad/s, m/s2), kDegToRad (deg/s),
// kStandardGravity (g). Counts have no SI factor: 1, they are kept as counts.
double si_factor(GyroUnit u);
double si_factor(AccelUnit u);
// The units a value read in `u` is held in after si_factor: counts stay counts, the rest is SI.
GyroUnit held_unit(GyroUnit u);
AccelUnit held_unit(AccelUnit u);

}  // namespace imucal::host
