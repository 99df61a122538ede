// The training progress bar: see progress_bar.hpp.
#include "train/progress_bar.hpp"

#include <string>

namespace imucal::host::train {

void ProgressBar::on_batch(const BatchProgress& p) {
  if (!(p.counted % 8 == 0 || p.done >= p.total)) return;
  const int width = 30;
  const int filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
  const int digits = static_cast<int>(std::to_string(max_epochs_).size());
  std::fprintf(out_, "\repoch %*d/%d [", digits, p.epoch, max_epochs_);
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : '.', out_);
  std::fprintf(out_, "] loss %.4g ", p.mean_loss);
  std::fflush(out_);
}

void ProgressBar::finish() { std::fputc('\n', out_); }

}  // namespace imucal::host::train
