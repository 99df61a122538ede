#include "noise/allan_pipeline.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "io/worker_threads.hpp"
#include "noise/allan_analysis.hpp"
#include "noise/allan_plot.hpp"
#include "noise/allan_report.hpp"
#include "noise/allan_summary.hpp"
#include "noise/fit_checks.hpp"
#include "noise/phase.hpp"

namespace imucal::host::noise {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string output_format(const AllanPipelineOptions& a) {
  if (!a.output_format.empty()) return a.output_format;
  if (ends_with(a.output, ".csv")) return "csv";
  return "json";
}

// The requested deviations, each once, in the order given (none given: the default, oadev).
std::vector<Deviation> requested_deviations(const std::vector<std::string>& names,
                                            std::vector<Deviation> fallback) {
  if (names.empty()) return fallback;
  std::vector<Deviation> devs;
  for (const std::string& d : names) {
    const auto dev = parse_deviation(d);
    if (!dev) throw InputError("--deviation: unknown '" + d + "' (oadev adev mdev hdev ohdev tdev totdev)");
    bool seen = false;
    for (auto e : devs) seen = seen || e == *dev;
    if (!seen) devs.push_back(*dev);
  }
  return devs;
}

// "" when the series has more than 3 distinct values; else what a fit would face: a constant
// channel gets no fit, one of 2-3 levels a warning (quantisation dominates every tau).
std::string few_levels(const std::vector<double>& v, bool& constant) {
  std::vector<double> levels;
  for (double x : v) {
    if (std::find(levels.begin(), levels.end(), x) != levels.end()) continue;
    levels.push_back(x);
    if (levels.size() > 3) return "";
  }
  constant = levels.size() <= 1;
  if (constant) {
    return "a constant channel (every sample is " +
           (levels.empty() ? std::string("absent") : format_number(levels[0])) +
           ": a stuck or saturated sensor, or noise below one LSB): no noise fit";
  }
  return "the channel takes only " + std::to_string(levels.size()) +
         " distinct values: quantisation dominates, the noise terms are not reliable";
}

// Every axis of the input through analyze_axis; the input's values are consumed.
void analyze_axes(const AllanPipelineOptions& a, AllanInput& input, const AllanOptions& opt, AllanRun& run) {
  // Each axis' level count and rate-to-phase pass are independent of the others': on the worker
  // threads (io/worker_threads.hpp). The phase overwrites the axis' values: no second copy.
  const std::size_t n_axes = input.axes.size();
  std::vector<std::string> level_notes(n_axes);
  std::vector<char> constants(n_axes, 0);
  run_on_workers(n_axes, [&](std::size_t k) {
    if (a.data_type == "angle") return;
    bool constant = false;
    level_notes[k] = few_levels(input.axes[k].second, constant);
    constants[k] = constant;
    rate_to_phase_in_place(input.axes[k].second, input.tau0);
  });
  for (std::size_t k = 0; k < n_axes; ++k) {
    const std::string& axis = input.axes[k].first;
    const bool constant = constants[k] != 0;
    const std::string& levels = level_notes[k];
    if (!levels.empty() && !constant && opt.fit) run.warnings.push_back(axis + ": " + levels);
    std::vector<double> phase = std::move(input.axes[k].second);
    if (phase.size() < 3) throw InputError(a.input + ": axis '" + axis + "' has too few samples");
    try {
      AllanOptions o = opt;
      o.fit = opt.fit && !constant;
      run.axes.push_back(analyze_axis(axis, phase, o));
      if (constant && opt.fit) run.axes.back().fit_error = levels;
    } catch (const InputError& e) {
      throw InputError(a.input + ": axis '" + axis + "': " + e.what());
    }
    std::vector<double>().swap(phase);
  }
  if (!opt.fit || run.axes.empty()) return;
  bool any = false;
  for (const AxisResult& r : run.axes) any = any || r.fit.has_value();
  if (!any)
    throw InputError(a.input + ": axis '" + run.axes.front().axis + "': " + run.axes.front().fit_error);
  for (const AxisResult& r : run.axes) {
    if (!r.fit) run.warnings.push_back(r.axis + ": no noise fit (the other axes are fitted): " + r.fit_error);
    if (r.fit && !r.fit->cut_note.empty()) run.warnings.push_back(r.axis + ": " + r.fit->cut_note);
    for (const std::string& w : fit_warnings(r)) run.warnings.push_back(r.axis + ": " + w);
  }
}

// Refuses a moving record unless --allow-motion (then each finding is a warning).
void check_motion(const AllanPipelineOptions& a, const AllanInput& input, AllanRun& run) {
  // Angle data (--data-type angle) are integrated: only their labels can be checked.
  static const std::vector<std::pair<std::string, std::vector<double>>> kNoAxes;
  run.static_check =
      check_static(a.data_type == "angle" ? kNoAxes : input.axes, input.tau0, input.label_counts);
  run.motion_allowed = a.allow_motion;
  if (!run.static_check.moving) return;
  if (!a.allow_motion) {
    throw InputError(
        input.source + ": not a static recording: " + run.static_check.findings.front() +
        "; Allan analysis needs the sensor at rest: analyse a static stretch (e.g. one pose's rows),"
        " or give --allow-motion to analyse it anyway");
  }
  for (const std::string& f : run.static_check.findings)
    run.warnings.push_back("not static (--allow-motion given, the noise terms describe the motion too): " +
                           f);
}

std::string render_report(const AllanPipelineOptions& a, const AllanRun& run) {
  const std::string fmt = output_format(a);
  if (fmt == "json") return allan_json(run).dump(1) + "\n";
  if (fmt == "csv") return allan_csv(run);
  throw InputError("--output-format: expected json or csv, got '" + fmt + "'");
}

// Render everything first, then move the files into place, so a failure leaves none behind.
void write_outputs(const AllanPipelineOptions& a, const AllanRun& run, const std::string& text) {
  std::unique_ptr<AtomicFile> out, yaml;
  if (!a.output.empty()) {
    out = std::make_unique<AtomicFile>(a.output);
    out->write(text);
  }
  if (!a.kalibr.empty()) {
    yaml = std::make_unique<AtomicFile>(a.kalibr);
    yaml->write(kalibr_yaml(run));
  }
  if (!a.plot.empty()) write_allan_plot(a.plot, run);
  if (out) out->commit();
  if (yaml) yaml->commit();
}

}  // namespace

