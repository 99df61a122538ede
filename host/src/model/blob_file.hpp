// Blob files on the host: encode/decode with common/'s blob_write()/blob_parse() (the very code
// the target runs), and the C-array form for compiling a blob into firmware.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "imucal/model.hpp"

namespace imucal::host {

std::vector<std::uint8_t> encode_blob(const Model& m);  // throws InputError if it does not fit
// Decodes and validates; throws InputError("SOURCE: <status name>") when the runtime would refuse.
std::unique_ptr<Model> decode_blob(const std::vector<std::uint8_t>& bytes, const std::string& source);
std::vector<std::uint8_t> read_blob_file(const std::string& path);

// NAME.c / NAME.h: `extern const unsigned char NAME[]` (4-byte aligned by IMUCAL_BLOB_ALIGN:
// C11 _Alignas, C++11 alignas, or the IAR / Arm Compiler 5 / GCC / Clang / MSVC spelling) and
// `extern const unsigned int NAME_size`. The C identifier must be valid. The header names the
// blob's format version and size.
std::string blob_c_source(const std::vector<std::uint8_t>& blob, const std::string& name,
                          const std::string& header_file);
std::string blob_c_header(const std::string& name, const std::vector<std::uint8_t>& blob);

}  // namespace imucal::host
