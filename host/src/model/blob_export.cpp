#include "model/blob_export.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>

#include "imucal/blob_codec.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "model/model_json.hpp"

namespace imucal::host {
namespace {

std::string dir_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::unique_ptr<Model> read_model(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return std::make_unique<Model>(model_from_json(j, path));
}

void apply_overrides(const BlobExportOptions& a, Model& model) {
  if (!a.sensor_id.empty()) {
    if (a.sensor_id.size() >= kSensorIdBytes) throw InputError("--sensor-id is longer than 31 characters");
    std::fill(std::begin(model.sensor_id), std::end(model.sensor_id), '\0');
    std::copy(a.sensor_id.begin(), a.sensor_id.end(), model.sensor_id);
  }
  if (a.rate_hz > 0) model.sample_rate_hz = static_cast<float>(a.rate_hz);
  if (a.gyro_range >= 0) model.gyro.range = static_cast<float>(a.gyro_range);
  if (a.accel_range >= 0) model.accel.range = static_cast<float>(a.accel_range);
}

}  // namespace

BlobExportResult export_blob(const BlobExportOptions& a) {
  std::unique_ptr<Model> model = read_model(a.input);
  apply_overrides(a, *model);
  if (!(model->sample_rate_hz > 0)) {
    throw InputError(a.input + ": no sample rate: add \"rate_hz\" to the JSON or pass --rate HZ");
  }
  const std::vector<std::uint8_t> blob = encode_blob(*model);
  decode_blob(blob, a.output);  // what the runtime will accept, checked before anything is written
  if (a.c_array.empty() && a.output.empty()) {
    throw InputError("nothing to write: give -o FILE.bin and/or --c-array NAME");
  }
  std::string c_src, c_hdr;
  if (!a.c_array.empty()) {
    c_hdr = blob_c_header(a.c_array, blob);
    c_src = blob_c_source(blob, a.c_array, a.c_array + ".h");
  }
  // Write everything to temporaries first, then rename: no partial set of outputs on failure.
  std::vector<std::unique_ptr<AtomicFile>> files;
  if (!a.output.empty()) {
    files.push_back(std::make_unique<AtomicFile>(a.output));
    files.back()->write(blob.data(), blob.size());
  }
  if (!a.c_array.empty()) {
    const std::string dir = a.c_dir.empty() ? (a.output.empty() ? "." : dir_of(a.output)) : a.c_dir;
    files.push_back(std::make_unique<AtomicFile>(dir + "/" + a.c_array + ".h"));
    files.back()->write(c_hdr);
    files.push_back(std::make_unique<AtomicFile>(dir + "/" + a.c_array + ".c"));
    files.back()->write(c_src);
  }
  for (auto& f : files) f->commit();
  BlobExportResult r;
  r.blob_bytes = blob.size();
  r.format_version = static_cast<unsigned>(blob_version_for(*model));
  r.sensor_id = model->sensor_id;
  r.rate_hz = static_cast<double>(model->sample_rate_hz);
  for (auto& f : files) r.written.push_back(f->path());
  return r;
}

}  // namespace imucal::host
