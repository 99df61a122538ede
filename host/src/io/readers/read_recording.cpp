#include "io/readers/read_recording.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/readers/time_base.hpp"

namespace imucal::host::readers {
namespace {

// The unit flags made consistent: a nominal sensitivity means the file holds counts.
Units checked_units(const Units& in) {
  Units u = in;
  if (u.gyro_counts_per_deg_s) {
    if (!(*u.gyro_counts_per_deg_s > 0.0) || !std::isfinite(*u.gyro_counts_per_deg_s))
      throw InputError("--gyro-counts-per-deg-s must be a positive number of counts per deg/s (e.g. 131)");
    if (u.gyro && *u.gyro != GyroUnit::kCounts) {
      throw InputError("--gyro-counts-per-deg-s converts counts, but --gyro-units is " + unit_name(*u.gyro) +
                       ": drop one of them");
    }
    u.gyro = GyroUnit::kCounts;
  }
  if (u.accel_counts_per_g) {
    if (!(*u.accel_counts_per_g > 0.0) || !std::isfinite(*u.accel_counts_per_g))
      throw InputError("--accel-counts-per-g must be a positive number of counts per g (e.g. 16384)");
    if (u.accel && *u.accel != AccelUnit::kCounts) {
      throw InputError("--accel-counts-per-g converts counts, but --accel-units is " + unit_name(*u.accel) +
                       ": drop one of them");
    }
    u.accel = AccelUnit::kCounts;
  }
  return u;
}

// The unit a csv's metadata key names, for a csv read without unit flags.
template <typename Unit>
Unit metadata_unit(const Recording& r, const char* key, Unit fallback,
                   std::optional<Unit> (*from_name)(const std::string&), const std::string& names) {
  auto it = r.metadata.find(key);
  if (it == r.metadata.end()) return fallback;
  if (const auto u = from_name(it->second)) return *u;
  throw InputError(r.source + ": metadata " + key + "=" + it->second + ": expected " + names +
                   " (or give --" + (key[0] == 'g' ? "gyro" : "accel") + "-units)");
}

// Multiplies the sensor columns present by their SI factors and records the held units.
void hold_units(Recording& r, GyroUnit g, AccelUnit a) {
  const double gk = si_factor(g), ak = si_factor(a);
  for (const char* c : kGyroColumns)
    if (r.has(c) && gk != 1.0)
      for (double& v : r.col(c)) v *= gk;
  for (const char* c : kAccelColumns)
    if (r.has(c) && ak != 1.0)
      for (double& v : r.col(c)) v *= ak;
  r.metadata["gyro_units"] = unit_name(held_unit(g));
  r.metadata["accel_units"] = unit_name(held_unit(a));
  r.metadata["gyro_units_in_file"] = unit_name(g);
  r.metadata["accel_units_in_file"] = unit_name(a);
}

// csv and column: the file's numbers in the flags' units, else the metadata's, else SI.
void text_table_units(Recording& r, const Units& u) {
  const GyroUnit g = u.gyro ? *u.gyro
                            : metadata_unit<GyroUnit>(r, "gyro_units", GyroUnit::kRadPerS,
                                                      gyro_unit_from_name, gyro_unit_names_text());
  const AccelUnit a = u.accel ? *u.accel
                              : metadata_unit<AccelUnit>(r, "accel_units", AccelUnit::kMPerS2,
                                                         accel_unit_from_name, accel_unit_names_text());
  hold_units(r, g, a);
}

// Counts to SI with the nominal sensitivities (see the header).
void apply_nominal_scale(Recording& r, const Units& u) {
  if (u.gyro_counts_per_deg_s) {
    const double k = kDegToRad / *u.gyro_counts_per_deg_s;
    for (const char* c : kGyroColumns)
      if (r.has(c))
        for (double& v : r.col(c)) v *= k;
    r.metadata["gyro_units"] = unit_name(GyroUnit::kRadPerS);
    r.metadata["gyro_counts_per_deg_s"] = format_number(*u.gyro_counts_per_deg_s);
  }
  if (u.accel_counts_per_g) {
    const double k = kStandardGravity / *u.accel_counts_per_g;
    for (const char* c : kAccelColumns)
      if (r.has(c))
        for (double& v : r.col(c)) v *= k;
    r.metadata["accel_units"] = unit_name(AccelUnit::kMPerS2);
    r.metadata["accel_counts_per_g"] = format_number(*u.accel_counts_per_g);
  }
}

Recording read_text_table(const std::string& format, const std::string& path, const ReadOptions& opt,
                          const Units& u) {
  Recording r;
  if (format == "csv") {
    CsvReadOptions c;
    c.allow_non_finite = opt.allow_non_finite;
    r = read_csv(path, c);
  } else if (format == "npy") {
    r = read_npy(path, opt.column_names, opt.column_offset, opt.column_scale, opt.allow_non_finite);
  } else {
    r = read_column_table(path, opt.column_names, opt.column_offset, opt.column_scale);
  }
  if (opt.need_sensors) {
    if ((format == "column" || format == "npy") && r.has("value") && !r.has(kGyroColumns[0])) {
      throw InputError(path +
                       ": a column file with one series ('value'); this command needs gx gy gz ax ay "
                       "az: name the fields with --column-names (e.g. t,gx,gy,gz,ax,ay,az)");
    }
    r.require(column_list(kSensorColumns));
  }
  text_table_units(r, u);
  r.metadata["format"] = format;
  return r;
}

// An IMU's t (a recording with gyro or accel columns) stepping by 0.5 or more (2 Hz or less; the median step,
// so dropped samples do not count): most likely milliseconds (or us, ns) read as seconds, which would scale
// every rate-based quantity by 1000. Refused, naming --time-unit (given, even as s, it is not checked),
// unless the file's rate_hz metadata states that slow rate, or its window_means_samples metadata says it
// holds window means (imucal experiment's, experiment/csv_columns.hpp).
void refuse_slow_time(const Recording& r) {
  const std::vector<double>& t = r.col(kTimeColumn);
  if (t.size() < 3) return;
  const double step = median_step(t);
  if (!(step >= 0.5)) return;
  if (r.metadata.count("window_means_samples")) return;     // a file of window means says so
  const std::string stated = r.metadata_or("rate_hz", "");  // a slow rate the file states is meant
  char* end = nullptr;
  const double rate = stated.empty() ? 0.0 : std::strtod(stated.c_str(), &end);
  if (rate > 0.0 && std::abs(step * rate - 1.0) <= kRateAgreement) return;
  char b[320];
  std::snprintf(b, sizeof b,
                "column t steps by %.4g (the median step): %.4g Hz if it is in s, slow for an IMU; %.4g Hz "
                "if in ms, %.4g Hz if in us, %.4g Hz if in ns: give --time-unit ms, us or ns, the one "
                "that gives the sensor's rate (or --time-unit s if it really is seconds)",
                step, 1.0 / step, 1e3 / step, 1e6 / step, 1e9 / step);
  throw InputError(r.source + ": " + b);
}

}  // namespace

std::vector<std::string> format_names() {
  return {"csv", "imutk", "imucal", "cuyo", "xsens", "euroc", "column", "npy"};
}

std::string format_names_text() { return "csv, imutk, imucal, cuyo, xsens, euroc, column or npy"; }

Recording read_recording(const std::string& format, const std::string& path, const ReadOptions& opt) {
  const Units u = checked_units(opt.units);
  Recording r;
  if (format == "csv" || format == "column" || format == "npy")
    r = read_text_table(format, path, opt, u);
  else if (format == "imucal")
    r = read_imucal(path, opt.rate_hz, u);
  else if (format == "cuyo")
    r = read_cuyo(path, opt.rate_hz, u);
  else if (format == "xsens")
    r = read_xsens(path, opt.rate_hz, u);
  else if (format == "euroc")
    r = read_euroc(path, u);
  else if (format == "imutk")
    r = read_imutk(opt.acc_path, opt.gyro_path, u);
  else
    throw InputError("unknown --format '" + format + "' (expected " + format_names_text() + ")");
  apply_nominal_scale(r, u);
  const bool own_t = format == "csv" || format == "column" || format == "npy" || format == "imutk";
  if (opt.time_scale != 1.0 && !own_t) {
    throw InputError(path +
                     ": --time-unit applies to a t column of the file's own numbers (csv, column, npy, "
                     "imutk); --format " +
                     format + " makes its t in seconds itself");
  }
  const bool file_time = r.has(kTimeColumn);
  if (file_time && opt.time_scale != 1.0)
    for (double& v : r.col(kTimeColumn)) v *= opt.time_scale;
  bool imu = false;  // IMU columns (not a clock's `value`): the slow-t check applies
  for (int i = 0; i < 3; ++i) imu = imu || r.has(kGyroColumns[i]) || r.has(kAccelColumns[i]);
  if (file_time && imu && !opt.time_unit_given) refuse_slow_time(r);
  const std::optional<double> rate = opt.rate_for_untimed_only && file_time ? std::nullopt : opt.rate_hz;
  if (r.has(kTimeColumn) || r.has(kCounterColumn) || rate || opt.need_sensors)
    settle_time_base(r, rate, opt.warn, opt.make_time);
  return r;
}

std::vector<Recording> read_recordings(const std::string& format, const std::vector<std::string>& paths,
                                       const ReadOptions& opt) {
  std::vector<Recording> out;
  if (format == "imutk") {
    out.push_back(read_recording(format, "", opt));
    return out;
  }
  if (paths.empty()) throw InputError("--format " + format + " needs -i FILE");
  for (const auto& p : paths) out.push_back(read_recording(format, p, opt));
  return out;
}

std::string describe_recording(const Recording& rec) {
  std::string s = std::to_string(rec.rows()) + " samples";
  const std::string rate = rec.metadata_or("rate_hz", "");
  if (!rate.empty()) {
    s += ", " + rate + " Hz";
  } else if (rec.has(kTimeColumn) && rec.rows() > 1) {
    const auto& t = rec.col(kTimeColumn);
    char b[48];
    std::snprintf(b, sizeof b, ", %.6g Hz (mean step)", double(t.size() - 1) / (t.back() - t.front()));
    s += b;
  }
  s += ", gyro " + rec.metadata_or("gyro_units", "?") + ", accel " + rec.metadata_or("accel_units", "?");
  const std::string dropped = rec.metadata_or("dropped_samples", "");
  if (!dropped.empty()) {
    s += ", " + dropped + " dropped samples";
    if (dropped != "0") {
      s += " in " + rec.metadata_or("dropped_gaps", "?") + " gaps (longest " +
           rec.metadata_or("longest_gap_samples", "?") + ")";
    }
  }
  const std::string gaps = rec.metadata_or("time_gaps", "0");
  if (gaps != "0" && dropped.empty()) s += ", " + gaps + " gaps in t";
  const std::string src = rec.metadata_or("time_source", "t");
  s += src == "t" ? ", t from the file" : ", t = " + src + " / rate";
  return s;
}

}  // namespace imucal::host::readers
