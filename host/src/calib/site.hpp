// Where the calibration was recorded: local gravity g (m/s^2) and the Earth's rate.
//   g:  --gravity; else with --latitude the WGS84 normal gravity there (earth.hpp); else metadata
//       gravity_m_s2; else WGS84 at the metadata latitude; else the standard 9.80665 m/s^2
//   latitude: --latitude, else metadata latitude_deg, else unknown (no Earth rate)
//   Omega_v = Omega sin(lat), rad/s: the vertical Earth rate, along the measured up direction.
//   The horizontal part Omega cos(lat) depends on the unknown heading and is not modelled.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "io/units.hpp"

namespace imucal::host::calib {

struct Site {
  double gravity = kStandardGravity;        // m/s^2
  std::string gravity_source = "standard";  // "--gravity", "metadata", "WGS84 normal gravity", "standard"
  std::optional<double> latitude_deg;       // deg
  std::string latitude_source = "none";     // "--latitude", "metadata", "none"
  double earth_rate_vertical = 0.0;         // rad/s, 0 when the latitude is unknown
};

// Throws InputError naming the file on an unreadable or inconsistent metadata value.
Site resolve_site(std::optional<double> latitude_deg, std::optional<double> gravity_m_s2,
                  const std::vector<Recording>& recs);

}  // namespace imucal::host::calib
