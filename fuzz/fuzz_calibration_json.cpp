// libFuzzer target: the calibration JSON (`imucal.calibration`, model/calibration.hpp) through
// read_calibration() (the input written to a file: read_file, json::parse, calibration_from_json()),
// then on to the blob (calibration_to_model(), encode_blob(), decode_blob(): `imucal export`).
// Invariants (abort = finding): refusals are InputError only; a calibration that was read, once
// written (calibration_to_json) reads back with the same matrices, biases, units and ranges.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "model/calibration.hpp"

namespace {

using namespace imucal::host;

bool same(const SensorCal& a, const SensorCal& b) {
  return a.matrix == b.matrix && a.bias == b.bias && a.units == b.units && a.range == b.range;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Calibration cal;
  try {
    cal = read_calibration(fuzz::write_input("fuzz.cal.json", data, size));
  } catch (const InputError&) {
    return 0;
  }
  Calibration back;
  try {
    back = calibration_from_json(nlohmann::json::parse(calibration_to_json(cal).dump(2)), "written.cal.json");
  } catch (const InputError&) {
    fuzz::broken("a calibration that was read does not read back once written");
  }
  if (!same(cal.gyro, back.gyro) || !same(cal.accel, back.accel) || cal.sensor_id != back.sensor_id ||
      cal.g_sensitivity != back.g_sensitivity)
    fuzz::broken("a written calibration reads back different");
  try {
    const imucal::Model m = calibration_to_model(cal);
    (void)decode_blob(encode_blob(m), "fuzz.bin");
  } catch (const InputError&) {
  }
  return 0;
}
