// Reading typed values out of a parsed JSON document (the calibration, model, training-config and
// IMU-spec files), every failure an InputError that names the file and the key path the user wrote
// ("gyro.bias", "nn.layers[2].weight[0]"), in one of two shapes:
//   KeyStyle::kQuoted     "SOURCE: 'KEY' WHAT"       e.g. "cal.json: 'gyro.range' must be a number"
//   KeyStyle::kLabelled   "SOURCE: key 'KEY': WHAT"  e.g. "imu.json: key 'rate_hz': must be > 0"
//                                                    (docs/imu-spec.md)
// The checks and their WHAT texts are listed beside each function; where the two styles word a
// check differently, both are given (quoted / labelled).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace imucal::host {

class JsonReader {
 public:
  enum class KeyStyle { kQuoted, kLabelled };

  explicit JsonReader(const std::string& source, KeyStyle style = KeyStyle::kQuoted)
      : source_(source), style_(style) {}
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  // "must be an object"
  void object(const nlohmann::json& j, const std::string& key) const;
  // object(), then for the first member not in `allowed`: KEY.MEMBER (MEMBER at the top, key "")
  // "is not a known key (did you mean 'NEAREST'?)", or "... (known: A, B, ...)" when none is close
  // (io/nearest_name.hpp).
  void known_keys(const nlohmann::json& j, const std::string& key,
                  const std::set<std::string>& allowed) const;
  // "must be a string"
  std::string string(const nlohmann::json& j, const std::string& key) const;
  // "must be a non-empty array of strings", then string() per entry (under KEY itself)
  std::vector<std::string> strings(const nlohmann::json& j, const std::string& key) const;
  // "must be true or false"
  bool boolean(const nlohmann::json& j, const std::string& key) const;

  // "must be a number" (any value the document holds)
  double number(const nlohmann::json& j, const std::string& key) const;
  // number(), then "is not finite" / "must be finite"
  double finite(const nlohmann::json& j, const std::string& key) const;
  // finite(), then "must be >= 0"
  double non_negative(const nlohmann::json& j, const std::string& key) const;
  // finite(), then "must be > 0"
  double positive(const nlohmann::json& j, const std::string& key) const;
  // number(), then "= VALUE is outside [LO, HI]" (NaN is outside; numbers as JSON writes them)
  double number_in(const nlohmann::json& j, const std::string& key, double lo, double hi) const;
  // "must be an integer", then "= VALUE is outside [LO, HI]"
  int integer_in(const nlohmann::json& j, const std::string& key, long long lo, long long hi) const;

  // [x, y, z]: "must be an array of 3 numbers" / "must be an array of 3 numbers [x, y, z]",
  // then finite() per entry KEY[i].
  Eigen::Vector3d vec3(const nlohmann::json& j, const std::string& key) const;
  // [[row0], [row1], [row2]]: "must be 3 rows of 3 numbers", per row KEY[r] vec3()'s check /
  // "must be a row of 3 numbers", then finite() per entry KEY[r][c].
  Eigen::Matrix3d mat3(const nlohmann::json& j, const std::string& key) const;
  // n numbers: "must be an array", "has N entries, expected n", per entry KEY[i] number(), then
  // for any non-finite entry KEY "has a non-finite value".
  std::vector<double> numbers(const nlohmann::json& j, const std::string& key, std::size_t n) const;
  // rows x cols numbers, row-major: "must be ROWS rows of COLS", then numbers() per row KEY[r].
  std::vector<double> number_rows(const nlohmann::json& j, const std::string& key, std::size_t rows,
                                  std::size_t cols) const;

 private:
  std::string source_;
  KeyStyle style_;
};

}  // namespace imucal::host
