// Batch order of a pass over windows (stateful streams): see batch_order.hpp.
#include "train/batch_order.hpp"

#include <algorithm>

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;

Streams make_streams(const std::vector<Window>& w, std::size_t B) {
  Streams s;
  B = std::max<std::size_t>(1, std::min(B, w.size()));
  const std::size_t n = w.size(), steps = (n + B - 1) / B;
  for (std::size_t k = 0; k < steps; ++k) {
    std::vector<Window> batch(B);
    std::vector<bool> reset(B, true);
    for (std::size_t j = 0; j < B; ++j) {
      const std::size_t a = j * n / B, e = (j + 1) * n / B;
      if (a + k >= e) {
        batch[j] = Window{w.front().series, 0, 0};
        continue;
      }
      batch[j] = w[a + k];
      if (k > 0 && a + k - 1 < e) {
        const Window& p = w[a + k - 1];
        reset[j] = !(p.series == batch[j].series && p.start + p.len == batch[j].start);
      }
    }
    s.batches.push_back(std::move(batch));
    s.reset.push_back(std::move(reset));
  }
  return s;
}

void carry_state(Network& net, const std::vector<bool>& reset) {
  std::vector<MatrixXd> h, c;
  net.final_state(h, c);
  for (std::size_t l = 0; l < h.size(); ++l) {
    for (std::size_t j = 0; j < reset.size(); ++j) {
      if (reset[j] && h[l].size() > 0) {
        h[l].col(static_cast<Index>(j)).setZero();
        c[l].col(static_cast<Index>(j)).setZero();
      }
    }
  }
  net.set_initial_state(std::move(h), std::move(c));
}

}  // namespace imucal::host::train
