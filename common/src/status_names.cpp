// Names of the status codes of status.h.
#include "imucal/status.h"

#include <cstring>
#include <type_traits>

// The switch is on the argument's integer, not the enum: a C caller may pass any int, and in C++
// reading a value beyond the enumerators' bit range (0..31 here) as imucal_status_t is undefined
// (UBSan: "load of value 99, which is not a valid value for type 'imucal_status_t'"). Same as
// enum_value() in target/src/slot_format.hpp.
extern "C" const char* imucal_status_name(imucal_status_t status) {
  std::underlying_type_t<imucal_status_t> value;
  std::memcpy(&value, &status, sizeof value);
  switch (value) {
    case IMUCAL_OK: return "ok";
    case IMUCAL_ERR_NULL: return "null argument";
    case IMUCAL_ERR_TRUNCATED: return "truncated blob";
    case IMUCAL_ERR_BAD_MAGIC: return "bad magic (not an imucal blob)";
    case IMUCAL_ERR_VERSION_NEWER: return "format version newer than this runtime";
    case IMUCAL_ERR_VERSION_INVALID: return "invalid format version";
    case IMUCAL_ERR_HEADER_SIZE: return "header size does not match the format version";
    case IMUCAL_ERR_HEADER_CRC: return "header CRC mismatch";
    case IMUCAL_ERR_PAYLOAD_CRC: return "payload CRC mismatch";
    case IMUCAL_ERR_SIZE: return "size does not match the header or the dimensions";
    case IMUCAL_ERR_RESERVED: return "reserved field is not zero";
    case IMUCAL_ERR_SENSOR_ID: return "sensor id is not NUL-terminated printable ASCII";
    case IMUCAL_ERR_NON_FINITE: return "non-finite number";
    case IMUCAL_ERR_SINGULAR: return "calibration matrix is singular";
    case IMUCAL_ERR_CAPACITY: return "dimensions exceed the compiled capacity";
    case IMUCAL_ERR_BAD_VALUE: return "value out of its domain";
    case IMUCAL_ERR_UNSUPPORTED: return "feature not supported by this runtime";
    case IMUCAL_ERR_NOT_LOADED: return "no model loaded";
    case IMUCAL_ERR_SENSOR_MISMATCH: return "blob is for another sensor id";
    case IMUCAL_ERR_ARENA: return "arena smaller than the blob needs";
  }
  return "unknown status";
}
