// `imucal align -i IMU.csv --reference REF.csv -o IMU_truth.csv [--json ALIGN.json]
//               [--reference-format csv|column] [--reference-columns a,b,...] [--reference-time-unit U]
//               [--time-unit U] [--axis A] [--frame same|fit] [--offset-guess S] [--max-offset S]
//               [--skew-ppm P] [--mask-window S] [--mask-factor K] [--min-motion R] [--latitude DEG]
//               [--heading0 DEG] [--replace] [input flags]`
// A reference recorded on its own clock aligned to the IMU: offset and skew of
// t_ref = (1 + skew) * t_imu + offset (align/align_recording.hpp, docs/align.md), and the IMU
// recording with truth columns from the reference. Both outputs are written atomically, together.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "align/align_json.hpp"
#include "align/align_recording.hpp"
#include "align/reference_series.hpp"
#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host {
namespace {

struct AlignArgs {
  std::string input, reference, output, json;
  std::string reference_format = "csv", reference_time_unit = "s", axis, frame = "same";
  std::vector<std::string> reference_columns;
  double offset_guess = 0.0, max_offset = 0.0, skew_ppm = 0.0, latitude = 0.0;
  double smooth = 0.0;
  CLI::Option *max_offset_opt = nullptr, *skew_opt = nullptr, *latitude_opt = nullptr, *smooth_opt = nullptr;
  align::AlignOptions opt;
  InputFlags in;
};

double seconds_per(const std::string& unit) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us") return 1e-6;
  return 1e-9;  // ns (the flags' IsMember check)
}

void run_align(AlignArgs& a) {
  require_input(a.in, !a.input.empty());
  readers::ReadOptions ro = read_options(a.in);
  ro.need_sensors = false;  // a gyro-only IMU recording is enough to align
  Recording imu = readers::read_recording(a.in.format, a.input, ro);
  imu.require({kTimeColumn, kGyroColumns[0], kGyroColumns[1], kGyroColumns[2]});
  align::ReferenceOptions ref_opt;
  ref_opt.format = a.reference_format;
  ref_opt.column_names = a.reference_columns;
  ref_opt.time_scale = seconds_per(a.reference_time_unit);
  ref_opt.axis = a.axis;
  const align::ReferenceSeries ref = align::read_reference(a.reference, ref_opt);
  align::AlignOptions o = a.opt;
  o.frame = a.frame;
  if (a.max_offset_opt->count() > 0) {
    o.max_offset = a.max_offset;
    o.offset_guess = a.offset_guess;
  }
  if (a.skew_opt->count() > 0) o.fit.fixed_skew = a.skew_ppm * 1e-6;
  if (a.latitude_opt->count() > 0) o.latitude_deg = a.latitude;
  if (a.smooth_opt->count() > 0) o.smooth_s = a.smooth;
  const align::AlignResult r = align::align_recording(imu, ref, o);
  const std::string kind = align::reference_kind_name(ref.kind);
  // Both outputs complete before either is renamed into place.
  AtomicFile csv(a.output);
  csv.write(to_csv(r.recording));
  std::optional<AtomicFile> json;
  if (!a.json.empty()) {
    json.emplace(a.json);
    json->write(align::align_json(r, a.input, a.reference, kind, a.frame));
  }
  csv.commit();
  if (json) json->commit();
  std::printf("%s: %zu samples; reference %s: %zu samples (%s), %.6g Hz\n", a.input.c_str(), imu.rows(),
              a.reference.c_str(), ref.rows(), kind.c_str(), 1.0 / r.reference_period_s);
  std::fputs(align::align_summary(r, a.frame).c_str(), stdout);
  std::printf("truth on %zu of %zu rows\nwrote %s\n", r.rows_truth, imu.rows(), a.output.c_str());
  if (json) std::printf("wrote %s\n", a.json.c_str());
}

}  // namespace

