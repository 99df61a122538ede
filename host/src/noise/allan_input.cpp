// Input of `imucal allan`; see allan_input.hpp.
#include "noise/allan_input.hpp"

#include <cmath>
#include <cstdlib>

#include "io/channels.hpp"
#include "io/column_reader.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

// SI per unit of --gyro-units / --accel-units; counts are refused (they have no SI factor).
double unit_factor(const std::string& axis, const AllanInputOptions& opt) {
  const SensorKind k = kind_of_axis(axis);
  if (k == SensorKind::gyro) {
    const std::optional<GyroUnit> u = gyro_unit_from_name(opt.gyro_units);
    if (u && *u != GyroUnit::kCounts) return si_factor(*u);
    throw InputError("--gyro-units: expected rad/s or deg/s, got '" + opt.gyro_units +
                     "' (raw counts: give --scale in rad/s per count)");
  }
  if (k == SensorKind::accel) {
    const std::optional<AccelUnit> u = accel_unit_from_name(opt.accel_units);
    if (u && *u != AccelUnit::kCounts) return si_factor(*u);
    throw InputError("--accel-units: expected m/s2 or g, got '" + opt.accel_units +
                     "' (raw counts: give --scale in m/s^2 per count)");
  }
  return 1.0;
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
  for (double& x : v) x = static_cast<double>((static_cast<long double>(x) - offset) * scale);
}

}  // namespace

AllanInput load_allan_input(const std::string& path, const AllanInputOptions& opt) {
  AllanInput in;
  in.source = path;
  std::optional<double> tau0 = opt.tau0_s;
  if (!tau0 && opt.rate_hz) tau0 = 1.0 / *opt.rate_hz;
  if (opt.format == "column") {
    if (!opt.columns.empty()) throw InputError("--columns applies to --format csv only");
    ColumnReadOptions c;
    c.offset = opt.offset;
    c.scale = opt.scale;
    in.axes.emplace_back("value", read_column(path, c));
  } else if (opt.format == "csv") {
    Recording rec = read_csv(path);
    std::vector<std::string> names = opt.columns;
    if (names.empty()) {
      for (const char* a : kSensorColumns) {
        if (rec.has(a)) names.emplace_back(a);
      }
      if (names.empty()) {
        throw InputError(path + ": no gx gy gz ax ay az column; name the columns with --columns");
      }
    }
    if (!tau0 && rec.has("t") && rec.rows() >= 2) {
      const std::vector<double>& t = rec.col("t");
      tau0 = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
      // Allan analysis needs uniform sampling: a dropped or doubled sample shows as a step far
      // from the mean (timestamp jitter within +-50 % is accepted).
      for (std::size_t i = 1; i < t.size(); ++i) {
        const double step = t[i] - t[i - 1];
        if (step > 1.5 * *tau0 || step < 0.5 * *tau0) {
          throw InputError(where(path, rec.line_of(i)) + "column 't': step " + format_number(step) +
                           " s against a mean of " + format_number(*tau0) +
                           " s (gap or irregular sampling; Allan analysis needs uniform samples,"
                           " give --rate to override)");
        }
      }
    }
    for (const std::string& n : names) {
      std::vector<double> v;
      if (rec.has(n)) {
        v = std::move(rec.col(n));
        rec.numeric.erase(n);
      } else if (rec.text.count(n) != 0) {
        v = text_column(rec, n);
      } else {
        throw InputError(path + ": no column '" + n + "'");
      }
      transform(v, opt.offset, static_cast<long double>(opt.scale) * unit_factor(n, opt));
      in.axes.emplace_back(n, std::move(v));
    }
  } else {
    throw InputError("--format: expected csv or column, got '" + opt.format + "'");
  }
  if (!tau0) {
    throw InputError(path + ": no sample interval: give --rate HZ or --tau0 S" +
                     std::string(opt.format == "csv" ? " (or a `t` column)" : ""));
  }
  if (!(*tau0 > 0.0) || !std::isfinite(*tau0)) {
    throw InputError(path + ": sample interval must be positive and finite");
  }
  in.tau0 = *tau0;
  return in;
}

}  // namespace imucal::host::noise
