// The order in which one pass visits a list of windows in batches of B windows:
//   chunked  (stateless):  batch k = windows [k B, min((k + 1) B, n))
//   streams  (stateful LSTM, truncated BPTT across windows): the windows (in time order) dealt into
//            B contiguous streams; batch k holds the k-th window of every stream (an empty window
//            where a stream is shorter). reset[k][j]: stream j's state starts from zero at batch k
//            (first batch, or its window does not continue the previous one of the stream).
#pragma once

#include <cstddef>
#include <vector>

#include "train/dataset.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

struct Streams {
  std::vector<std::vector<Window>> batches;
  std::vector<std::vector<bool>> reset;
};

// B is clamped to [1, w.size()]; w must not be empty.
Streams make_streams(const std::vector<Window>& w, std::size_t B);

// Carries the network's final state into the next batch, zeroing the columns that reset.
void carry_state(Network& net, const std::vector<bool>& reset);

}  // namespace imucal::host::train
