// ${S:x}, ${E:n}, ${N:n} expansion (substitute.hpp).
#include "experiment/substitute.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "io/errors.hpp"

namespace imucal::host::experiment {

namespace {

// One "${K:v}" body (K:v) -> its value; `is_int` says whether it is a count.
double value_of(const std::string& body, double scale, const std::string& where, bool& is_int) {
  if (body.size() < 3 || body[1] != ':' || (body[0] != 'S' && body[0] != 'E' && body[0] != 'N'))
    throw InputError(where + ": '${" + body + "}' is not a scale variable (use ${S:x}, ${E:n} or ${N:n})");
  char* end = nullptr;
  const double v = std::strtod(body.c_str() + 2, &end);
  if (end == body.c_str() + 2 || *end != '\0' || !std::isfinite(v) || v <= 0)
    throw InputError(where + ": '${" + body + "}': expected a number > 0 after '" + body.substr(0, 2) + "'");
  is_int = body[0] != 'S';
  if (!is_int) return v * scale;
  return std::max(1.0, std::round(v * scale));
}

std::string format(double v, bool is_int) {
  char buf[64];
  if (is_int)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string expand(const std::string& text, double scale, const std::string& where) {
  std::string out;
  std::size_t p = 0;
  while (true) {
    const std::size_t a = text.find("${", p);
    if (a == std::string::npos) break;
    const std::size_t b = text.find('}', a);
    if (b == std::string::npos) throw InputError(where + ": '" + text.substr(a) + "': '${' without '}'");
    bool is_int = false;
    const double v = value_of(text.substr(a + 2, b - a - 2), scale, where, is_int);
    out += text.substr(p, a - p) + format(v, is_int);
    p = b + 1;
  }
  return out + text.substr(p);
}

nlohmann::json expand_json(const nlohmann::json& doc, double scale, const std::string& where) {
  if (doc.is_string()) {
    const std::string s = doc.get<std::string>();
    if (s.size() > 3 && s.rfind("${", 0) == 0 && s.back() == '}' && s.find("${", 2) == std::string::npos) {
      bool is_int = false;
      const double v = value_of(s.substr(2, s.size() - 3), scale, where, is_int);
      if (is_int) return static_cast<long long>(v);
      return v;
    }
    return expand(s, scale, where);
  }
  if (doc.is_array() || doc.is_object()) {
    nlohmann::json out = doc;
    for (auto it = out.begin(); it != out.end(); ++it) *it = expand_json(*it, scale, where);
    return out;
  }
  return doc;
}

}  // namespace imucal::host::experiment