void register_align(CLI::App& app) {
  auto a = std::make_shared<AlignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "align",
      "Align a reference recorded on its own clock (a second IMU or rate log gx,gy,gz; a table\n"
      "encoder angle; motion-capture quaternions qw,qx,qy,qz) to an IMU recording: the offset and\n"
      "skew of t_ref = (1 + skew) * t_imu + offset from the cross-correlation of the rate norms and a\n"
      "joint least-squares fit, with stretches where the two disagree found and masked; writes the IMU\n"
      "recording with truth columns from the reference (true_gx..gz rad/s, true_ax..az m/s^2: NaN\n"
      "where the reference does not cover or disagrees), align_residual (rad/s) and align_state\n"
      "(docs/align.md).");
  cmd->add_option("-i,--input", a->input, "IMU recording (t, gx gy gz at least), any --format")
      ->check(CLI::ExistingPath);
  cmd->add_option("--reference", a->reference,
                  "reference on its own clock: t (s) and one of gx,gy,gz (rad/s; optional ax,ay,az m/s^2),\n"
                  "angle (rad, with --axis) or qw,qx,qy,qz (body to ENU world)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", a->output, "output recording (csv) with truth columns, written atomically")
      ->required();
  cmd->add_option("--json", a->json,
                  "the estimate (imucal.align JSON: offset_s, skew_ppm, 1-sigma, residual)");
  cmd->add_option("--reference-format", a->reference_format,
                  "csv (header, default) | column (no header; name the fields with --reference-columns)")
      ->check(CLI::IsMember({"csv", "column"}));
  cmd->add_option("--reference-columns", a->reference_columns,
                  "column format: the reference's field names, e.g. gx,gy,gz,t ('-' skips one)")
      ->delimiter(',');
  cmd->add_option("--reference-time-unit", a->reference_time_unit,
                  "unit of the reference's t: s (default) | ms | us | ns")
      ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
  cmd->add_option("--axis", a->axis,
                  "angle reference: the IMU body axis the table turns about, pointing up (x|y|z|-x|-y|-z)");
  cmd->add_option("--frame", a->frame,
                  "same (default: the reference's frame is the IMU's; refused if the best rotation is above\n"
                  "5 deg) | fit (rotate the reference into the IMU frame by the least-squares rotation)")
      ->check(CLI::IsMember({"same", "fit"}));
  cmd->add_option("--offset-guess", a->offset_guess, "centre of the search with --max-offset, s (default 0)");
  a->max_offset_opt =
      cmd->add_option("--max-offset", a->max_offset,
                      "search only |offset - offset guess| <= this, s (default: every lag with\n"
                      "half the shorter recording overlapping)")
          ->check(CLI::PositiveNumber);
  a->skew_opt =
      cmd->add_option("--skew-ppm", a->skew_ppm, "fix the skew at this value, ppm, instead of fitting it");
  cmd->add_option("--mask-window", a->opt.fit.window_s, "masking window, s of IMU time (default 0.25)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mask-factor", a->opt.fit.mask_factor,
                  "mask windows whose residual RMS exceeds this times the median window's (default 3)")
      ->check(CLI::PositiveNumber);
  a->smooth_opt =
      cmd->add_option("--smooth", a->smooth,
                      "Gaussian sigma, s, that smooths both signals alike for the clock fit (default the\n"
                      "longer sample period; 0: none; the truth is from the raw reference)")
          ->check(CLI::NonNegativeNumber);
  cmd->add_option("--min-motion", a->opt.min_motion,
                  "refuse a reference whose rate norm varies less than this, rad/s std (default 0.05)")
      ->check(CLI::NonNegativeNumber);
  a->latitude_opt =
      cmd->add_option("--latitude", a->latitude,
                      "latitude, deg, for the Earth rate and gravity of an angle or quaternion\n"
                      "reference (default: the IMU's latitude_deg metadata)");
  cmd->add_option("--heading0", a->opt.heading0_deg,
                  "angle reference: heading at angle 0, deg (default 0: body x East)");
  cmd->add_flag("--replace", a->opt.replace, "overwrite truth columns the input already has");
  add_input_flags(cmd, a->in, "IMU sample rate, Hz: t = counter / rate or row / rate without a t column");
  cmd->callback([a] { run_align(*a); });
}

}  // namespace imucal::host
