#include "model/blob_inspect.hpp"

#include <cstdint>
#include <vector>

#include "imucal/byte_io.hpp"
#include "model/blob_file.hpp"
#include "model/model_json.hpp"

namespace imucal::host {

nlohmann::json inspect_blob_file(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_blob_file(path);
  const auto model = decode_blob(bytes, path);
  nlohmann::json j = model_to_json(*model);
  j["blob"] = {{"format_version", model->format_version},
               {"header_bytes", kHeaderSize},
               {"payload_bytes", read_u32_le(bytes.data() + header_offset::kPayloadSize)},
               {"total_bytes", bytes.size()},
               {"temperature_section_bytes", model->temperature.degree != 0 ? kTemperatureSectionSize : 0},
               {"payload_crc32", read_u32_le(bytes.data() + header_offset::kPayloadCrc)},
               {"header_crc32", read_u32_le(bytes.data() + header_offset::kHeaderCrc)}};
  return j;
}

}  // namespace imucal::host
