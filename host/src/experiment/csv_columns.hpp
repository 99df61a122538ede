// Numeric columns of an imucal csv recording by name (comment lines skipped, the first other line
// the header), for the summaries: enough for the simulator's and `apply`'s outputs. `nan` reads
// as NaN. A missing column or a non-number is an InputError naming the file, line and column.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace imucal::host::experiment {

using Columns = std::map<std::string, std::vector<double>>;

Columns read_columns(const std::string& path, const std::vector<std::string>& names);

// Window means of a recording (the thesis's "averaging the static regions", 5.3.4): consecutive
// runs of W rows over which every true_g* stays within 1e-3 rad/s and every true_a* within
// 2e-2 m/s^2 of the run's first row, with finite truth, each become one row of the column means
// (`label` kept from the run's first row, other text columns too); a partial run is dropped.
// Metadata lines are copied, but rate_hz becomes rate_hz / W (the means' nominal rate) and
// window_means_samples = W is added (the readers then take the slow t as meant). Returns the
// number of rows written.
std::size_t write_window_means(const std::string& in, const std::string& out, std::size_t w);

}  // namespace imucal::host::experiment
