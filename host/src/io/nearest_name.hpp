// The nearest of a set of valid names to a misspelt one, for "did you mean" hints in error
// messages (unknown JSON keys, subcommands, flags). Distance: Levenshtein (insertions, deletions,
// substitutions; case-insensitive), plus one transposition of neighbours counted as one edit.
// A name is offered only when it is close: at most max(1, length / 3) edits, or when one name is
// a prefix of the other (`--meth` -> `--method`).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace imucal::host {

std::size_t edit_distance(const std::string& a, const std::string& b);
std::optional<std::string> nearest_name(const std::string& wrong, const std::vector<std::string>& valid);
// " (did you mean 'X'?)" or "" when no valid name is close.
std::string did_you_mean(const std::string& wrong, const std::vector<std::string>& valid);

}  // namespace imucal::host
