// The `npy` format (NumPy .npy); see format_readers.hpp and npy_header.hpp. The data is read in
// blocks of 4 MiB and decoded straight into the kept columns: memory is the columns imucal
// keeps (8 bytes a number), whatever the file's type.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/huge_pages.hpp"
#include "io/readers/format_readers.hpp"
#include "io/readers/npy_header.hpp"
#include "io/readers/time_base.hpp"

namespace imucal::host::readers {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

std::vector<std::string> default_names(const std::string& path, std::size_t fields) {
  std::vector<std::string> n = names_by_count(fields);
  if (!n.empty()) return n;
  throw InputError(path + ": .npy array of " + std::to_string(fields) +
                   " columns; name them with --column-names (e.g. t,gx,gy,gz,ax,ay,az; '-' skips one) "
                   "or save a structured array with named fields");
}

template <typename T>
T load(const unsigned char* b) {
  T v;
  std::memcpy(&v, b, sizeof v);
  return v;
}

// One number of the file's type, in this machine's byte order after the swap.
double decode(const unsigned char* p, const NpyScalar& s) {
  unsigned char b[8];
  const std::size_t n = s.bytes <= 8 ? s.bytes : 8;
  std::memcpy(b, p, n);
  if (s.byte_swap)
    for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  if (s.kind == 'f') return n == 4 ? static_cast<double>(load<float>(b)) : load<double>(b);
  if (s.kind == 'i') {
    switch (n) {
      case 1: return load<std::int8_t>(b);
      case 2: return load<std::int16_t>(b);
      case 4: return load<std::int32_t>(b);
      default: return static_cast<double>(load<std::int64_t>(b));
    }
  }
  switch (n) {  // 'u', 'b'
    case 1: return load<std::uint8_t>(b);
    case 2: return load<std::uint16_t>(b);
    case 4: return load<std::uint32_t>(b);
    default: return static_cast<double>(load<std::uint64_t>(b));
  }
}

struct Column {
  std::size_t field;  // index into the header's fields (structured) or the column (plain)
  std::string name;
  std::vector<double>* out;
  bool transformed;  // (v - offset) * scale
};

}  // namespace

