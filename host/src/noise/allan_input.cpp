// Input of `imucal allan`; see allan_input.hpp.
#include "noise/allan_input.hpp"

#include <cmath>
#include <cstdlib>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

// Counts have no SI unit for the deviations and the noise terms: refused, saying what to give.
void require_si(const Recording& rec, const std::string& axis) {
  const SensorKind k = kind_of_axis(axis);
  if (k == SensorKind::gyro && rec.metadata_or("gyro_units", "rad/s") == "counts") {
    throw InputError(rec.source + ": gyro '" + axis +
                     "' is in counts: give --gyro-counts-per-deg-s N (the nominal sensitivity), or read it "
                     "with --gyro-units rad/s --scale K (rad/s per count) --columns gx,gy,gz");
  }
  if (k == SensorKind::accel && rec.metadata_or("accel_units", "m/s2") == "counts") {
    throw InputError(rec.source + ": accel '" + axis +
                     "' is in counts: give --accel-counts-per-g N (the nominal sensitivity), or read it "
                     "with --accel-units m/s2 --scale K (m/s^2 per count) --columns ax,ay,az");
  }
}

std::vector<double> text_column(const Recording& rec, const std::string& name) {
  const std::vector<std::string>& cells = rec.text.at(name);
  std::vector<double> out;
  out.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    char* end = nullptr;
    const double v = std::strtod(cells[i].c_str(), &end);
    if (cells[i].empty() || end != cells[i].c_str() + cells[i].size() || !std::isfinite(v)) {
      throw InputError(where(rec.source, rec.line_of(i)) + "column '" + name +
                       "': expected a finite number, got '" + cells[i] + "'");
    }
    out.push_back(v);
  }
  return out;
}

void transform(std::vector<double>& v, long double offset, long double scale) {
  if (offset == 0.0L && scale == 1.0L) return;  // (x - 0) * 1 is x exactly: skip the pass
  for (double& x : v) x = static_cast<double>((static_cast<long double>(x) - offset) * scale);
}

}  // namespace

AllanInput load_allan_input(const std::string& path, const AllanInputOptions& opt) {
  AllanInput in;
  in.source = opt.format == "imutk" ? opt.read.acc_path + " + " + opt.read.gyro_path : path;
  std::optional<double> tau0 = opt.tau0_s;
  if (!tau0 && opt.rate_hz) tau0 = 1.0 / *opt.rate_hz;
  const bool column = opt.format == "column" || opt.format == "npy";  // offset/scale applied in the reader
  readers::ReadOptions ro = opt.read;
  ro.need_sensors = false;
  ro.make_time = false;  // only the rate is used here: no 8-bytes-a-row t column made from it
  ro.allow_non_finite = false;
  ro.rate_hz = tau0 ? std::optional<double>(1.0 / *tau0) : std::nullopt;
  if (column) {
    ro.column_offset = opt.offset;
    ro.column_scale = opt.scale;
  }
  // Warnings wait until the input is accepted: a refused gap is one error line, not two.
  std::vector<std::string> warnings;
  ro.warn = [&warnings](const std::string& m) { warnings.push_back(m); };
  Recording rec = readers::read_recording(opt.format, path, ro);
  in.sensor_id = rec.metadata_or("sensor_id", "");
  if (in.sensor_id == "unknown") in.sensor_id.clear();
  const std::string dropped = rec.metadata_or("dropped_samples", "0");
  if (dropped != "0") {
    throw InputError(rec.source + ": " + dropped + " dropped samples (gaps in the sample counter, " +
                     rec.metadata_or("dropped_gaps", "?") + " gaps, longest " +
                     rec.metadata_or("longest_gap_samples", "?") + " samples, the first before line " +
                     rec.metadata_or("first_gap_line", "?") +
                     "): Allan analysis needs uniform samples and imucal does not fill gaps; analyse a "
                     "gap-free stretch (e.g. the rows before that line)");
  }
  std::vector<std::string> names = opt.columns;
  if (names.empty()) {
    if (rec.has("value")) names.emplace_back("value");
    for (const char* a : kSensorColumns) {
      if (rec.has(a)) names.emplace_back(a);
    }
    if (names.empty()) {
      throw InputError(rec.source + ": no gx gy gz ax ay az column; name the columns with --columns");
    }
  }
  if (!tau0 && rec.has(kTimeColumn) && rec.rows() >= 2) {
    const std::vector<double>& t = rec.col(kTimeColumn);
    tau0 = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    // Allan analysis needs uniform sampling: a dropped or doubled sample shows as a step far
    // from the mean (timestamp jitter within +-50 % is accepted).
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double step = t[i] - t[i - 1];
      if (step > 1.5 * *tau0 || step < 0.5 * *tau0) {
        throw InputError(where(rec.source, rec.line_of(i)) + "column 't': step " + format_number(step) +
                         " s against a mean of " + format_number(*tau0) +
                         " s (gap or irregular sampling; Allan analysis needs uniform samples,"
                         " give --rate to override)");
      }
    }
  }
  if (rec.text.count(kLabelColumn) != 0) {
    for (const std::string& l : rec.text.at(kLabelColumn)) ++in.label_counts[l];
    rec.text.erase(kLabelColumn);
  }
  for (const std::string& n : names) {
    std::vector<double> v;
    if (rec.has(n)) {
      v = std::move(rec.col(n));
      rec.numeric.erase(n);
    } else if (rec.text.count(n) != 0) {
      v = text_column(rec, n);
    } else {
      throw InputError(rec.source + ": no column '" + n + "'");
    }
    require_si(rec, n);
    if (!column) transform(v, opt.offset, static_cast<long double>(opt.scale));
    in.axes.emplace_back(n, std::move(v));
  }
  if (!tau0) {
    throw InputError(rec.source + ": no sample interval: give --rate HZ or --tau0 S" +
                     std::string(column ? "" : " (or a `t` column)"));
  }
  if (!(*tau0 > 0.0) || !std::isfinite(*tau0)) {
    throw InputError(rec.source + ": sample interval must be positive and finite");
  }
  in.tau0 = *tau0;
  if (opt.read.warn)
    for (const std::string& w : warnings) opt.read.warn(w);
  return in;
}

}  // namespace imucal::host::noise
