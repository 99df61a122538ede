#include "sim/simulate_stream.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/sensor_chain.hpp"
#include "sim/simulate.hpp"

namespace imucal::host::sim {
namespace {

// Where each csv column's cell comes from: a slot of the per-sample values, the counter or the label.
enum Source : int {
  kT,
  kG0,
  kG1,
  kG2,
  kA0,
  kA1,
  kA2,
  kTemp,
  kW0,
  kW1,
  kW2,
  kF0,
  kF1,
  kF2,
  kHeading,
  kValues,
  kCounter = kValues,
  kLabel
};

int source_of(const std::string& column) {
  if (column == "counter") return kCounter;
  if (column == kLabelColumn) return kLabel;
  if (column == kTimeColumn) return kT;
  if (column == kTempColumn) return kTemp;
  if (column == kTrueHeadingColumn) return kHeading;
  for (int i = 0; i < 6; ++i) {
    if (column == kSensorColumns[i]) return kG0 + i;
    if (column == kTruthColumns[i]) return kW0 + i;
  }
  throw InputError("simulate: internal: no source for the column '" + column + "'");
}

void append_number(std::string& out, double v) {
  if (std::isnan(v) || std::isinf(v)) {
    out += format_number(v);
    return;
  }
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  out.append(buf, p);
}

}  // namespace

std::size_t simulate_csv_stream(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                                const ScenarioOptions& opt, bool truth_columns, std::size_t chunk_rows,
                                const std::function<void(std::string_view)>& write) {
  Recording header = simulation_header(spec, scenario, seed, opt);
  if (!truth_columns) header = without_truth(std::move(header));
  std::vector<int> sources;
  for (const std::string& c : header.column_order) sources.push_back(source_of(c));

  std::string text = to_csv(header);  // metadata and the header line (no rows)
  write(text);
  text.clear();
  chunk_rows = std::max<std::size_t>(chunk_rows, 1);
  text.reserve(chunk_rows * 320);

  SensorChain chain(spec, scenario, seed, opt);
  SampleDrops drops(opt, noise_seed(seed, scenario));
  const bool defects = opt.writes_counter();
  std::size_t k = 0, rows = 0, in_chunk = 0;
  double v[kValues];
  scenario_stream(spec, scenario, opt, [&](const TruthSample& s) {
    chain.next(s.w, s.f, v[kT], v[kTemp], &v[kG0]);
    const std::size_t index = k++;
    if (defects && !drops.keep(v[kT])) return;
    for (int i = 0; i < 3; ++i) {
      v[kW0 + i] = s.w[i];
      v[kF0 + i] = s.f[i];
    }
    v[kHeading] = s.heading;
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (i) text += ',';
      const int src = sources[i];
      if (src == kCounter) {
        char buf[24];
        auto [p, ec] = std::to_chars(buf, buf + sizeof buf, index);
        (void)ec;
        text.append(buf, p);
      } else if (src == kLabel) {
        text += *s.label;
      } else {
        append_number(text, v[src]);
      }
    }
    text += '\n';
    ++rows;
    if (++in_chunk == chunk_rows) {
      write(text);
      text.clear();
      in_chunk = 0;
    }
  });
  if (rows == 0) throw InputError("simulate: the drop options removed every sample");
  if (!text.empty()) write(text);
  return rows;
}

double csv_row_bytes(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                     const ScenarioOptions& opt, bool truth_columns, std::size_t rows) {
  struct Enough {};  // stops the stream after its first chunk of rows
  bool header = true;
  std::size_t bytes = 0, lines = 0;
  try {
    simulate_csv_stream(spec, scenario, seed, opt, truth_columns, rows, [&](std::string_view text) {
      if (header) {  // the first write: metadata and the header line
        header = false;
        return;
      }
      bytes = text.size();
      lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
      throw Enough{};
    });
  } catch (const Enough&) {
  }
  return lines == 0 ? 0.0 : static_cast<double>(bytes) / static_cast<double>(lines);
}

}  // namespace imucal::host::sim
