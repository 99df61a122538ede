// The Earth's vertical rate in the Ferraris sections (calib/ferraris.hpp), which the peer's closed
// form ignores: in a static section with body axis a along +g (x_p, ...) the gyro reads
// M_g Omega_v e_a on top of b and G f (Omega_v = Omega sin(lat), rad/s), along -g (x_a) -M_g Omega_v e_a;
// G = (V_p - V_a) / (2 g) then takes M_g Omega_v e_a / g into its column a, and a rotation section
// about a vertical axis turns by theta + u Omega_v T about it (T its length, u = +1 with the axis up,
// -1 down; the horizontal part averages out over the turn itself, not over the rests around it).
// Given the latitude:
//   static means    V_j -= s_j M_g Omega_v e_a(j)   (s_j = +1 for x_p, -1 for x_a; M_g from a first
//                   pass of the closed form, then the closed form again: the error left is second
//                   order, (M_g - M_g,1) Omega_v)
//   rotation angle  theta_a -> theta + u_a Omega_v T_a per column of M_g, u_a the sign of the
//                   section's mean specific force along its axis; refused (InputError) when that is
//                   not within 30 deg of vertical (a horizontal turn axis sees an Earth rate that
//                   depends on the unknown heading)
// What is left: the horizontal rate Omega cos(lat) in the static sections (it depends on the
// heading, unknown), in b_g and G's off-diagonal entries (at most Omega cos(lat) / g per entry), and
// through b_g in M_g: b_g's error times each turn's length over theta (noise-free simulated
// sessions, 10 s turns: up to 5e-5, 0.1-0.3 sigma); the rests in the turn sections add up to
// 2 s of it. The vertical part is taken along e_a, not the measured up (a tilt t leaves
// Omega_v sin t, 2e-6 rad/s at 2 deg).
// Units: rad/s (the gyro means must be in rad/s), s, m/s^2.
#pragma once

#include <string>

#include "calib/ferraris_closed_form.hpp"

namespace imucal::host::calib {

// The closed form with the vertical Earth rate removed (see the header); `where` names the
// recording in errors.
FerrarisParams ferraris_without_earth_rate(FerrarisSections s, double rate_hz, double gravity,
                                           double rotation_rad, double latitude_deg,
                                           const std::string& where);

}  // namespace imucal::host::calib
