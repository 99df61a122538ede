// The time base of a recording; see time_base.hpp.
#include "io/readers/time_base.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::readers {
namespace {

std::string at_row(const Recording& rec, std::size_t row) {
  const std::size_t line = rec.line_of(row);
  return line > 0 ? where(rec.source, line) : rec.source + ": row " + std::to_string(row + 1) + ": ";
}

// The counter unwrapped (see the header), as exact integers in doubles (< 2^53).
std::vector<double> unwrap_counter(const Recording& rec) {
  const std::vector<double>& raw = rec.col(kCounterColumn);
  double top = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const double v = raw[i];
    if (!(v >= 0.0) || v != std::floor(v) || v >= 4294967296.0) {
      throw InputError(at_row(rec, i) +
                       "column 'counter': expected an integer sample counter in 0 .. 2^32-1, got " +
                       format_number(v));
    }
    top = std::max(top, v);
  }
  const double modulus = top < 65536.0 ? 65536.0 : 4294967296.0;
  std::vector<double> u(raw.size());
  double offset = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (i > 0 && raw[i] <= raw[i - 1]) {
      if (raw[i - 1] - raw[i] > modulus / 2) {
        offset += modulus;
      } else {
        throw InputError(at_row(rec, i) + "column 'counter': " + format_number(raw[i]) + " after " +
                         format_number(raw[i - 1]) + " (a sample counter must increase; a wrap at " +
                         (modulus == 65536.0 ? "2^16" : "2^32") + " drops by more than half of it)");
      }
    }
    u[i] = raw[i] + offset;
  }
  return u;
}