AllanOutput run_allan(const AllanPipelineOptions& a) {
  AllanOptions opt;
  opt.taus = parse_tau_spec(a.taus);
  opt.fit = !a.no_fit;
  opt.fit_range.filter_hz = a.filter_hz;
  opt.fit_range.tau_min_s = a.fit_tau_min;
  opt.fit_range.band_end = !a.no_band_end;
  opt.deviations = requested_deviations(a.deviations, opt.deviations);
  if ((!a.kalibr.empty()) && a.no_fit) throw InputError("--kalibr needs the noise fit (drop --no-fit)");
  AllanInputOptions in = a.in;
  if (a.rate > 0.0) in.rate_hz = a.rate;
  if (a.tau0 > 0.0) in.tau0_s = a.tau0;
  AllanInput input = load_allan_input(a.input, in);
  opt.tau0 = input.tau0;

  AllanRun run;
  run.source = input.source;
  run.sensor_id = input.sensor_id;
  run.data_type = a.data_type;
  run.taus = opt.taus.kind == TauSpec::Kind::list ? "list" : a.taus;
  run.tau0 = input.tau0;
  run.deviations = opt.deviations;
  check_motion(a, input, run);
  analyze_axes(a, input, opt, run);

  const std::string text = render_report(a, run);
  write_outputs(a, run, text);
  // Warnings only once everything is written: a failed run prints its one error line alone.
  if (a.warn)
    for (const std::string& w : run.warnings) a.warn(w);
  return {a.output.empty() ? text : std::string(), allan_summary(run)};
}

}  // namespace imucal::host::noise
