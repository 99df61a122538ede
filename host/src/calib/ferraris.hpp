// Ferraris et al. 1995 ("Procedure for effortless in-field calibration of three-axial rate gyro and
// accelerometers"), closed form, as the imucal Python package computes it (mad-lab-fau/imucal,
// FerrarisCalibration.compute), mapped to our model (error_model.hpp):
//   static sections a_p / a_a (axis a along +g / -g): means U_p, U_a (columns x, y, z)
//     accel  M_a = (U_p - U_a) / (2 g)                 (= K_a R_a of the peer)
//            b_a,i = (U_p + U_a)_ii / 2                (each axis from its own pair)
//     gyro   b_g = mean of all static samples (sample-weighted; the Earth's rate ignored unless a
//            latitude is given, FerrarisOptions::latitude_deg)
//            G   = (V_p - V_a) / (2 g)                 (V: gyro means; = K_ga, per m/s^2)
//   rotation sections a_rot (a known angle theta about axis a, rad; e.g. -2 pi):
//            W_:,a = (1 / rate) sum_k (y_k - b_g - G f_k),  f_k = M_a^-1 (u_k - b_a)
//            M_g = W / theta                           (= K_g R_g of the peer)
//            A rotation whose t steps by more than 1.5 periods (dropped samples) is integrated
//            over t instead: sum_k w_k (y_k - b_g - G f_k), w_k the time sample k stands for
//            (trapezoid), and said in a note (kFerrarisGapNote). The rate only sets T = 1 / rate.
//            A gap longer than kFerrarisLongestGap of the turn's duration is refused (too much of
//            the turn to interpolate across). Without --rate or rate_hz metadata the rate is
//            1 / the median step of t (dropped samples do not lower it).
// Plausibility (InputError): in SI (accel m/s2, gyro rad/s) every diagonal of M_a and M_g must lie
// in [kFerrarisScaleLow, kFerrarisScaleHigh] = [0.8, 1.25] (a real sensor's scale error is a few
// %): a g-scaled accel gives ~0.102, a deg/s gyro ~57.3 (180 / pi), a nominal sensitivity of
// another range 0.5 or 2, --rotation-deg -720 for one turn 0.5; the message names --accel-units /
// --gyro-units (or the counts-per flag when one was given).
// measured gyro = M_g w + G f + b_g, accel = M_a f + b_a, in the recording's units (counts: M per
// rad/s or per m/s^2). Section names: x_p x_a y_p y_a z_p z_a x_rot y_rot z_rot (the peer's) or
// x_up x_down ... and rot_x... (ours).
// The 1-sigma of every parameter (quality.<sensor>.sigma, noise only) is propagated from the section
// means' white + flicker (+ K) noise: calib/ferraris_sigma.hpp.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host::calib {

using Sections = std::map<std::string, std::pair<std::size_t, std::size_t>>;  // name -> rows [begin, end)

// Runs of equal labels of the `label` column (peer names x_p..z_rot or ours), mapped to the peer's names.
Sections sections_from_labels(const Recording& rec);
// {"x_p": {"start": 540, "end": 1271}, ...} (0-based rows, end exclusive), InputError naming the file.
Sections read_section_list(const std::string& path);

struct FerrarisOptions {
  double gravity = 9.81;            // m/s^2 (the peer's default)
  double rotation_rad = -2 * M_PI;  // the known angle of each rotation section
  double rate_hz = 0.0;             // 0: metadata rate_hz, else from t
  // The bias's rate random walk K in the 1-sigma (calib/ferraris_sigma.hpp), recording units/sqrt(s);
  // 0: not modelled.
  double gyro_random_walk = 0.0, accel_random_walk = 0.0;
  // The Earth's vertical rate Omega sin(lat), removed where it is known (calib/ferraris_earth_rate.hpp);
  // unset: ignored, as the peer does. Needs the gyro in rad/s.
  std::optional<double> latitude_deg;
  // The flicker level c per axis and its 1-sigma from a long static run (calibrate --noise-from:
  // (2 ln2 / pi) B^2), recording units^2; an axis at 0 takes c from the static sections.
  Eigen::Vector3d gyro_flicker_floor = Eigen::Vector3d::Zero(),
                  gyro_flicker_floor_sigma = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_flicker_floor = Eigen::Vector3d::Zero(),
                  accel_flicker_floor_sigma = Eigen::Vector3d::Zero();
};

// The prefix of the quality note naming the rotations integrated over gaps in t (calibrate prints it).
inline constexpr const char* kFerrarisGapNote = "turn with gaps in t: ";
inline constexpr double kFerrarisLongestGap = 0.05;                          // of a turn's duration
inline constexpr double kFerrarisScaleLow = 0.8, kFerrarisScaleHigh = 1.25;  // SI diagonal accepted

// InputError naming the file and the missing sections ("no y_a section: add a pose with -Y up").
Calibration calibrate_ferraris(const Recording& rec, const Sections& sections, const FerrarisOptions& opt);

}  // namespace imucal::host::calib
