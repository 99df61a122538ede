// The time base of a recording, after its format reader (read_recording.hpp):
//   t        the file's time column (s), kept when present;
//   counter  an integer sample counter (column `counter`), +1 per sample at the nominal rate. It
//            wraps at 2^16 when every value is below 65536, else at 2^32: a decrease by more than
//            half the modulus is a wrap, any other decrease or a repeat is an error.
//            Without t: t = (counter - counter_0) / rate (rate required).
//   neither  t = row / rate (rate required).
// Dropped samples: a counter step k > 1 is k - 1 dropped samples. Gaps in t: a step above 1.5
// nominal periods T (T = 1 / rate when the rate is known, else the median step) is a gap of
// round(step / T) - 1 samples. With both t and a counter, a row whose t step differs from
// k T by more than T / 2 is a disagreement (reported; t is kept).
// An explicit rate_hz beside the file's t is refused when the two differ (kRateAgreement).
// Metadata set: time_source (counter | row: when t was made here), dropped_samples, dropped_gaps,
// longest_gap_samples, first_gap_line (with a counter), time_gaps (when t has gaps), rate_hz when a rate was
// given.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/recording.hpp"

namespace imucal::host::readers {

inline constexpr const char* kCounterColumn = "counter";
// An explicit rate (--rate) beside the file's t must match its mean step (the steps within 1.5
// median steps: gaps left out) within this fraction
// (2 %: a crystal is off by 1e-4; a wrong --rate by a factor); else InputError naming both.
inline constexpr double kRateAgreement = 0.02;

struct TimeBaseReport {
  std::string time_source;             // t | counter | row
  std::size_t dropped_samples = 0;     // counter gaps: samples missing
  std::size_t dropped_gaps = 0;        // counter gaps: how many
  std::size_t longest_gap = 0;         // counter gaps: most samples missing in one gap
  std::size_t first_gap_row = 0;       // row after the first gap (counter, else t)
  std::size_t time_gaps = 0;           // steps of t above 1.5 periods
  std::size_t time_gap_samples = 0;    // samples those steps would hold
  std::size_t disagreements = 0;       // rows where t and counter disagree
  std::size_t first_disagreement = 0;  // its row
  double period_s = 0.0;               // nominal period used, s (0: unknown)
};

// Completes t (see above), checks it and the counter, records the metadata, and hands one line
// per finding to `warn` (when set). Throws InputError naming the file and line on a counter that
// goes back or repeats, or a missing rate. make_time false: a recording with neither t nor a
// counter gets no t column (8 bytes a row that a command needing only the rate would not read),
// only its rate_hz and time_source = row metadata.
// The median of t's steps, s (0 for fewer than two samples): the sample period, whatever gaps hold.
double median_step(const std::vector<double>& t);

TimeBaseReport settle_time_base(Recording& rec, std::optional<double> rate_hz,
                                const std::function<void(const std::string&)>& warn, bool make_time = true);

}  // namespace imucal::host::readers
