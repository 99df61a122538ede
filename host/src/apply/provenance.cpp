#include "apply/provenance.hpp"

#include <cstdio>
#include <cstring>

#include "imucal/blob_layout.hpp"
#include "imucal/byte_io.hpp"

namespace imucal::host {

std::string blob_payload_crc_text(const std::vector<std::uint8_t>& blob) {
  if (blob.size() < kHeaderSize) return "?";
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x",
                static_cast<unsigned>(read_u32_le(blob.data() + header_offset::kPayloadCrc)));
  return buf;
}

void mark_corrected(Recording& out, const std::vector<std::uint8_t>& blob, const Model& model,
                    const std::string& blob_source) {
  for (const char* k : {"imu_spec", "truth_calibration"}) out.metadata.erase(k);
  out.metadata[kCorrectedKey] = "true";
  out.metadata[kCorrectedByKey] = blob_source;
  out.metadata[kBlobCrcKey] = blob_payload_crc_text(blob);
  out.metadata["blob_sensor_id"] = std::string(model.sensor_id, strnlen(model.sensor_id, kSensorIdBytes));
  out.metadata["blob_format_version"] = std::to_string(model.format_version);
}

}  // namespace imucal::host
