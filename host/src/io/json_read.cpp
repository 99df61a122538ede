// The JSON value checks of json_read.hpp.
#include "io/json_read.hpp"

#include <cmath>

#include "io/errors.hpp"
#include "io/nearest_name.hpp"

namespace imucal::host {

using nlohmann::json;

namespace {

std::string indexed(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

}  // namespace

void JsonReader::fail(const std::string& key, const std::string& what) const {
  if (style_ == KeyStyle::kLabelled) throw InputError(source_ + ": key '" + key + "': " + what);
  throw InputError(source_ + ": '" + key + "' " + what);
}

void JsonReader::object(const json& j, const std::string& key) const {
  if (!j.is_object()) fail(key, "must be an object");
}

void JsonReader::known_keys(const json& j, const std::string& key,
                            const std::set<std::string>& allowed) const {
  object(j, key);
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (allowed.count(it.key())) continue;
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    std::string hint = did_you_mean(it.key(), names);
    if (hint.empty()) {
      for (const std::string& n : names) hint += (hint.empty() ? " (known: " : ", ") + n;
      hint += ")";
    }
    fail(key.empty() ? it.key() : key + "." + it.key(), "is not a known key" + hint);
  }
}

std::string JsonReader::string(const json& j, const std::string& key) const {
  if (!j.is_string()) fail(key, "must be a string");
  return j.get<std::string>();
}

std::vector<std::string> JsonReader::strings(const json& j, const std::string& key) const {
  if (!j.is_array() || j.empty()) fail(key, "must be a non-empty array of strings");
  std::vector<std::string> v;
  for (const auto& e : j) v.push_back(string(e, key));
  return v;
}

bool JsonReader::boolean(const json& j, const std::string& key) const {
  if (!j.is_boolean()) fail(key, "must be true or false");
  return j.get<bool>();
}

double JsonReader::number(const json& j, const std::string& key) const {
  if (!j.is_number()) fail(key, "must be a number");
  return j.get<double>();
}

double JsonReader::finite(const json& j, const std::string& key) const {
  const double v = number(j, key);
  if (!std::isfinite(v)) fail(key, style_ == KeyStyle::kLabelled ? "must be finite" : "is not finite");
  return v;
}

double JsonReader::non_negative(const json& j, const std::string& key) const {
  const double v = finite(j, key);
  if (v < 0) fail(key, "must be >= 0");
  return v == 0 ? 0.0 : v;  // -0 is 0: its sign bit would reach the blob (found by fuzz/)
}

double JsonReader::positive(const json& j, const std::string& key) const {
  const double v = finite(j, key);
  if (!(v > 0)) fail(key, "must be > 0");
  return v;
}

double JsonReader::number_in(const json& j, const std::string& key, double lo, double hi) const {
  const double v = number(j, key);
  if (!(v >= lo && v <= hi)) {
    fail(key, "= " + j.dump() + " is outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
  }
  return v;
}

int JsonReader::integer_in(const json& j, const std::string& key, long long lo, long long hi) const {
  if (!j.is_number_integer()) fail(key, "must be an integer");
  const long long v = j.get<long long>();
  if (v < lo || v > hi) {
    // j.dump(), not v: an unsigned value beyond LLONG_MAX does not fit v.
    fail(key, "= " + j.dump() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

Eigen::Vector3d JsonReader::vec3(const json& j, const std::string& key) const {
  if (!j.is_array() || j.size() != 3) {
    fail(key, style_ == KeyStyle::kLabelled ? "must be an array of 3 numbers [x, y, z]"
                                            : "must be an array of 3 numbers");
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = finite(j[i], indexed(key, i));
  return v;
}

Eigen::Matrix3d JsonReader::mat3(const json& j, const std::string& key) const {
  if (!j.is_array() || j.size() != 3) fail(key, "must be 3 rows of 3 numbers");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    const std::string row = indexed(key, r);
    if (style_ == KeyStyle::kQuoted) {
      m.row(r) = vec3(j[r], row).transpose();
      continue;
    }
    if (!j[r].is_array() || j[r].size() != 3) fail(row, "must be a row of 3 numbers");
    for (int c = 0; c < 3; ++c) m(r, c) = finite(j[r][c], indexed(row, c));
  }
  return m;
}

std::vector<double> JsonReader::numbers(const json& j, const std::string& key, std::size_t n) const {
  if (!j.is_array()) fail(key, "must be an array");
  if (j.size() != n) fail(key, "has " + std::to_string(j.size()) + " entries, expected " + std::to_string(n));
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const double x = number(j[i], indexed(key, i));
    if (!std::isfinite(x)) fail(key, "has a non-finite value");
    v.push_back(x);
  }
  return v;
}

std::vector<double> JsonReader::number_rows(const json& j, const std::string& key, std::size_t rows,
                                            std::size_t cols) const {
  if (!j.is_array() || j.size() != rows) {
    fail(key, "must be " + std::to_string(rows) + " rows of " + std::to_string(cols));
  }
  std::vector<double> out;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::vector<double> row = numbers(j[r], indexed(key, r), cols);
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

}  // namespace imucal::host
