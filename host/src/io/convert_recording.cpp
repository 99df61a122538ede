#include "io/convert_recording.hpp"

#include <algorithm>

#include "io/channels.hpp"
#include "io/readers/time_base.hpp"

namespace imucal::host {

std::vector<std::string> canonical_column_order(const Recording& rec) {
  std::vector<std::string> order{kTimeColumn};
  if (rec.has(readers::kCounterColumn)) order.emplace_back(readers::kCounterColumn);
  for (const char* c : kSensorColumns) order.emplace_back(c);
  if (rec.has(kTempColumn)) order.emplace_back(kTempColumn);
  if (rec.text.count(kLabelColumn)) order.emplace_back(kLabelColumn);
  for (const std::string& c : rec.column_order) {
    if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
  }
  return order;
}

ConvertResult convert_recording(const std::string& format, const std::string& input,
                                const readers::ReadOptions& opt, const std::string& output) {
  ConvertResult res;
  Recording& rec = res.recording;
  rec = readers::read_recording(format, input, opt);
  rec.column_order = canonical_column_order(rec);
  auto& m = rec.metadata;
  m["source_format"] = m["format"];
  m["source_gyro_units"] = m["gyro_units_in_file"];
  m["source_accel_units"] = m["accel_units_in_file"];
  for (const char* k : {"format", "gyro_units_in_file", "accel_units_in_file"}) m.erase(k);
  write_csv(output, rec);
  const std::string in = format == "imutk" ? opt.acc_path + " + " + opt.gyro_path : input;
  res.summary =
      "imucal convert: " + format + " " + in + " -> " + output + ": " + readers::describe_recording(rec);
  if (m["source_gyro_units"] != m["gyro_units"] || m["source_accel_units"] != m["accel_units"]) {
    const auto scale = [&m](const char* key, const char* per) {
      auto it = m.find(key);
      return it == m.end() ? std::string() : " at " + it->second + " counts per " + per;
    };
    res.summary += " (file: gyro " + m["source_gyro_units"] + scale("gyro_counts_per_deg_s", "deg/s") +
                   ", accel " + m["source_accel_units"] + scale("accel_counts_per_g", "g") + ")";
  }
  return res;
}

}  // namespace imucal::host
