// The scale variables of an experiment config, expanded before a step runs:
//   ${S:x}  a duration factor: x * K            (printed with 6 significant digits)
//   ${E:n}  an epoch count:    max(1, round(n * K))
//   ${N:n}  a count of items:  max(1, round(n * K))  (levels, windows; same rule as E)
// K is `--scale` (1 = the config's documented size). In a written JSON document a string that is
// exactly one ${...} becomes a number; other strings are expanded in place. Anything else after
// "${" is refused naming the text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace imucal::host::experiment {

std::string expand(const std::string& text, double scale, const std::string& where);
nlohmann::json expand_json(const nlohmann::json& doc, double scale, const std::string& where);

}  // namespace imucal::host::experiment
