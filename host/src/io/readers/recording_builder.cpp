#include "io/readers/recording_builder.hpp"

#include <cmath>

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::readers {

GyroUnit parse_gyro_unit(const std::string& s) {
  if (const auto u = gyro_unit_from_name(s)) return *u;
  throw InputError("--gyro-units '" + s + "': expected " + gyro_unit_names_text());
}

AccelUnit parse_accel_unit(const std::string& s) {
  if (const auto u = accel_unit_from_name(s)) return *u;
  throw InputError("--accel-units '" + s + "': expected " + accel_unit_names_text());
}

void convert_to_held_units(Recording& rec, GyroUnit gyro, AccelUnit accel) {
  const double gk = si_factor(gyro);
  const double ak = si_factor(accel);
  if (gk != 1.0)
    for (const char* c : kGyroColumns)
      for (double& v : rec.col(c)) v *= gk;
  if (ak != 1.0)
    for (const char* c : kAccelColumns)
      for (double& v : rec.col(c)) v *= ak;
  rec.metadata["gyro_units"] = unit_name(held_unit(gyro));
  rec.metadata["accel_units"] = unit_name(held_unit(accel));
}

RecordingBuilder::RecordingBuilder(const std::string& source, bool with_temp, bool with_label)
    : last_t_(-INFINITY) {
  rec_.source = source;
  rec_.column_order = time_and_sensor_columns();
  t_ = &rec_.numeric[kTimeColumn];
  for (int i = 0; i < 3; ++i) {
    g_[i] = &rec_.numeric[kGyroColumns[i]];
    a_[i] = &rec_.numeric[kAccelColumns[i]];
  }
  if (with_temp) {
    rec_.column_order.push_back(kTempColumn);
    temp_ = &rec_.numeric[kTempColumn];
  }
  if (with_label) {
    rec_.column_order.push_back(kLabelColumn);
    label_ = &rec_.text[kLabelColumn];
  }
}

void RecordingBuilder::keep_counter() {
  rec_.column_order.insert(rec_.column_order.begin() + 1, "counter");
  counter_ = &rec_.numeric["counter"];
}

void RecordingBuilder::add(double t, const double gyro[3], const double accel[3], std::size_t line,
                           const std::string& here, double temp, std::string_view label) {
  if (!std::isfinite(t)) {
    throw InputError(here + "time " + format_number(t) +
                     " s is not finite (check the sample rate: t = row / rate)");
  }
  if (!(t > last_t_)) {
    throw InputError(here + "time " + format_number(t) + " s does not increase (previous " +
                     format_number(last_t_) + " s)");
  }
  last_t_ = t;
  t_->push_back(t);
  for (int i = 0; i < 3; ++i) {
    g_[i]->push_back(gyro[i]);
    a_[i]->push_back(accel[i]);
  }
  if (temp_) temp_->push_back(temp);
  if (label_) label_->emplace_back(label);
  rec_.line.push_back(line);
}

Recording RecordingBuilder::finish(GyroUnit gyro, AccelUnit accel) {
  if (rec_.line.empty()) throw InputError(rec_.source + ": no data rows");
  convert_to_held_units(rec_, gyro, accel);
  rec_.metadata["gyro_units_in_file"] = unit_name(gyro);
  rec_.metadata["accel_units_in_file"] = unit_name(accel);
  return std::move(rec_);
}

}  // namespace imucal::host::readers
