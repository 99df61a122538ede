// `imucal simulate --scenario NAME [--preset NAME] [--imu SPEC.json] [--seed N] [--duration-scale K]
//                  [--duration S] [--rates FROM:TO:COUNT|a,b,..] [--up x|y|z] [--motion-seed N]
//                  [--motion-amplitude K] [--rate-dither D] [--rate-dither-hz HZ] [--tilt-rate DEG_S]
//                  [--horizontal-table] [--no-time] [--drop-fraction F] [--drop-gaps S:L,..]
//                  [--drop-seed N] [--no-noise] [--truth CAL.json] -o OUT.csv`
// Writes a simulated recording (sim/simulate.hpp) and optionally the true calibration of the
// simulated IMU; `--print-spec` prints the effective IMU spec (docs/imu-spec.md) instead.
// The work is sim/simulate_to_files.hpp; this file parses and checks the flags.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/output_budget.hpp"
#include "io/errors.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/scenarios.hpp"
#include "sim/sensor_filter.hpp"
#include "sim/simulate_stream.hpp"
#include "sim/simulate_to_files.hpp"

namespace imucal::host {
namespace {

struct SimulateArgs {
  std::string scenario, preset, imu, out, truth;
  std::uint64_t seed = 1;
  double duration_scale = 1.0;
  double duration_s = 0.0;
  bool no_noise = false;
  bool print_spec = false;
  std::string rates, up = "z";
  std::uint64_t motion_seed = 0;
  double motion_amplitude = 1.0;
  double rate_dither = 0.0, rate_dither_hz = 4.0, tilt_rate = 0.0, drop_fraction = 0.0;
  bool horizontal_table = false, no_time = false;
  std::string drop_gaps;
  std::uint64_t drop_seed = 0;
  double sensor_filter_hz = 0.0;  // --sensor-filter-hz (sim/sensor_filter.hpp)
  std::string protocol_out;       // --protocol-out (sim/scenario_protocol.hpp)
  bool no_truth = false;          // --no-truth
};

double parse_number(const std::string& text, const std::string& what);

// "START:LENGTH,START:LENGTH" (s) -> pairs.
std::vector<std::pair<double, double>> parse_gaps(const std::string& text) {
  std::vector<std::pair<double, double>> gaps;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw InputError("simulate: --drop-gaps must be START:LENGTH[,START:LENGTH...] in s, got '" + item +
                       "'");
    }
    gaps.emplace_back(parse_number(item.substr(0, colon), "--drop-gaps START"),
                      parse_number(item.substr(colon + 1), "--drop-gaps LENGTH"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return gaps;
}

double parse_number(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) {
    throw InputError("simulate: '" + text + "' is not a number (" + what + ")");
  }
  return v;
}

// "FROM:TO:COUNT" -> linspace, or "a,b,c" -> the list (rad/s).
std::vector<double> parse_rates(const std::string& text) {
  const std::size_t c1 = text.find(':');
  if (c1 != std::string::npos) {
    const std::size_t c2 = text.find(':', c1 + 1);
    if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos) {
      throw InputError("simulate: --rates must be FROM:TO:COUNT or a,b,c (rad/s), got '" + text + "'");
    }
    const double from = parse_number(text.substr(0, c1), "FROM");
    const double to = parse_number(text.substr(c1 + 1, c2 - c1 - 1), "TO");
    const std::string count_text = text.substr(c2 + 1);
    if (count_text.empty() || count_text.find_first_not_of("0123456789") != std::string::npos ||
        count_text.size() > 6 || std::stoi(count_text) < 1) {
      throw InputError("simulate: --rates: COUNT must be an integer from 1 to 999999, got '" + count_text +
                       "'");
    }
    return sim::linspace(from, to, std::stoi(count_text));
  }
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    v.push_back(parse_number(text.substr(start, comma - start), "a list entry"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

std::string scenario_help() {
  std::string s = "scenario:";
  for (const auto& n : sim::scenario_names()) s += "\n  " + n + ": " + sim::scenario_summary(n);
  return s;
}

void run(const SimulateArgs& a) {
  const sim::ImuSpec spec = sim::effective_imu_spec(a.imu, a.preset);
  if (a.print_spec) {
    std::cout << sim::imu_spec_to_json(spec).dump(2) << "\n";
    return;
  }
  if (a.scenario.empty()) {
    std::string names;
    for (const auto& n : sim::scenario_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("simulate: --scenario is required (one of: " + names + ")");
  }
  if (a.out.empty()) throw InputError("simulate: -o OUT.csv is required");
  if (a.duration_s > 0 && a.scenario != "static")
    throw InputError("simulate: --duration applies to the static scenario only");
  sim::ScenarioOptions opt;
  opt.duration_scale = a.duration_scale;
  opt.duration_s = a.duration_s;
  opt.noise = !a.no_noise;
  if (!a.rates.empty()) opt.step_rates = parse_rates(a.rates);
  if (a.up.size() != 1) throw InputError("simulate: --up must be x, y or z, got '" + a.up + "'");
  opt.up_axis = a.up[0];
  opt.motion_seed = a.motion_seed;
  opt.motion_amplitude = a.motion_amplitude;
  opt.rate_dither = a.rate_dither;
  opt.rate_dither_hz = a.rate_dither_hz;
  opt.tilt_rate_deg_s = a.tilt_rate;
  opt.horizontal_table = a.horizontal_table;
  opt.write_time = !a.no_time;
  opt.drop_fraction = a.drop_fraction;
  if (!a.drop_gaps.empty()) opt.drop_gaps = parse_gaps(a.drop_gaps);
  opt.drop_seed = a.drop_seed;
  opt.sensor_filter_hz = a.sensor_filter_hz;
  if (a.sensor_filter_hz != 0.0) sim::check_sensor_filter(a.sensor_filter_hz, spec.rate_hz);
  // The recording streams to disk (sim/simulate_stream.hpp), so its memory does not grow with the
  // duration; what must fit is the file: refuse before simulating when it cannot (cli/output_budget.hpp).
  const double rows = static_cast<double>(sim::scenario_samples(spec, a.scenario, opt));
  const double row_bytes = sim::csv_row_bytes(spec, a.scenario, a.seed, opt, !a.no_truth);
  char what[128];
  if (a.scenario == "static") {
    std::snprintf(what, sizeof what, "--duration %g s at %g Hz", a.duration_s > 0 ? a.duration_s : 3600.0,
                  spec.rate_hz);
  } else {
    std::snprintf(what, sizeof what, "%s at --duration-scale %g, %g Hz", a.scenario.c_str(), a.duration_scale,
                  spec.rate_hz);
  }
  require_output_fits(rows, row_bytes, what, a.out);
  const sim::ExtraOutputs extra = sim::extra_outputs(spec, a.scenario, opt, a.protocol_out, a.no_truth);
  sim::simulate_to_files(spec, a.scenario, a.seed, opt, a.out, a.truth, extra);
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulate an IMU on a turntable and write a recording (csv). Default IMU: Xsens MTi-G-710,\n"
      "thesis Table 5.1 (gyro bias 700 deg/h, SF 0.15 %, ARW 1 deg/sqrt(h), BI 10 deg/h; accel bias\n"
      "5000 ug, SF 1 %, VRW 60 ug/sqrt(Hz), BI 15 ug) at 200 Hz, latitude 48.08 deg, rig heading 30 deg.\n"
      "Columns: t (s), gx gy gz (rad/s), ax ay az (m/s^2), temp (deg C), label, true_gx..true_gz\n"
      "(rad/s, inertial rate incl. Earth rate), true_ax..true_az (m/s^2, specific force), true_heading\n"
      "(rad, unwrapped yaw about Up). Site and noise values are written as '# key=value' lines.\n"
      "The same seed gives the same bytes. See docs/imu-spec.md for the spec keys and their units.");
  cmd->add_option("--scenario", args->scenario, scenario_help());
  std::string presets;
  for (const auto& n : sim::imu_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  cmd->add_option("--preset", args->preset,
                  "base IMU spec: " + presets +
                      " (default xsens-mti-g-710; the -nonlinear one adds\n"
                      "quadratic scale, g-sensitivity, temperature-dependent bias/scale and a warm-up)");
  cmd->add_option("--imu", args->imu,
                  "IMU spec JSON: overrides of the preset (docs/imu-spec.md); its \"preset\" key, if any,\n"
                  "names the base and must agree with --preset");
  auto unsigned_check = [](const std::string& flag) {
    return CLI::Validator(
        [flag](const std::string& v) {
          return !v.empty() && v.find_first_not_of("0123456789") == std::string::npos
                     ? std::string()
                     : flag + " must be an unsigned integer, got '" + v + "'";
        },
        "UINT64");
  };
  cmd->add_option("--seed", args->seed, "noise seed (unsigned 64-bit integer), default 1")
      ->check(unsigned_check("--seed"));
  cmd->add_option("--duration-scale", args->duration_scale,
                  "multiply every hold time by K (> 0); transitions keep their length. Default 1")
      ->check(checks::positive());
  cmd->add_option("--duration", args->duration_s, "static scenario only: length in seconds (default 3600)")
      ->check(checks::positive());
  cmd->add_option("--rates", args->rates,
                  "step-rates only: the rate levels in rad/s, in order, as FROM:TO:COUNT (linspace,\n"
                  "COUNT >= 1, FROM > TO allowed: 1:-1:119 = the thesis' halved steps) or a,b,c.\n"
                  "Default -1:1:60. Rate 0 holds are labelled <axis>_up");
  cmd->add_option("--up", args->up, "step-rates only: the body axis pointing up, x, y or z (default z)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--motion-seed", args->motion_seed,
                  "dynamic only: 0 (default) = the fixed motion; another value draws a motion of the same\n"
                  "kind (frequencies in the same bands, random phases and amplitudes), deterministically")
      ->check(unsigned_check("--motion-seed"));
  cmd->add_option("--motion-amplitude", args->motion_amplitude,
                  "dynamic only: scales body rates and linear accelerations, (0, 10], default 1")
      ->check(checks::in_range(0.0, 10.0));
  cmd->add_option("--rate-dither", args->rate_dither,
                  "rate-test / step-rates: servo dither of every rate hold, a fraction of its rate in\n"
                  "[0, 0.2] (square wave: the rate alternates between w (1 + d) and w (1 - d)); default 0")
      ->check(checks::in_range(0.0, 0.2));
  cmd->add_option("--rate-dither-hz", args->rate_dither_hz, "frequency of --rate-dither, Hz (default 4)")
      ->check(checks::positive());
  cmd->add_option("--tilt-rate", args->tilt_rate,
                  "six-position / rate-test: make every pose change a slow tilt at this rate, deg/s\n"
                  "(1 s ramps, constant rate between); default 0 = the smooth 2 s + 4 s per 180 deg tips")
      ->check(checks::in_range(0.0, 90.0));
  cmd->add_flag("--horizontal-table", args->horizontal_table,
                "rate-test: the table axis is horizontal (x, y spun in the z_up pose, z in the x_up\n"
                "pose), so the other axes turn through gravity and the Earth rate during the holds");
  cmd->add_flag("--no-time", args->no_time,
                "write no t column (rate_hz stays in the metadata) and an integer counter column");
  cmd->add_option("--drop-fraction", args->drop_fraction,
                  "drop each sample with this probability, [0, 0.5] (seeded by --drop-seed); writes the\n"
                  "counter column (+1 per nominal sample, gaps where samples were dropped)")
      ->check(checks::in_range(0.0, 0.5));
  cmd->add_option("--drop-gaps", args->drop_gaps,
                  "drop the samples with t in [START, START + LENGTH), s, as START:LENGTH[,...]; writes\n"
                  "the counter column");
  cmd->add_option("--drop-seed", args->drop_seed,
                  "seed of --drop-fraction's stream (default 0: derived from --seed and the scenario)")
      ->check(unsigned_check("--drop-seed"));
  cmd->add_option("--sensor-filter-hz", args->sensor_filter_hz,
                  "the sensor's low-pass, Hz: a 2nd-order Butterworth on every axis (signal + noise) before\n"
                  "quantisation, below Nyquist (e.g. 0.2 x rate/2); default 0 = none");
  cmd->add_flag("--no-noise", args->no_noise,
                "deterministic errors only (bias, scale factor, misalignment, G, quadratic and temperature\n"
                "terms, saturation): no white,\n"
                "flicker or random-walk noise and no quantisation");
  cmd->add_option("--truth", args->truth,
                  "also write the true calibration of the simulated IMU (imucal.calibration JSON)");
  cmd->add_option("--protocol-out", args->protocol_out,
                  "also write the scenario's test protocol (imucal.protocol JSON, docs/protocol.md) for\n"
                  "imucal truth; six-position, rate-test, step-rates, heading-steps, static");
  cmd->add_flag("--no-truth", args->no_truth, "no true_* columns in the recording (a bench's view)");
  cmd->add_flag("--print-spec", args->print_spec,
                "print the effective IMU spec (preset + --imu) as JSON and exit");
  cmd->add_option("-o,--output", args->out, "output recording (csv), written atomically");
  cmd->callback([args]() { run(*args); });
}

}  // namespace imucal::host
