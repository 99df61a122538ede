// libFuzzer target: the model JSON (`imucal.model`, model/model_json.hpp; a calibration JSON is a
// model without a network) as `imucal export` reads it (blob_export.cpp read_model: json::parse,
// any json::exception refused as "not valid JSON", then model_from_json()), then encode_blob() and
// decode_blob() (the runtime's loader) of the model.
// Invariants (abort = finding): refusals are InputError only; a model that was read, once written
// (model_to_json) reads back and encodes to the same blob bytes.
#include <nlohmann/json.hpp>
#include <vector>

#include "fuzz_support.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "model/model_json.hpp"

namespace {

imucal::Model g_model, g_back;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace imucal::host;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;  // read_model: "not valid JSON"
  }
  try {
    g_model = model_from_json(j, "fuzz.model.json");
  } catch (const InputError&) {
    return 0;
  }
  try {
    g_back = model_from_json(nlohmann::json::parse(model_to_json(g_model).dump()), "written.model.json");
  } catch (const InputError&) {
    fuzz::broken("a model that was read does not read back once written");
  }
  std::vector<std::uint8_t> blob;
  try {
    blob = encode_blob(g_model);
  } catch (const InputError&) {
    return 0;
  }
  try {
    if (encode_blob(g_back) != blob) fuzz::broken("a written model encodes to other bytes");
  } catch (const InputError&) {
    fuzz::broken("a written model does not encode");
  }
  try {
    (void)decode_blob(blob, "fuzz.bin");
  } catch (const InputError&) {
  }
  return 0;
}
