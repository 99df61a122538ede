// The rig motions of the thesis as truth tracks (motion.hpp). Hold times are multiplied by
// `duration_scale`; transitions and spin-up/down ramps are not (they are a few seconds each).
// Options of one scenario only (ScenarioOptions) are refused by the others.
//   six-position   SPST (Eq. 3.1/3.2): z_up, z_down, x_up, x_down, y_up, y_down, 120 s each, with
//                  smooth tips (4-6 s) between them; rig heading throughout
//   rate-test      angle rate test (Eq. 3.3): for axis x, y, z: that axis up; rest 60 s; smooth 5 s
//                  spin-up to -1 rad/s about Up, 90 s hold (rot_<axis>_cw); spin-down; rest 60 s;
//                  +1 rad/s hold 90 s (rot_<axis>_ccw); spin-down; rest 60 s. Rests labelled <axis>_up
//   step-rates     <a> up (up_axis, default z); constant rates about Up, default 60 levels
//                  linspace(-1, 1, 60) rad/s (step_rates), 120 s each (thesis 5.3.4), 5 s spin-up,
//                  2 s smooth ramps between, 5 s spin-down; 10 s <a>_up rests at both ends; holds
//                  labelled rot_<a>_cw (rate < 0) / rot_<a>_ccw (rate > 0) / <a>_up (rate 0), the
//                  rate in true_g<a>
//   dynamic        10 s z_up rest; 420 s of sinusoidal body rates (three per axis, 0.03-2.3 Hz,
//                  up to ~1.5 rad/s) and ENU linear accelerations (two per axis, 0.1-3.1 Hz, up to
//                  ~2 m/s^2), faded in/out over 5 s; 10 s unlabelled rest (thesis 5.3.2).
//                  motion_seed 0: the fixed motion below; another seed draws each term's
//                  frequency within the same band, its amplitude within the same range and its
//                  phase in [0, 2 pi) (dynamic_motion()); motion_amplitude scales all amplitudes
//   heading-steps  z up; heading = rig heading + 0, 10, ..., 360 deg, each held 120 s, 3 s smooth
//                  turns between (thesis 5.5.2); holds labelled z_up
//   static         one z_up hold of `duration_s` (default 3600 s), for Allan analysis
//   ferraris       Ferraris et al. 1995 (calib/ferraris.hpp): z_up, z_down, x_up, x_down, y_up, y_down,
//                  30 s each, smooth tips between; after each +axis pose, still with that axis up, a
//                  smooth -360 deg turn about Up in 8 s with 1 s at rest on each side, the 10 s
//                  labelled rot_<axis> (what `calibrate --method ferraris` reads as <axis>_rot)
// Bench options (ScenarioOptions, off by default):
//   rate_dither        each labelled rate hold at w runs at w (1 + d sq(f t)) (rate-test, step-rates)
//   tilt_rate_deg_s    every pose change is a slow tilt at that rate (six-position, rate-test)
//   horizontal_table   rate-test with the table axis horizontal: axis x and y spin in the z_up pose,
//                      z in the x_up pose, each about that body axis (horizontal, at the rig heading);
//                      the same rate pattern and labels (rot_<a>_cw/ccw), rests labelled with the
//                      pose (z_up, z_up, x_up); after the spin-down the rig tips back to the pose
//                      (the spins end at an arbitrary roll) before the closing rest
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/imu_spec.hpp"
#include "sim/motion.hpp"

namespace imucal::host::sim {

inline constexpr double kFerrarisTurnRad = -2.0 * 3.14159265358979323846;  // the ferraris scenario's turns

struct ScenarioOptions {
  double duration_scale = 1.0;  // multiplies hold times (not transitions)
  double duration_s = 0.0;      // `static` only: hold length, 0 = 3600 s
  bool noise = true;            // false: deterministic errors only, no quantisation (simulate())
  std::vector<double>
      step_rates;                 // `step-rates` only: levels in rad/s, in order; empty = linspace(-1, 1, 60)
  char up_axis = 'z';             // `step-rates` only: the body axis pointing up ('x', 'y', 'z')
  std::uint64_t motion_seed = 0;  // `dynamic` only: 0 = default_dynamic_motion(), else dynamic_motion(seed)
  double motion_amplitude = 1.0;  // `dynamic` only: scales body rates and linear accelerations, (0, 10]
  // Bench imperfections of a cheap rig (docs/imu-spec.md "Bench imperfections"); all off by default,
  // and then the output is byte for byte what it was without them.
  double rate_dither = 0.0;       // rate-test / step-rates: servo dither of each rate hold, fraction of
                                  // its rate (square wave, dithered_hold()), [0, 0.2]
  double rate_dither_hz = 4.0;    // the dither's frequency, Hz, (0, rate_hz / 4]
  double tilt_rate_deg_s = 0.0;   // six-position / rate-test: pose changes as slow tilts at this rate,
                                  // deg/s (0 = the smooth 2 s + 4 s per 180 deg tips), (0, 90]
  bool horizontal_table = false;  // rate-test: the table axis is horizontal; see scenarios.hpp header
  // Recording defects (simulate.hpp): written file only, the truth is unchanged.
  bool write_time = true;      // false: no t column (rate_hz stays in the metadata); counter written
  double drop_fraction = 0.0;  // each sample dropped with this probability, [0, 0.5]; counter written
  std::vector<std::pair<double, double>> drop_gaps;  // (start s, length s): samples with t in
                                                     // [start, start + length) dropped; counter written
  std::uint64_t drop_seed = 0;  // the drop stream's seed (0: derived from the noise seed)
  // The sensor's low-pass (sensor_filter.hpp), every scenario: -3 dB bandwidth in Hz, 0 = none;
  // applied to signal + noise before quantisation, 0 < F < rate_hz / 2.
  double sensor_filter_hz = 0.0;
  bool writes_counter() const { return !write_time || drop_fraction > 0.0 || !drop_gaps.empty(); }
};

std::vector<std::string> scenario_names();
std::string scenario_summary(const std::string& name);  // one line, for --help

// Throws InputError on an unknown name or an option the scenario does not take.
TruthTrack scenario_truth(const ImuSpec& spec, const std::string& name, const ScenarioOptions& options);
TruthTrack scenario_truth(const ImuSpec& spec, const std::string& name, double duration_scale,
                          double duration_s);
// The same samples, in the same order, handed to `sink` one by one as they are made (nothing kept:
// the memory does not grow with the duration). Same refusals as scenario_truth.
void scenario_stream(const ImuSpec& spec, const std::string& name, const ScenarioOptions& options,
                     const TruthSink& sink);
// scenario_truth(...).size(), counted without making a sample (cheap at any duration).
std::size_t scenario_samples(const ImuSpec& spec, const std::string& name, const ScenarioOptions& options);

// from + (to - from) i / (count - 1), i = 0..count-1 (count >= 1; {from} for count 1).
std::vector<double> linspace(double from, double to, int count);
// Step-rates levels, rad/s (also written to the metadata): the default linspace(-1, 1, 60), or
// options.step_rates when given.
std::vector<double> step_rate_levels();
std::vector<double> step_rate_levels(const ScenarioOptions& options);
DynamicMotion default_dynamic_motion();
// seed 0: default_dynamic_motion() scaled by amplitude (exactly it for amplitude 1); otherwise
// the same terms with frequencies, amplitudes and phases drawn from the seed (deterministic).
DynamicMotion dynamic_motion(std::uint64_t seed, double amplitude = 1.0);

}  // namespace imucal::host::sim
