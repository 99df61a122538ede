#include "cli/numeric_checks.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace imucal::host::checks {
namespace {

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A validator accepting a finite number for which ok(v) holds; `what` completes
// "must be a finite number ...".
CLI::Validator number_check(const std::string& name, const std::string& what,
                            std::function<bool(double)> ok) {
  return CLI::Validator(
      [what, ok](std::string& in) -> std::string {
        const char* s = in.c_str();
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        while (end && (*end == ' ' || *end == '\t')) ++end;
        if (end == s || *end != '\0' || !std::isfinite(v) || !ok(v))
          return "must be a finite number" + what + ", got '" + in + "'";
        return "";
      },
      name);
}

}  // namespace

CLI::Validator finite() {
  return number_check("FINITE", "", [](double) { return true; });
}
CLI::Validator positive() {
  return number_check("> 0", " > 0", [](double v) { return v > 0; });
}
CLI::Validator non_negative() {
  return number_check(">= 0", " >= 0", [](double v) { return v >= 0; });
}
CLI::Validator non_zero() {
  return number_check("!= 0", " other than 0", [](double v) { return v != 0; });
}
CLI::Validator in_range(double lo, double hi) {
  const std::string r = "[" + text(lo) + ", " + text(hi) + "]";
  return number_check("in " + r, " in " + r, [lo, hi](double v) { return v >= lo && v <= hi; });
}

}  // namespace imucal::host::checks
