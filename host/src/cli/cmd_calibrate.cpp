// `imucal calibrate --method six-position|rate-test|lsq -i IN.csv [-i IN2.csv ...] -o CAL.json
//   [--latitude DEG] [--gravity M_S2] [--rate-ref RAD_S] [--segments auto|label]`
// Classical calibration (thesis 3.1-3.3, see calib/calibrate.hpp and docs/calibration.md).
// `--method multi-position` (calib/multi_position.hpp, Tedaldi 2014: static poses + motions, no
// turntable) and `--method ferraris` (calib/ferraris.hpp: six static sections + three known
// rotations) calibrate real recordings of any `--format` (io/readers/read_recording.hpp):
//   the input flags of cli/input_flags.hpp (--format, --acc/--gyro, --rate, --gyro-units,
//   --accel-units, --gyro-counts-per-deg-s, --accel-counts-per-g, --column-names), which every
//   method reads through; --init-static S (multi-position; default: the file's metadata)  --rotation-deg DEG
//   --sections FILE.json (ferraris)
// See docs/real-data-calibration.md. The output is written atomically and only on success.
// The work is calib/calibrate_recordings.hpp; this file maps the flags onto its request.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "calib/calibrate_recordings.hpp"
#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/std_streams.hpp"
#include "io/readers/read_recording.hpp"
#include "model/calibration.hpp"

