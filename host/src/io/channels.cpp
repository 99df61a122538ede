// The channel table of channels.hpp, checked against the runtime's channel order.
#include "io/channels.hpp"

#include <cstdint>

#include "imucal/nn/network.hpp"

namespace imucal::host {
namespace {

constexpr bool same_text(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

// text == prefix + rest
constexpr bool is_concatenation(const char* text, const char* prefix, const char* rest) {
  for (; *prefix != '\0'; ++prefix, ++text) {
    if (*text != *prefix) return false;
  }
  return same_text(text, rest);
}

constexpr bool truth_columns_match() {
  for (std::size_t i = 0; i < kSensorColumns.size(); ++i) {
    if (!is_concatenation(kTruthColumns[i], "true_", kSensorColumns[i])) return false;
  }
  return true;
}

static_assert(kSampleColumns.size() == nn::kSampleChannels, "one column name per runtime sample channel");
static_assert(same_text(kSampleColumns[static_cast<std::uint32_t>(Channel::kGx)], "gx") &&
                  same_text(kSampleColumns[static_cast<std::uint32_t>(Channel::kAx)], "ax") &&
                  same_text(kSampleColumns[static_cast<std::uint32_t>(Channel::kTemp)], "temp"),
              "kSampleColumns is indexed by imucal::Channel");
static_assert(truth_columns_match(), "kTruthColumns[i] must be \"true_\" + kSensorColumns[i]");

}  // namespace

std::vector<std::string> time_and_sensor_columns() {
  std::vector<std::string> v{kTimeColumn};
  v.insert(v.end(), kSensorColumns.begin(), kSensorColumns.end());
  return v;
}

std::vector<std::string> sensor_and_truth_columns() {
  std::vector<std::string> v = column_list(kSensorColumns);
  v.insert(v.end(), kTruthColumns.begin(), kTruthColumns.end());
  return v;
}

const char* channel_name(Channel c) {
  const auto i = static_cast<std::uint32_t>(c);
  return i < kSampleColumns.size() ? kSampleColumns[i] : "?";
}

std::optional<Channel> channel_from_name(const std::string& name) {
  for (std::uint32_t i = 0; i < kSampleColumns.size(); ++i) {
    if (name == kSampleColumns[i]) return static_cast<Channel>(i);
  }
  return std::nullopt;
}

}  // namespace imucal::host
