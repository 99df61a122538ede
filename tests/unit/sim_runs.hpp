// Shared by the simulator's scenario tests: runs of equal labels in a recording (transitions,
// whose label is empty, left out) and noise-free scenario options with a duration scale.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace sim_test {

struct Run {
  std::string label;
  std::size_t begin, end;  // [begin, end)
};

inline std::vector<Run> labelled_runs(const imucal::host::Recording& rec) {
  std::vector<Run> runs;
  const auto& lab = rec.text.at("label");
  for (std::size_t k = 0; k < lab.size(); ++k) {
    if (lab[k].empty()) continue;
    if (!runs.empty() && runs.back().label == lab[k] && runs.back().end == k) {
      runs.back().end = k + 1;
    } else {
      runs.push_back({lab[k], k, k + 1});
    }
  }
  return runs;
}

inline imucal::host::sim::ScenarioOptions options(double scale) {
  imucal::host::sim::ScenarioOptions o;
  o.duration_scale = scale;
  o.noise = false;
  return o;
}

}  // namespace sim_test
