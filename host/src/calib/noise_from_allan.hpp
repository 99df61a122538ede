// `calibrate --noise-from ALLAN.json`: the classical sigmas' noise inputs from an `imucal allan`
// run on a long static record of the same sensor (docs/allan.md), instead of copying them into
// --gyro-rate-random-walk, --gyro-flicker-tau-max and their accelerometer twins by hand.
// Per sensor (gx gy gz: gyro, ax ay az: accelerometer), over its axes with a fit:
//   K       the largest fitted noise.<axis>.random_walk.value (a pinned K counts 0: not modelled),
//           rad/s/sqrt(s) | m/s^2/sqrt(s)
//   tau_max the largest noise_fit.<axis>.flicker_band.end_s, s, when every fitted axis shows an end;
//           none (the default rule) when one of them does not (docs/calibration.md, session 14: 60
//           seeds of this rule put the lsq gyro bias in the band)
//   floor   per axis (2 ln2 / pi) B^2 from noise.<axis>.bias_instability.value, and its 1-sigma
//           2 (2 ln2 / pi) B sigma_B from .sigma (term_sigma.hpp), units^2: lsq's flicker level with
//           the band's end, instead of the few static segments' (0: an axis with B pinned, no
//           sigma, or no fit; its level is then measured as before); ferraris takes it with or
//           without an end (fit_floor: its sections' flicker level c, calib/ferraris_sigma.hpp)
// sensor_id: the allan run's recording's (written since allan states it); calibrate refuses a
// recording of another sensor and says when either side states none (not checked).
// The file must be an imucal.allan JSON in SI (its axes' `unit` rad/s and m/s^2); the recordings
// must then be held in SI too (calibrate_recordings.cpp checks).
#pragma once

#include <array>
#include <string>

namespace imucal::host::calib {

struct AllanSensorNoise {
  bool present = false;                          // the file has a fitted axis of this sensor
  double random_walk = 0.0;                      // K, SI units / sqrt(s)
  double band_end_s = 0.0;                       // 0: none
  std::array<double, 3> floor{}, floor_sigma{};  // per axis x y z, SI units^2 (0: none)
  // The same floors whether or not the band ends (ferraris takes them as the flicker level c).
  std::array<double, 3> fit_floor{}, fit_floor_sigma{};
  std::string note;  // what was taken, for the console ("gx gy gz: K ..., end ...")
};

struct AllanNoise {
  AllanSensorNoise gyro, accel;
  std::string sensor_id;  // the analysed recording's (the file's sensor_id); "" = not stated
};

// Throws InputError naming the file and the key on anything but an imucal.allan JSON with SI units.
AllanNoise read_allan_noise(const std::string& path);

}  // namespace imucal::host::calib