namespace imucal::host {
namespace {

// Most flags bind straight to the request; the four optional numbers are copied in when given.
struct CalibrateArgs {
  calib::CalibrateRequest req;
  InputFlags input;
  double latitude = 0.0, gravity = 0.0, init_static = 0.0;
  CLI::Option* latitude_opt = nullptr;
  CLI::Option* gravity_opt = nullptr;
  CLI::Option* init_static_opt = nullptr;
  double temp_ref = 0.0;
  CLI::Option* temp_ref_opt = nullptr;
  double gyro_range = 0.0, accel_range = 0.0;
  CLI::Option* gyro_range_opt = nullptr;
  CLI::Option* accel_range_opt = nullptr;
};

calib::CalibrateRequest request_from(const CalibrateArgs& a) {
  calib::CalibrateRequest r = a.req;
  if (*a.latitude_opt) r.latitude_deg = a.latitude;
  if (*a.gravity_opt) r.gravity_m_s2 = a.gravity;
  r.format = a.input.format;
  for (std::string& in : r.inputs) in = stdin_path(in);  // - reads stdin
  r.read = read_options(a.input);
  if (a.input.rate_given()) r.rate_hz = a.input.rate;
  if (*a.init_static_opt) r.init_static_s = a.init_static;
  if (*a.temp_ref_opt) r.temp_ref_c = a.temp_ref;
  if (*a.gyro_range_opt) r.gyro_range = a.gyro_range;
  if (*a.accel_range_opt) r.accel_range = a.accel_range;
  return r;
}

void run_calibrate(const CalibrateArgs& a) {
  const calib::CalibrateOutcome out = calib::calibrate_recordings(request_from(a));
  write_calibration(a.req.output, out.calibration);
  std::fputs(out.summary.c_str(), stdout);
}

}  // namespace

void register_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Classical calibration (six-position Eq. 3.1/3.2, rate test Eq. 3.3, least squares Eq. 3.10) of the\n"
      "gyro and accelerometer: writes M and b (measured = M true + b) and quality to CAL.json.\n"
      "Without a turntable: multi-position (Tedaldi 2014, static poses by hand) and ferraris (six\n"
      "static sections + three known rotations, with the gyro g-sensitivity G).\n"
      "With truth columns (imucal truth / align, or simulated): holds, the structured model (bias, M,\n"
      "quadratic scale, G, temperature polynomials) fitted on the means of rate holds; a six-position\n"
      "recording with truth among the -i files observes G and the accelerometer jointly with them.");
  cmd->add_option("--method", args->req.method,
                  "six-position | rate-test | lsq | multi-position | ferraris | holds")
      ->required()
      ->check(CLI::IsMember({"six-position", "rate-test", "lsq", "multi-position", "ferraris", "holds"}));
  cmd->add_option("-i,--input", args->req.inputs,
                  "recording; repeat for several files (not with --format imutk); - reads stdin");
  cmd->add_option("-o,--output", args->req.output, "calibration JSON to write")->required();
  args->latitude_opt = cmd->add_option("--latitude", args->latitude,
                                       "site latitude, deg: models the vertical Earth rate and WGS84 gravity "
                                       "(ferraris: removes the vertical Earth rate; default: metadata "
                                       "latitude_deg, else none)")
                           ->check(checks::in_range(-90.0, 90.0));
  args->gravity_opt =
      cmd->add_option("--gravity", args->gravity,
                      "local gravity, m/s^2 (default: metadata gravity_m_s2, else WGS84 at the "
                      "latitude, else 9.80665)")
          ->check(checks::positive());
  cmd->add_option("--rate-ref", args->req.rate_ref_rad_s, "turntable rate reference K, rad/s (default 1)")
      ->check(checks::positive());
  cmd->add_option("--rate-tolerance", args->req.rate_tolerance,
                  "classical: each rotation's bias-corrected rate must be within this fraction of K\n"
                  "(dimensionless, default 0.05; raise it for a gyro whose scale error is larger)")
      ->check(checks::in_range(0.0, 1.0));
  cmd->add_option("--gyro-rate-random-walk", args->req.gyro_rate_random_walk,
                  "six-position, rate-test, lsq, ferraris sigmas: the gyro bias's rate random walk K (imucal "
                  "allan's K of\n"
                  "a long static run), rad/s/sqrt(s) or counts/sqrt(s); default 0: not in the sigmas")
      ->check(checks::non_negative());
  cmd->add_option("--accel-rate-random-walk", args->req.accel_rate_random_walk,
                  "the same for the accelerometer, m/s^2/sqrt(s) or counts/sqrt(s)")
      ->check(checks::non_negative());
  cmd->add_option("--gyro-flicker-tau-max", args->req.gyro_flicker_tau_max_s,
                  "lsq sigmas: where the gyro's flicker (bias instability) band ends, s: its longest\n"
                  "correlation time, where a long static run's Allan deviation, rate random walk aside,\n"
                  "has fallen to 0.81 of its flat floor; then the bias sigma covers the flicker too.\n"
                  "imucal allan on a static record 50-100x longer finds it: give its\n"
                  "noise_fit.<axis>.flicker_band.end_s, the largest of the three axes.\n"
                  "Too short a value makes the sigmas too small: when unsure, give the longer one.\n"
                  "Default 0: unbounded, the bias sigma takes a rule that does not know the band: 1.5x\n"
                  "wide for a band ending near 100 s, too narrow for one near 1,000 s (docs/calibration.md)")
      ->check(checks::non_negative());
  cmd->add_option("--accel-flicker-tau-max", args->req.accel_flicker_tau_max_s,
                  "the same for the accelerometer, s")
      ->check(checks::non_negative());
  cmd->add_option(
      "--noise-from", args->req.noise_from,
      "six-position, rate-test, lsq, ferraris sigmas: take the four above from an imucal allan JSON of a\n"
      "long static run of this sensor (SI): per sensor the largest fitted K, and (lsq) the\n"
      "largest flicker_band.end_s when every axis shows one (else the default rule), with\n"
      "each axis' flicker floor from its B and B's sigma (not the few static segments'; ferraris\n"
      "takes K and the floors, with or without an end); the recordings must be in SI and of\n"
      "the allan run's sensor_id; refused beside the four flags (docs/calibration.md)");
  cmd->add_option(
         "--segments", args->req.segments,
         "auto (detect, even when labels exist) | label (the label column); default: label if present")
      ->check(CLI::IsMember({"auto", "label"}));
  add_input_flags(cmd, args->input,
                  "sample rate, Hz (formats without time: imucal, column, a csv without t;\n"
                  "ferraris' rate; overrides the file's)");
  args->init_static_opt =
      cmd->add_option("--init-static", args->init_static,
                      "multi-position: initial static time, s (default: metadata init_static_s)")
          ->check(checks::non_negative());
  cmd->add_option("--min-pose", args->req.min_pose_s,
                  "multi-position: shortest static pose kept, s (default 1)")
      ->check(checks::positive());
  cmd->add_option("--window", args->req.window_s, "multi-position: variance window, s (default 1)")
      ->check(checks::positive());
  cmd->add_option("--rotation-deg", args->req.rotation_deg,
                  "ferraris: known angle of each rotation section, deg (default -360: one clockwise turn)")
      ->check(checks::non_zero());
  cmd->add_option(
      "--sections", args->req.sections,
      "ferraris: JSON section list {\"x_p\": {\"start\": ROW, \"end\": ROW}, ...} (default: the labels)");
  cmd->add_option(
         "--temp-degree", args->req.temp_degree,
         "lsq, holds: also fit temperature terms, bias and scale polynomials in T - T_ref of this degree\n"
         "(0 none, default; 1..3) from the temp column (deg C), on recordings spanning >= 5 K per degree,\n"
         "with the quadratic scale q (per axis) and the gyro g-sensitivity G (when the poses observe it)")
      ->check(CLI::Range(0, 3));
  args->temp_ref_opt =
      cmd->add_option("--temp-ref", args->temp_ref,
                      "T_ref of the temperature terms, deg C (default: middle of the fitted range)")
          ->check(checks::in_range(-100.0, 200.0));
  args->gyro_range_opt =
      cmd->add_option(
             "--gyro-range", args->gyro_range,
             "|gyro| at which the sensor saturates, in the recording's gyro units (rad/s or counts),\n"
             "written to CAL.json and the blob so saturated samples are flagged (default: metadata\n"
             "gyro_range, else the simulator's imu_spec, else none)")
          ->check(checks::non_negative());
  args->accel_range_opt =
      cmd->add_option(
             "--accel-range", args->accel_range,
             "|accel| at which the sensor saturates, in the recording's accel units (m/s2 or counts)\n"
             "(default: metadata accel_range, else the simulator's imu_spec, else none)")
          ->check(checks::non_negative());
  cmd->add_option("--hold-window", args->req.hold_window_s,
                  "holds: length of one observation window, s (default 10)")
      ->check(checks::positive());
  cmd->add_option("--hold-guard", args->req.hold_guard_s,
                  "holds: left out at each end of a hold (sensor filter, servo settling), s (default 0.5)")
      ->check(checks::non_negative());
  cmd->add_option(
      "--accel-from", args->req.accel_from,
      "holds: take the accelerometer part from this CAL.json (e.g. a six-position test) when the\n"
      "holds do not observe it (every axis up, none down; a six-position recording with truth among\n"
      "the -i files observes it, and the gyro G, in the fit itself)");
  cmd->callback([args] { run_calibrate(*args); });
}

}  // namespace imucal::host
