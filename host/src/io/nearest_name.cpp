#include "io/nearest_name.hpp"

#include <algorithm>
#include <cctype>

namespace imucal::host {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::size_t edit_distance(const std::string& a_in, const std::string& b_in) {
  const std::string a = lower(a_in), b = lower(b_in);
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: edits between a[0, i) and b[0, j) (optimal string alignment).
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> nearest_name(const std::string& wrong, const std::vector<std::string>& valid) {
  std::optional<std::string> best;
  std::size_t best_d = 0;
  const std::string w = lower(wrong);
  for (const std::string& v : valid) {
    const std::string lv = lower(v);
    const bool prefix = w.size() >= 3 && (lv.rfind(w, 0) == 0 || w.rfind(lv, 0) == 0);
    const std::size_t d = edit_distance(wrong, v);
    const std::size_t limit = std::max<std::size_t>(1, std::min(w.size(), lv.size()) / 3);
    if (d > limit && !prefix) continue;
    if (!best || d < best_d) {
      best = v;
      best_d = d;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& wrong, const std::vector<std::string>& valid) {
  const std::optional<std::string> n = nearest_name(wrong, valid);
  return n ? " (did you mean '" + *n + "'?)" : "";
}

}  // namespace imucal::host
