// The header of a NumPy .npy file (format versions 1.0, 2.0 and 3.0): the magic "\x93NUMPY", the
// version, the header length (u16 in 1.0, u32 after), then a Python dict literal such as
//   {'descr': '<f8', 'fortran_order': False, 'shape': (1000, 7), }
//   {'descr': [('t', '<f8'), ('gx', '<f4'), ('', '|V4')], 'fortran_order': False, 'shape': (1000,), }
// and the data. What imucal reads: numeric scalar types (f4 f8, i1 i2 i4 i8, u1 u2 u4 u8, b1),
// little- or big-endian, as a plain 1-D or 2-D array (C or Fortran order) or a 1-D structured array
// of named scalar fields (unnamed '|Vn' padding skipped). Anything else is an InputError that names
// the file and what was found.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace imucal::host::readers {

struct NpyScalar {
  char kind = 'f';         // 'f' float, 'i' signed, 'u' unsigned, 'b' bool
  std::size_t bytes = 8;   // 1, 2, 4 or 8
  bool byte_swap = false;  // stored in the other byte order than this machine's
};

struct NpyField {
  std::string name;    // structured arrays: the field's name; plain arrays: empty
  NpyScalar type;      // the field's scalar type
  std::size_t offset;  // bytes from the start of the item (structured) or 0
};

struct NpyHeader {
  std::vector<NpyField> fields;  // one (plain array) or the named fields, in order
  bool structured = false;
  std::size_t item_bytes = 0;  // bytes of one element (a structured record)
  bool fortran_order = false;
  std::vector<std::size_t> shape;
  std::size_t data_offset = 0;  // bytes from the file's start to the data
};

// Parses the header at the start of `bytes` (at least the whole header; `file` names it in
// messages). Throws InputError.
NpyHeader parse_npy_header(const std::string& file, const unsigned char* bytes, std::size_t size);

// The bytes of the header a file needs to have read: 10 + the header length, 0 when `head` (the
// first 12 bytes or fewer) is not an .npy preamble.
std::size_t npy_header_bytes(const unsigned char* head, std::size_t size);

}  // namespace imucal::host::readers
