#include "noise/allan_pipeline.hpp"

#include <memory>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "noise/allan_analysis.hpp"
#include "noise/allan_plot.hpp"
#include "noise/allan_report.hpp"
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

// Every axis of the input through analyze_axis; the input's values are consumed.
void analyze_axes(const AllanPipelineOptions& a, AllanInput& input, const AllanOptions& opt, AllanRun& run) {
  for (auto& [axis, values] : input.axes) {
    // The phase overwrites the axis' values: no second copy of the data is held.
    std::vector<double> phase = std::move(values);
    if (a.data_type != "angle") rate_to_phase_in_place(phase, input.tau0);
    if (phase.size() < 3) throw InputError(a.input + ": axis '" + axis + "' has too few samples");
    try {
      run.axes.push_back(analyze_axis(axis, phase, opt));
    } catch (const InputError& e) {
      throw InputError(a.input + ": axis '" + axis + "': " + e.what());
    }
    std::vector<double>().swap(phase);
  }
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

std::string run_allan(const AllanPipelineOptions& a) {
  AllanOptions opt;
  opt.taus = parse_tau_spec(a.taus);
  opt.fit = !a.no_fit;
  opt.deviations = requested_deviations(a.deviations, opt.deviations);
  if ((!a.kalibr.empty()) && a.no_fit) throw InputError("--kalibr needs the noise fit (drop --no-fit)");
  AllanInputOptions in = a.in;
  if (a.rate > 0.0) in.rate_hz = a.rate;
  if (a.tau0 > 0.0) in.tau0_s = a.tau0;
  AllanInput input = load_allan_input(a.input, in);
  opt.tau0 = input.tau0;

  AllanRun run;
  run.source = input.source;
  run.data_type = a.data_type;
  run.taus = opt.taus.kind == TauSpec::Kind::list ? "list" : a.taus;
  run.tau0 = input.tau0;
  run.deviations = opt.deviations;
  analyze_axes(a, input, opt, run);

  const std::string text = render_report(a, run);
  write_outputs(a, run, text);
  return a.output.empty() ? text : std::string();
}

}  // namespace imucal::host::noise
