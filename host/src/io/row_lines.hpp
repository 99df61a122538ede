// The source line (1-based) of each row of a recording, for messages ("FILE:LINE: ..."). Stored as
// runs of consecutive lines -- a file's rows follow each other except where a comment or a blank
// line interrupts them -- so 10^7 rows cost a few bytes instead of 80 MB (one size_t each).
// Vector-like where the readers and tests use it: push_back, size, empty, operator[] (O(log runs)).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace imucal::host {

class RowLines {
 public:
  void push_back(std::size_t line) {
    if (runs_.empty() || line != last_ + 1) runs_.push_back({n_, line});
    last_ = line;
    ++n_;
  }
  // Rows on lines first_line, first_line + 1, ..., first_line + count - 1 (count may be 0).
  void push_run(std::size_t first_line, std::size_t count) {
    if (count == 0) return;
    push_back(first_line);
    last_ = first_line + count - 1;
    n_ += count - 1;
  }
  std::size_t size() const noexcept { return n_; }
  bool empty() const noexcept { return n_ == 0; }
  // The line of `row` (< size()).
  std::size_t operator[](std::size_t row) const {
    auto it = std::upper_bound(runs_.begin(), runs_.end(), row,
                               [](std::size_t r, const Run& run) { return r < run.first_row; });
    --it;
    return it->first_line + (row - it->first_row);
  }
  std::size_t runs() const noexcept { return runs_.size(); }

 private:
  struct Run {
    std::size_t first_row, first_line;
  };
  std::vector<Run> runs_;
  std::size_t n_ = 0, last_ = 0;
};

}  // namespace imucal::host
