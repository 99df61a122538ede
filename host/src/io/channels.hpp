// The column names of the sample channels, once for the host. A sample, in the runtime's channel
// order (imucal::Channel of common/include/imucal/blob_layout.hpp, counted by nn::kSampleChannels
// of common/include/imucal/nn/network.hpp; channels.cpp asserts that the two agree):
//   gx gy gz  gyro, rad/s (or counts)     ax ay az  accel, m/s^2 (or counts)     temp  deg C
// Beside them in a recording: t (s), label (text), and the simulator's truth: true_gx .. true_az
// (the six sensor channels free of errors and noise; rad/s, m/s^2), true_heading (rad) and
// true_temp (deg C).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "imucal/blob_layout.hpp"

namespace imucal::host {

inline constexpr const char* kTimeColumn = "t";
inline constexpr const char* kLabelColumn = "label";
// Index = imucal::Channel code.
inline constexpr std::array<const char*, 7> kSampleColumns = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};
inline constexpr std::array<const char*, 3> kGyroColumns = {kSampleColumns[0], kSampleColumns[1],
                                                            kSampleColumns[2]};
inline constexpr std::array<const char*, 3> kAccelColumns = {kSampleColumns[3], kSampleColumns[4],
                                                             kSampleColumns[5]};
inline constexpr std::array<const char*, 6> kSensorColumns = {
    kGyroColumns[0], kGyroColumns[1], kGyroColumns[2], kAccelColumns[0], kAccelColumns[1], kAccelColumns[2]};
inline constexpr const char* kTempColumn = kSampleColumns[6];
// kTruthColumns[i] is the truth of kSensorColumns[i] ("true_" + its name; channels.cpp asserts it).
inline constexpr std::array<const char*, 6> kTruthColumns = {"true_gx", "true_gy", "true_gz",
                                                             "true_ax", "true_ay", "true_az"};
inline constexpr const char* kTrueHeadingColumn = "true_heading";
inline constexpr const char* kTrueTempColumn = "true_temp";

// Whether `name` is one of `columns`.
template <std::size_t N>
bool is_one_of(const std::string& name, const std::array<const char*, N>& columns) {
  for (const char* c : columns) {
    if (name == c) return true;
  }
  return false;
}

// `columns` as Recording::require and column_order take them.
template <std::size_t N>
std::vector<std::string> column_list(const std::array<const char*, N>& columns) {
  return std::vector<std::string>(columns.begin(), columns.end());
}
// t gx gy gz ax ay az: what every reader delivers and every calibration method needs.
std::vector<std::string> time_and_sensor_columns();
// gx gy gz ax ay az true_gx .. true_az: what a comparison with the truth needs.
std::vector<std::string> sensor_and_truth_columns();

// "gx" .. "temp" for a channel ("?" outside the table), and back (nullopt for any other name).
const char* channel_name(Channel c);
std::optional<Channel> channel_from_name(const std::string& name);

}  // namespace imucal::host
