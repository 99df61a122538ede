// `imucal inspect` behind its flags: a blob file decoded and validated by the runtime's own loader
// (blob_file.hpp) and described as imucal.model JSON (model_json.hpp) plus a "blob" object:
// format_version, header_bytes, payload_bytes, total_bytes (bytes) and the payload and header
// CRC-32s, read from the blob's header.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace imucal::host {

// Throws InputError "PATH: refused by the runtime's loader: ..." when the runtime would refuse it.
nlohmann::json inspect_blob_file(const std::string& path);

}  // namespace imucal::host
