// `imucal allan`: Allan-family deviations (OADEV, ADEV, MDEV, HDEV, OHDEV, TDEV, TOTDEV) of a
// static recording, the IEEE Std 952 five-term noise fit with units, a gnuplot PNG and a Kalibr
// imu.yaml. Input flags: cli/input_flags.hpp (every --format, as the other commands). Equations:
// noise/deviation.hpp (deviations), noise/noise_fit.hpp (model). The work is noise/allan_pipeline.hpp; this
// file declares the flags and prints its report.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "noise/allan_pipeline.hpp"

namespace imucal::host {

void register_allan(CLI::App& app) {
  auto args = std::make_shared<noise::AllanPipelineOptions>();
  CLI::App* cmd = app.add_subcommand(
      "allan",
      "Allan-family deviations of a static recording, each with its number of terms n, and the\n"
      "IEEE Std 952 five-term noise fit (quantisation Q, white N = ARW/VRW, bias instability B\n"
      "(Allan floor 0.664 B), random walk K, ramp R) by weighted non-negative least squares on\n"
      "the overlapping Allan variance. Deviations are in the data's rate unit (rad/s, m/s^2, or\n"
      "fractional frequency); TDEV in its phase unit (rad, m/s, s). tau in seconds. The JSON's\n"
      "\"noise\" gives each term in SI continuous units (white rad/s/sqrt(Hz), m/s^2/sqrt(Hz); B rad/s,\n"
      "m/s^2; ...), discrete at the sample rate, and customary (deg/sqrt(h), deg/h, ug/sqrt(Hz), ug).\n"
      "Any --format; raw counts need --gyro-counts-per-deg-s / --accel-counts-per-g (or --scale).\n"
      "Gaps are refused (a step of t outside 0.5..1.5 x the mean, or dropped samples in a counter);\n"
      "so is a moving record (--allow-motion). Beside the fit: the IEEE 952 slope readings (N on the\n"
      "-1/2 line at 1 s, B = flat minimum / 0.664, K on the +1/2 line at 3 s) with 68.3 % chi-squared\n"
      "intervals (the fitted model's exact edf): the term's interval only where the curve has the\n"
      "line's slope, resolved by its clusters (else the reading is a bound, printed \"<=\"); taus inside "
      "the\n"
      "sensor's filter band are left out (--filter-hz). The fit also looks for where the flicker's\n"
      "band ends (the curve falls again below the bias-instability floor): reported as\n"
      "noise_fit.<axis>.flicker_band (end_s; the largest of a sensor's axes is the value for\n"
      "calibrate --method lsq --gyro-flicker-tau-max / --accel-flicker-tau-max); it takes a record\n"
      "50-100x longer than the end (--no-band-end: the plain five terms); calibrate --noise-from\n"
      "takes this JSON directly. Each fitted term carries a 1-sigma (noise.<axis>.<term>.sigma, the\n"
      "console's +-: the fit's scatter over records, the Allan points' correlation included; B's\n"
      "also spans where the band may end); a pinned term a 1-sigma bound. noise_fit.<axis>.chi2\n"
      "tests the model against the curve (a warning when it misses by more than the noise).\n"
      "Runs on every core (a csv from 32 MiB is read on two); IMUCAL_THREADS=N sets the count, 1 for\n"
      "one thread: the results are the same bit for bit.\n"
      "Example: imucal allan --format column -i PHASE.DAT --data-type angle --tau0 1 --taus all\n"
      "         --deviation mdev -o out.json");
  cmd->add_option("-i,--input", args->input, "recording to analyse (not with --format imutk)");
  auto input = std::make_shared<InputFlags>();
  add_input_flags(
      cmd, *input,
      "sample rate, Hz (tau0 = 1/rate; also t = counter / rate or row / rate\nwithout a t column)");
  CLI::Option* rate = input->rate_opt;
  cmd->add_option("--data-type", args->data_type,
                  "rate: rate / fractional frequency samples; angle: integrated samples (angle rad,\n"
                  "velocity m/s, clock phase s), used as phase directly; the rate is y = (x[i+1]-x[i])/tau0")
      ->check(CLI::IsMember({"rate", "angle"}))
      ->capture_default_str();
  cmd->add_option("--tau0", args->tau0, "sample interval, s (default: 1/--rate, else from csv `t`)")
      ->check(CLI::PositiveNumber)
      ->excludes(rate);
  cmd->add_option("--scale", args->in.scale,
                  "multiply every value by K after --offset (e.g. 1e-7 for a 10 MHz frequency record)")
      ->capture_default_str();
  cmd->add_option("--offset", args->in.offset,
                  "subtract V from every value first, in extended precision (e.g. 1e7 for a 10 MHz\n"
                  "frequency record in Hz); in SI after the unit flags, except --format column (the\n"
                  "file's numbers)")
      ->capture_default_str();
  cmd->add_option("--taus", args->taus,
                  "octave (m = 1,2,4,...), decade (1,2,4,10,20,40,...), all (Stable32's grid: every m\n"
                  "to 71, then steps of 1+floor(m/71)) or a comma list of taus in s (multiples of\n"
                  "tau0). Generated grids stop below Stable32's largest m, for N rate samples: N/5 (adev,\n"
                  "hdev), N/4 (oadev, mdev, tdev, ohdev), N/2 (totdev)")
      ->capture_default_str();
  cmd->add_option("--deviation", args->deviations,
                  "oadev (default), adev, mdev, hdev, ohdev, tdev, totdev; repeat for several")
      ->take_all();
  cmd->add_option("--columns", args->in.columns,
                  "columns to analyse (comma separated; default: gx gy gz ax ay az present, or a\n"
                  "column file's value)")
      ->delimiter(',');
  cmd->add_option("-o,--output", args->output,
                  "result file (.json: imucal.allan; .csv: axis,tau_s,<dev>,n_<dev>); default: JSON\n"
                  "on stdout");
  cmd->add_option("--output-format", args->output_format, "json or csv (default: from -o's extension)")
      ->check(CLI::IsMember({"json", "csv"}));
  cmd->add_option("--kalibr", args->kalibr,
                  "write a Kalibr imu.yaml (noise densities rad/s/sqrt(Hz), m/s^2/sqrt(Hz); random\n"
                  "walks rad/s^2/sqrt(Hz), m/s^3/sqrt(Hz); update_rate Hz)");
  cmd->add_option("--plot", args->plot,
                  "write a log-log PNG of the first deviation and the fit (needs gnuplot)");
  cmd->add_flag("--no-fit", args->no_fit, "skip the five-term noise fit");
  cmd->add_flag("--allow-motion", args->allow_motion,
                "analyse a recording that is not static (several labels, rotation labels, gyro 1 s means\n"
                "moving > 2 deg/s or accel > 0.3 m/s^2), with a warning; refused without it");
  cmd->add_flag("--no-band-end", args->no_band_end,
                "fit the plain five terms, the flicker 1/f to every tau (no search for where its band ends)");
  cmd->add_option("--filter-hz", args->filter_hz,
                  "the sensor's low-pass (anti-aliasing / digital filter) bandwidth, Hz: taus below 10 / F\n"
                  "are left out of the fit (default: detected from short taus below the white-noise line)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fit-tau-min", args->fit_tau_min,
                  "leave taus below S seconds out of the fit (0: fit every tau, no detection); overrides\n"
                  "--filter-hz")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args, input] {
    if (input->rate_given()) args->rate = input->rate;
    args->in.format = input->format;
    args->in.read = read_options(*input);
    require_input(*input, !args->input.empty());
    args->warn = [](const std::string& m) { print_read_warning("allan", m); };
    const noise::AllanOutput out = noise::run_allan(*args);
    std::fputs(out.report.c_str(), stdout);
    // The summary goes beside the report: to stdout when the report went to a file, else stderr.
    std::fputs(out.summary.c_str(), out.report.empty() ? stdout : stderr);
  });
}

}  // namespace imucal::host