Recording read_npy(const std::string& path, const std::vector<std::string>& names_in, long double offset,
                   long double scale, bool allow_non_finite) {
  File f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  unsigned char head[12] = {};
  const std::size_t got = std::fread(head, 1, sizeof head, f.get());
  const std::size_t header_bytes = npy_header_bytes(head, got);
  if (header_bytes == 0) {
    throw InputError(path +
                     ": not a NumPy .npy file (no \\x93NUMPY magic; --format npy reads numpy.save's files)");
  }
  std::vector<unsigned char> hb(header_bytes);
  std::memcpy(hb.data(), head, std::min(got, header_bytes));
  if (header_bytes > got &&
      std::fread(hb.data() + got, 1, header_bytes - got, f.get()) != header_bytes - got) {
    throw InputError(path + ": .npy header is cut short");
  }
  const NpyHeader h = parse_npy_header(path, hb.data(), hb.size());

  const std::size_t rows = h.shape[0];
  const std::size_t cols = h.structured ? h.fields.size() : (h.shape.size() == 2 ? h.shape[1] : 1);
  const std::size_t elem = h.structured ? h.item_bytes : h.fields[0].type.bytes;
  const std::size_t row_bytes = h.structured ? h.item_bytes : elem * cols;
  if (rows == 0 || cols == 0) throw InputError(path + ": .npy array is empty (shape has a 0)");
  if (row_bytes != 0 && rows > (std::size_t(1) << 62) / row_bytes)
    throw InputError(path + ": .npy shape too large");
  const std::size_t data_bytes = rows * row_bytes;
  if (std::fseek(f.get(), 0, SEEK_END) != 0) throw InputError(path + ": cannot seek");
  const long end = std::ftell(f.get());
  const std::size_t have = end < 0 ? 0 : static_cast<std::size_t>(end) - h.data_offset;
  if (have != data_bytes) {
    throw InputError(path + ": .npy data is " + std::to_string(have) +
                     " bytes, the header's shape and dtype need " + std::to_string(data_bytes) +
                     (have < data_bytes ? " (file cut short)" : " (trailing bytes)"));
  }

  std::vector<std::string> names;
  if (!names_in.empty()) {
    names = names_in;
    if (names.size() != cols) {
      throw InputError(path + ": --column-names gives " + std::to_string(names.size()) +
                       " names, the .npy array has " + std::to_string(cols) +
                       (h.structured ? " fields" : " columns"));
    }
  } else if (h.structured) {
    for (const NpyField& fl : h.fields) names.push_back(fl.name);
  } else {
    names = default_names(path, cols);
  }

  Recording rec;
  rec.source = path;
  rec.metadata["format"] = "npy";
  std::vector<Column> kept;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n == "-") continue;
    if (!seen.insert(n).second) throw InputError(path + ": column name '" + n + "' appears twice");
    if (n == kLabelColumn) {
      throw InputError(path + ": a .npy array holds numbers; segment labels ('label') need a csv file");
    }
    rec.column_order.push_back(n);
    std::vector<double>& v = rec.numeric[n];
    // One slot more than the rows: `imucal allan` turns rate into rows + 1 phase points in place
    // (noise/phase.hpp) without a second 8-bytes-a-row array and a copy.
    v.reserve(rows + 1);
    huge_pages(v.data(), (rows + 1) * sizeof(double));
    kept.push_back({i, n, &v, n != kTimeColumn && n != kCounterColumn});
  }
  if (kept.empty()) throw InputError(path + ": every column is skipped ('-')");
  const bool transform = offset != 0.0L || scale != 1.0L;

  auto store = [&](const Column& c, double v, std::size_t row) {
    if (c.transformed && transform) v = static_cast<double>((static_cast<long double>(v) - offset) * scale);
    if (!std::isfinite(v) && !(allow_non_finite && c.transformed)) {
      throw InputError(path + ": row " + std::to_string(row + 1) + ", column '" + c.name + "': value is " +
                       (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")) + " (not finite)");
    }
    c.out->push_back(v);
  };

  if (std::fseek(f.get(), static_cast<long>(h.data_offset), SEEK_SET) != 0)
    throw InputError(path + ": cannot seek");
  const std::size_t block_bytes = std::size_t(4) << 20;
  if (h.fortran_order && !h.structured && cols > 1) {
    // Column-major: each column is rows x elem bytes, one after the other.
    const std::size_t per = std::max<std::size_t>(1, block_bytes / elem);
    std::vector<unsigned char> buf(per * elem);
    for (std::size_t c = 0, k = 0; c < cols; ++c) {
      const Column* col = k < kept.size() && kept[k].field == c ? &kept[k++] : nullptr;
      for (std::size_t r0 = 0; r0 < rows; r0 += per) {
        const std::size_t n = std::min(per, rows - r0);
        if (col == nullptr) {
          if (std::fseek(f.get(), static_cast<long>(n * elem), SEEK_CUR) != 0)
            throw InputError(path + ": cannot seek");
          continue;
        }
        if (std::fread(buf.data(), elem, n, f.get()) != n)
          throw InputError(path + ": read error in the data");
        for (std::size_t r = 0; r < n; ++r)
          store(*col, decode(buf.data() + r * elem, h.fields[0].type), r0 + r);
      }
    }
  } else {
    const std::size_t per = std::max<std::size_t>(1, block_bytes / row_bytes);
    std::vector<unsigned char> buf(per * row_bytes);
    const NpyScalar& t0 = h.fields[0].type;
    const bool plain_f8 = !h.structured && t0.kind == 'f' && t0.bytes == 8 && !t0.byte_swap && !transform;
    for (std::size_t r0 = 0; r0 < rows; r0 += per) {
      const std::size_t n = std::min(per, rows - r0);
      if (std::fread(buf.data(), row_bytes, n, f.get()) != n)
        throw InputError(path + ": read error in the data");
      if (plain_f8) {
        // numpy.save's common case (float64 in this machine's byte order, no offset or scale):
        // each number is copied as it is, then checked finite as store() does; the first bad one
        // in row order (then column order, as store() meets them) is refused with store()'s message.
        std::size_t bad_row = n;
        const Column* bad = nullptr;
        for (const Column& c : kept) {
          const unsigned char* src = buf.data() + c.field * 8;
          std::vector<double>& out = *c.out;
          const std::size_t at = out.size();
          out.resize(at + n);
          double* dst = out.data() + at;
          for (std::size_t r = 0; r < n; ++r) std::memcpy(dst + r, src + r * row_bytes, 8);
          if (allow_non_finite && c.transformed) continue;
          for (std::size_t r = 0; r < std::min(n, bad_row + 1); ++r) {
            if (!std::isfinite(dst[r])) {
              if (r < bad_row) bad_row = r, bad = &c;
              break;
            }
          }
        }
        if (bad != nullptr) store(*bad, (*bad->out)[bad->out->size() - n + bad_row], r0 + bad_row);
        continue;
      }
      for (std::size_t r = 0; r < n; ++r) {
        const unsigned char* row = buf.data() + r * row_bytes;
        for (const Column& c : kept) {
          const NpyField& fl = h.structured ? h.fields[c.field] : h.fields[0];
          const std::size_t at = h.structured ? fl.offset : c.field * elem;
          store(c, decode(row + at, fl.type), r0 + r);
        }
      }
    }
  }
  for (std::size_t r = 0; r < rows; ++r) rec.line.push_back(r + 1);  // rows, 1-based: one run
  return rec;
}

}  // namespace imucal::host::readers
