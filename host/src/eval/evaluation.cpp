#include "eval/evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "apply/apply_runtime.hpp"
#include "apply/load_runtime.hpp"
#include "apply/provenance.hpp"
#include "eval/oracle.hpp"
#include "imucal/runtime.hpp"
#include "model/blob_file.hpp"

namespace imucal::host::eval {
namespace {

// A row: the corrected recording's error figures and, when asked, its window means.
EvaluationRow row_of(const std::string& name, const Recording& corrected, const EvaluateOptions& opt) {
  EvaluationRow r{name, correction_error(corrected, opt.window_s), {}};
  if (opt.series) r.series = window_series(corrected, opt.window_s);
  return r;
}

EvaluationRow run_blob(const std::string& name, const std::vector<std::uint8_t>& bytes,
                       const std::string& source, const Recording& test, const EvaluateOptions& opt) {
  const std::unique_ptr<HostRuntime> rt = load_runtime(bytes, source);
  return row_of(name, apply_runtime(*rt, test), opt);
}

// True when the blob's calibration changes nothing (M = I, b = 0, G = 0): its "classical part"
// would be the raw row again (the pure network's blob).
bool identity_calibration(const Model& m) {
  const float eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (const SensorCalibration* c : {&m.gyro, &m.accel}) {
    for (int i = 0; i < 9; ++i) {
      if (c->matrix[i] != eye[i]) return false;
    }
    for (float b : c->bias) {
      if (b != 0.0f) return false;
    }
  }
  for (float g : m.gyro_g_sensitivity) {
    if (g != 0.0f) return false;
  }
  return true;
}

std::string cell(double v) {
  char b[32];
  if (!std::isfinite(v)) return "       -";
  // Large values in %g: a fixed-point 1e300 would be 300 digits (cut off by the buffer).
  std::snprintf(b, sizeof b, std::abs(v) >= 9999.5 ? "%8.3g" : "%8.1f", v);
  return b;
}

nlohmann::json channel_json(const ChannelError& c, const char* unit) {
  return {{std::string("mean_") + unit, c.mean},
          {std::string("rms_") + unit, c.rms},
          {std::string("rms_window_") + unit, c.rms_window}};
}

nlohmann::json sensor_json(const SensorError& s, const char* unit) {
  return {{"x", channel_json(s.axis[0], unit)},
          {"y", channel_json(s.axis[1], unit)},
          {"z", channel_json(s.axis[2], unit)},
          {"all", channel_json(s.all, unit)}};
}

}  // namespace

const EvaluationRow* TestEvaluation::find(const std::string& name) const {
  for (const auto& r : rows) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

TestEvaluation evaluate_recording(const Recording& test, const std::vector<NamedBlob>& models,
                                  const EvaluateOptions& opt) {
  TestEvaluation ev;
  ev.source = test.source;
  // The input's own row: "raw", or "input (corrected)" for a file `imucal apply` wrote, whose
  // samples are no longer raw.
  if (opt.raw) ev.rows.push_back(row_of(is_corrected(test) ? "input (corrected)" : "raw", test, opt));
  for (const NamedBlob& b : models) {
    ev.rows.push_back(run_blob(b.name, b.bytes, b.source, test, opt));
    if (!opt.classical_part) continue;
    std::unique_ptr<Model> m = decode_blob(b.bytes, b.source);
    if (m->nn.mode == NnMode::kNone || m->nn.n_layers == 0 || identity_calibration(*m)) continue;
    m->nn = NnSection{};  // the same calibration, its network dropped
    ev.rows.push_back(run_blob(b.name + " classical", encode_blob(*m), b.source, test, opt));
  }
  // No oracle on a corrected file: its samples no longer carry the simulator's errors.
  if (opt.oracle && !test.metadata_or("imu_spec", "").empty() && !is_corrected(test)) {
    ev.rows.push_back(row_of("oracle", oracle_correction(test), opt));
  }
  return ev;
}

std::string evaluation_table(const TestEvaluation& ev) {
  std::string s;
  char line[512];
  const CorrectionError& first = ev.rows.front().error;
  std::snprintf(line, sizeof line, "%s: %zu samples (%zu skipped), %zu windows of %g s\n", ev.source.c_str(),
                first.samples, first.skipped, first.windows, first.window_s);
  s += line;
  const EvaluationRow* oracle = ev.find("oracle");
  std::snprintf(line, sizeof line, "%-28s %-35s %-17s %-8s  %-26s\n", "", "gyro RMS of window means, deg/h",
                "gyro per sample", oracle ? "window" : "", "accel RMS (all axes), ug");
  s += line;
  std::snprintf(line, sizeof line, "%-28s %8s %8s %8s %8s  %8s %8s  %8s  %8s %8s %8s\n", "correction", "x",
                "y", "z", "all", "all", "mean", oracle ? "/oracle" : "", "window", oracle ? "/oracle" : "",
                "sample");
  s += line;
  for (const EvaluationRow& r : ev.rows) {
    const SensorError& g = r.error.gyro;
    const SensorError& a = r.error.accel;
    char gyro_ratio[32] = "", accel_ratio[32] = "";
    if (oracle) {
      const double gr = g.all.rms_window / oracle->error.gyro.all.rms_window;
      const double ar = a.all.rms_window / oracle->error.accel.all.rms_window;
      std::snprintf(gyro_ratio, sizeof gyro_ratio, std::abs(gr) >= 9999.5 ? "%8.3g" : "%8.3f", gr);
      std::snprintf(accel_ratio, sizeof accel_ratio, std::abs(ar) >= 9999.5 ? "%8.3g" : "%8.3f", ar);
    }
    std::snprintf(line, sizeof line, "%-28s %s %s %s %s  %s %s  %8s  %s %8s %s\n", r.name.c_str(),
                  cell(g.axis[0].rms_window).c_str(), cell(g.axis[1].rms_window).c_str(),
                  cell(g.axis[2].rms_window).c_str(), cell(g.all.rms_window).c_str(), cell(g.all.rms).c_str(),
                  cell(g.all.mean).c_str(), gyro_ratio, cell(a.all.rms_window).c_str(), accel_ratio,
                  cell(a.all.rms).c_str());
    s += line;
  }
  return s;
}

nlohmann::json evaluation_to_json(const std::vector<TestEvaluation>& evs, const EvaluateOptions& opt) {
  nlohmann::json tests = nlohmann::json::array();
  for (const TestEvaluation& ev : evs) {
    nlohmann::json rows = nlohmann::json::array();
    for (const EvaluationRow& r : ev.rows) {
      rows.push_back({{"name", r.name},
                      {"gyro", sensor_json(r.error.gyro, "deg_h")},
                      {"accel", sensor_json(r.error.accel, "ug")}});
    }
    const CorrectionError& e = ev.rows.front().error;
    tests.push_back({{"file", ev.source},
                     {"samples", e.samples},
                     {"skipped", e.skipped},
                     {"windows", e.windows},
                     {"rows", rows}});
  }
  return {{"format", "imucal.evaluation"}, {"version", 1}, {"window_s", opt.window_s}, {"tests", tests}};
}

}  // namespace imucal::host::eval