std::string seconds(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

double median_step(const std::vector<double>& t) {
  std::vector<double> d;
  d.reserve(t.size());
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

TimeBaseReport settle_time_base(Recording& rec, std::optional<double> rate_hz,
                                const std::function<void(const std::string&)>& warn, bool make_time) {
  TimeBaseReport r;
  if (rate_hz && (!(*rate_hz > 0.0) || !std::isfinite(*rate_hz))) {
    throw InputError(rec.source + ": sample rate must be positive, got " + format_number(*rate_hz));
  }
  std::optional<double> rate = rate_hz;
  if (!rate) {
    auto it = rec.metadata.find("rate_hz");
    if (it != rec.metadata.end()) {
      char* end = nullptr;
      const double v = std::strtod(it->second.c_str(), &end);
      if (end != it->second.c_str() && *end == '\0' && v > 0.0 && std::isfinite(v)) rate = v;
    }
  }
  const std::size_t n = rec.rows();
  const bool has_counter = rec.has(kCounterColumn);
  std::vector<double> counter;
  if (has_counter) {
    counter = unwrap_counter(rec);
    for (std::size_t i = 1; i < n; ++i) {
      const auto k = static_cast<std::size_t>(counter[i] - counter[i - 1]);
      if (k > 1) {
        if (r.dropped_gaps == 0) r.first_gap_row = i;
        ++r.dropped_gaps;
        r.dropped_samples += k - 1;
        r.longest_gap = std::max(r.longest_gap, k - 1);
      }
    }
  }
  if (!rec.has(kTimeColumn)) {
    if (!rate) {
      throw InputError(rec.source + ": no 't' column: pass --rate HZ (t = " +
                       (has_counter ? "counter" : "row") + " / rate)");
    }
    if (!make_time && !has_counter) {
      r.time_source = "row";
      r.period_s = 1.0 / *rate;
      rec.metadata["rate_hz"] = format_number(*rate);
      rec.metadata["time_source"] = r.time_source;
      return r;
    }
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = (has_counter ? counter[i] - counter[0] : double(i)) / *rate;
    rec.numeric[kTimeColumn] = std::move(t);
    rec.column_order.insert(rec.column_order.begin(), kTimeColumn);
    r.time_source = has_counter ? "counter" : "row";
  } else {
    r.time_source = "t";
  }
  if (rate) rec.metadata["rate_hz"] = format_number(*rate);
  const std::vector<double>& t = rec.col(kTimeColumn);
  r.period_s = rate ? 1.0 / *rate : median_step(t);
  if (rate_hz && r.time_source == "t" && n > 2) {  // --rate beside the file's own t: they must agree
    // The mean of the steps within 1.5 median steps (gaps left out): timestamps rounded coarser
    // than the period (104 Hz in ms: steps of 9 and 10 ms) average to the period, a median does not.
    const double med = median_step(t);
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const double d = t[i] - t[i - 1];
      if (d > 0.0 && d <= 1.5 * med) sum += d, ++count;
    }
    const double step = count > 0 ? sum / double(count) : med;
    if (!(std::abs(step * *rate_hz - 1.0) <= kRateAgreement)) {
      char b[256];
      std::snprintf(b, sizeof b,
                    ": --rate %.6g Hz disagrees with the file's t column (mean step %.6g s = %.6g Hz); "
                    "t is the file's own clock: drop --rate, or correct t",
                    *rate_hz, step, 1.0 / step);
      throw InputError(rec.source + b);
    }
  }
  const double T = r.period_s;
  if (r.time_source == "t" && T > 0.0) {
    for (std::size_t i = 1; i < n; ++i) {
      const double step = t[i] - t[i - 1];
      if (step > 1.5 * T) {
        if (r.time_gaps == 0 && r.dropped_gaps == 0) r.first_gap_row = i;
        ++r.time_gaps;
        r.time_gap_samples += static_cast<std::size_t>(std::llround(step / T)) - 1;
      }
      if (has_counter) {
        const double k = counter[i] - counter[i - 1];
        if (std::abs(step - k * T) > 0.5 * T) {
          if (r.disagreements == 0) r.first_disagreement = i;
          ++r.disagreements;
        }
      }
    }
  }
  if (r.time_source != "t") rec.metadata["time_source"] = r.time_source;
  if (has_counter) {
    rec.metadata["dropped_samples"] = std::to_string(r.dropped_samples);
    rec.metadata["dropped_gaps"] = std::to_string(r.dropped_gaps);
    rec.metadata["longest_gap_samples"] = std::to_string(r.longest_gap);
    if (r.dropped_gaps > 0 && rec.line_of(r.first_gap_row) > 0)
      rec.metadata["first_gap_line"] = std::to_string(rec.line_of(r.first_gap_row));
  }
  if (r.time_gaps > 0) rec.metadata["time_gaps"] = std::to_string(r.time_gaps);
  if (!warn) return r;
  if (r.dropped_gaps > 0) {
    const std::size_t i = r.first_gap_row;
    warn(at_row(rec, i) + std::to_string(r.dropped_samples) + " dropped samples in " +
         std::to_string(r.dropped_gaps) + " counter gaps (longest " + std::to_string(r.longest_gap) +
         " samples; the first here, counter " + format_number(rec.col(kCounterColumn)[i - 1]) + " -> " +
         format_number(rec.col(kCounterColumn)[i]) + ", t = " + seconds(t[i]) + " s); " +
         (r.time_source == "counter" ? "t is taken from the counter" : "t is the file's"));
  }
  if (r.time_gaps > 0 && !has_counter) {
    const std::size_t i = r.first_gap_row;
    warn(at_row(rec, i) + std::to_string(r.time_gaps) + " gaps in t longer than 1.5 sample periods (" +
         seconds(T) + " s" + (rate ? "" : ", the median step") + "), about " +
         std::to_string(r.time_gap_samples) + " samples missing; the first here, t " + seconds(t[i - 1]) +
         " -> " + seconds(t[i]) + " s");
  }
  if (r.disagreements > 0) {
    const std::size_t i = r.first_disagreement;
    warn(at_row(rec, i) + "t and counter disagree at " + std::to_string(r.disagreements) +
         " rows (the first here: t steps " + seconds(t[i] - t[i - 1]) + " s, the counter " +
         format_number(counter[i] - counter[i - 1]) + " x " + seconds(T) + " s" +
         (rate ? "" : " (median step)") + "); t is kept: check the rate (--rate) or the logger");
  }
  return r;
}

}  // namespace imucal::host::readers
