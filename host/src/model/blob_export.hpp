// `imucal export` behind its flags: a calibration (imucal.calibration) or model (imucal.model)
// JSON -> Model (model_json.hpp), the overrides applied (sensor id <= 31 characters, sample rate
// Hz, saturation ranges in the sensors' units), the blob encoded and decoded again by the
// runtime's own loader (blob_file.hpp) before anything is written, optionally the C array
// NAME.h / NAME.c (in c_dir, else the folder of `output`, else .); every file goes to a temporary
// first and all are renamed at the end, so a failure leaves no partial set.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace imucal::host {

struct BlobExportOptions {
  std::string input;                         // JSON
  std::string output;                        // blob file ("": none)
  std::string c_array;                       // C identifier ("": no C files)
  std::string c_dir;                         // folder of the C files ("": see above)
  std::string sensor_id;                     // "": the JSON's
  double rate_hz = 0;                        // Hz; <= 0: the JSON's
  double gyro_range = -1, accel_range = -1;  // < 0: the JSON's; 0: no saturation flag
};

struct BlobExportResult {
  std::size_t blob_bytes = 0;
  unsigned format_version = 0;
  std::string sensor_id;
  double rate_hz = 0.0;              // the blob's (float32) rate, Hz
  std::vector<std::string> written;  // the files, in order: blob, NAME.h, NAME.c
};

// Throws InputError naming the file (bad JSON, no sample rate, a blob the runtime refuses, nothing
// to write, an invalid C identifier or sensor id).
BlobExportResult export_blob(const BlobExportOptions& opt);

}  // namespace imucal::host
