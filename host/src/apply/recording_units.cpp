#include "apply/recording_units.hpp"

#include "io/errors.hpp"
#include "io/units.hpp"

namespace imucal::host {
namespace {

std::string fix_for(const std::string& sensor, const std::string& held, const std::string& want) {
  const bool gyro = sensor == "gyro";
  if (want == "counts") {
    return "read the file with --" + sensor + "-units counts (and no --" +
           (gyro ? "gyro-counts-per-deg-s" : "accel-counts-per-g") + ")";
  }
  if (held == "counts") {
    return std::string("convert the counts with --") +
           (gyro ? "gyro-counts-per-deg-s N" : "accel-counts-per-g N") +
           " or use a calibration fitted on counts";
  }
  return "export the calibration in " + held + " (imucal reads " + (gyro ? "deg/s as rad/s" : "g as m/s2") +
         ")";
}

}  // namespace

std::optional<std::string> blob_units_mismatch(const Recording& rec, const Model& blob,
                                               const std::string& blob_source) {
  const std::string held[2] = {rec.metadata_or("gyro_units", unit_name(GyroUnit::kRadPerS)),
                               rec.metadata_or("accel_units", unit_name(AccelUnit::kMPerS2))};
  const std::string want[2] = {unit_name(static_cast<GyroUnit>(blob.gyro.units)),
                               unit_name(static_cast<AccelUnit>(blob.accel.units))};
  const char* sensor[2] = {"gyro", "accel"};
  for (int i = 0; i < 2; ++i) {
    if (held[i] == want[i]) continue;
    return rec.source + ": " + sensor[i] + " held in " + held[i] + ", but " + blob_source + " corrects " +
           sensor[i] + " in " + want[i] + ": " + fix_for(sensor[i], held[i], want[i]);
  }
  return std::nullopt;
}

void require_blob_units(const Recording& rec, const Model& blob, const std::string& blob_source) {
  if (const auto m = blob_units_mismatch(rec, blob, blob_source)) throw InputError(*m);
}

}  // namespace imucal::host
