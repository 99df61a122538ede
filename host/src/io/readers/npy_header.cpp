// The .npy header; see npy_header.hpp. The dict is parsed as the Python literal subset NumPy
// writes (strings, integers, True/False/None, tuples, lists, dicts), then checked key by key.
#include "io/readers/npy_header.hpp"

#include <cctype>
#include <limits>
#include <set>
#include <utility>

#include "io/errors.hpp"

namespace imucal::host::readers {
namespace {

struct PyValue {
  enum class Kind { kString, kInt, kBool, kNone, kTuple, kList, kDict } kind = Kind::kNone;
  std::string s;
  unsigned long long i = 0;
  bool b = false;
  std::vector<PyValue> items;                         // tuple, list
  std::vector<std::pair<std::string, PyValue>> dict;  // dict (string keys)
};

class LiteralParser {
 public:
  LiteralParser(const std::string& file, std::string_view text) : file_(file), t_(text) {}

  PyValue value(int depth = 0) {
    if (depth > 8) fail("nested too deeply");
    skip();
    if (at_end()) fail("ends early");
    const char c = t_[p_];
    if (c == '\'' || c == '"') return string_value();
    if (c == '(' || c == '[') return sequence(c == '(' ? ')' : ']', depth);
    if (c == '{') return dict(depth);
    if (std::isdigit(static_cast<unsigned char>(c))) return integer();
    if (word("True")) return boolean(true);
    if (word("False")) return boolean(false);
    if (word("None")) return PyValue{};
    fail(std::string("unexpected '") + c + "'");
  }

  void end() {
    skip();
    if (!at_end()) fail("text after the dict");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_ + ": .npy header: " + what + " at character " + std::to_string(p_ + 1) + " of '" +
                     std::string(t_) + "'");
  }
  bool at_end() const { return p_ >= t_.size(); }
  void skip() {
    while (!at_end() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r')) ++p_;
  }
  bool word(std::string_view w) {
    if (t_.substr(p_, w.size()) != w) return false;
    p_ += w.size();
    return true;
  }
  PyValue boolean(bool v) {
    PyValue r;
    r.kind = PyValue::Kind::kBool;
    r.b = v;
    return r;
  }
  PyValue string_value() {
    const char q = t_[p_++];
    PyValue r;
    r.kind = PyValue::Kind::kString;
    while (!at_end() && t_[p_] != q) {
      if (t_[p_] == '\\') {
        ++p_;
        if (at_end()) break;
      }
      r.s += t_[p_++];
    }
    if (at_end()) fail("unterminated string");
    ++p_;
    return r;
  }
  PyValue integer() {
    PyValue r;
    r.kind = PyValue::Kind::kInt;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(t_[p_]))) {
      const unsigned d = static_cast<unsigned>(t_[p_++] - '0');
      if (r.i > (std::numeric_limits<unsigned long long>::max() - d) / 10) fail("integer too large");
      r.i = r.i * 10 + d;
    }
    if (!at_end() && t_[p_] == 'L') ++p_;  // Python 2 longs
    return r;
  }
  PyValue sequence(char close, int depth) {
    PyValue r;
    r.kind = close == ')' ? PyValue::Kind::kTuple : PyValue::Kind::kList;
    ++p_;
    for (;;) {
      skip();
      if (at_end()) fail("unterminated sequence");
      if (t_[p_] == close) {
        ++p_;
        return r;
      }
      r.items.push_back(value(depth + 1));
      skip();
      if (!at_end() && t_[p_] == ',') {
        ++p_;
      } else if (at_end() || t_[p_] != close) {
        fail(std::string("expected ',' or '") + close + "'");
      }
    }
  }
  PyValue dict(int depth) {
    PyValue r;
    r.kind = PyValue::Kind::kDict;
    ++p_;
    for (;;) {
      skip();
      if (at_end()) fail("unterminated dict");
      if (t_[p_] == '}') {
        ++p_;
        return r;
      }
      PyValue k = value(depth + 1);
      if (k.kind != PyValue::Kind::kString) fail("a dict key that is not a string");
      skip();
      if (at_end() || t_[p_] != ':') fail("expected ':'");
      ++p_;
      r.dict.emplace_back(k.s, value(depth + 1));
      skip();
      if (!at_end() && t_[p_] == ',') {
        ++p_;
      } else if (at_end() || t_[p_] != '}') {
        fail("expected ',' or '}'");
      }
    }
  }

  const std::string& file_;
  std::string_view t_;
  std::size_t p_ = 0;
};

// '<f8', '>i2', '|u1', '=f4', 'b1' -> NpyScalar, else an InputError naming the type.
NpyScalar scalar_type(const std::string& file, const std::string& d) {
  const char* why = nullptr;
  NpyScalar s;
  std::size_t k = 0;
  char order = '|';
  if (!d.empty() && (d[0] == '<' || d[0] == '>' || d[0] == '|' || d[0] == '=')) order = d[k++];
  if (k + 2 != d.size() || !std::isdigit(static_cast<unsigned char>(d[k + 1]))) {
    why = "not a numeric scalar type";
  } else {
    s.kind = d[k];
    s.bytes = static_cast<std::size_t>(d[k + 1] - '0');
    const bool size_ok = s.kind == 'f'   ? (s.bytes == 4 || s.bytes == 8)
                         : s.kind == 'b' ? s.bytes == 1
                         : (s.kind == 'i' || s.kind == 'u')
                             ? (s.bytes == 1 || s.bytes == 2 || s.bytes == 4 || s.bytes == 8)
                             : false;
    if (!size_ok) why = "not one of f4 f8 i1 i2 i4 i8 u1 u2 u4 u8 b1";
  }
  if (why != nullptr) {
    throw InputError(file + ": .npy dtype '" + d + "': " + why +
                     " (save the array as float64, e.g. numpy.save(f, a.astype('f8')))");
  }
  const bool little = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
  s.byte_swap = s.bytes > 1 && ((order == '<' && !little) || (order == '>' && little));
  return s;
}

const PyValue& key(const std::string& file, const PyValue& d, const char* name) {
  for (const auto& [k, v] : d.dict)
    if (k == name) return v;
  throw InputError(file + ": .npy header has no '" + name + "' key");
}

}  // namespace

std::size_t npy_header_bytes(const unsigned char* h, std::size_t size) {
  static const unsigned char kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (size < 10) return 0;
  for (int i = 0; i < 6; ++i)
    if (h[i] != kMagic[i]) return 0;
  if (h[6] == 1) return 10 + (static_cast<std::size_t>(h[8]) | static_cast<std::size_t>(h[9]) << 8);
  if (size < 12) return 0;
  return 12 + (static_cast<std::size_t>(h[8]) | static_cast<std::size_t>(h[9]) << 8 |
               static_cast<std::size_t>(h[10]) << 16 | static_cast<std::size_t>(h[11]) << 24);
}

NpyHeader parse_npy_header(const std::string& file, const unsigned char* b, std::size_t size) {
  const std::size_t total = npy_header_bytes(b, size);
  if (total == 0) throw InputError(file + ": not a NumPy .npy file (no \\x93NUMPY magic)");
  const unsigned major = b[6];
  if (major < 1 || major > 3) {
    throw InputError(file + ": .npy format version " + std::to_string(major) + "." + std::to_string(b[7]) +
                     " (expected 1.0, 2.0 or 3.0)");
  }
  if (size < total)
    throw InputError(file + ": .npy header is cut short (" + std::to_string(size) + " of " +
                     std::to_string(total) + " bytes)");
  const std::size_t start = major == 1 ? 10 : 12;
  std::string_view text(reinterpret_cast<const char*>(b + start), total - start);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\0'))
    text.remove_suffix(1);
  LiteralParser parser(file, text);
  const PyValue d = parser.value();
  parser.end();
  if (d.kind != PyValue::Kind::kDict) throw InputError(file + ": .npy header is not a dict");

  NpyHeader h;
  h.data_offset = total;
  const PyValue& fo = key(file, d, "fortran_order");
  if (fo.kind != PyValue::Kind::kBool) throw InputError(file + ": .npy 'fortran_order' is not True/False");
  h.fortran_order = fo.b;
  const PyValue& sh = key(file, d, "shape");
  if (sh.kind != PyValue::Kind::kTuple) throw InputError(file + ": .npy 'shape' is not a tuple");
  for (const PyValue& v : sh.items) {
    if (v.kind != PyValue::Kind::kInt) throw InputError(file + ": .npy 'shape' holds a non-integer");
    h.shape.push_back(static_cast<std::size_t>(v.i));
  }
  const PyValue& descr = key(file, d, "descr");
  if (descr.kind == PyValue::Kind::kString) {
    const NpyScalar s = scalar_type(file, descr.s);
    h.fields.push_back({"", s, 0});
    h.item_bytes = s.bytes;
  } else if (descr.kind == PyValue::Kind::kList) {
    h.structured = true;
    std::set<std::string> seen;
    for (const PyValue& f : descr.items) {
      if (f.kind != PyValue::Kind::kTuple || f.items.size() < 2 ||
          f.items[0].kind != PyValue::Kind::kString || f.items[1].kind != PyValue::Kind::kString) {
        throw InputError(file + ": .npy structured dtype: expected ('name', 'type') entries");
      }
      const std::string& name = f.items[0].s;
      const std::string& type = f.items[1].s;
      if (f.items.size() > 2) {
        throw InputError(file + ": .npy field '" + name +
                         "' is a sub-array; imucal reads scalar fields (one column each)");
      }
      if (name.empty() && type.size() >= 3 && type[0] == '|' && type[1] == 'V') {  // padding
        h.item_bytes += static_cast<std::size_t>(std::stoul(type.substr(2)));
        continue;
      }
      if (name.empty() || !seen.insert(name).second) {
        throw InputError(file + ": .npy field name '" + name + "' is empty or repeated");
      }
      const NpyScalar s = scalar_type(file, type);
      h.fields.push_back({name, s, h.item_bytes});
      h.item_bytes += s.bytes;
    }
    if (h.fields.empty()) throw InputError(file + ": .npy structured dtype has no named field");
  } else {
    throw InputError(file + ": .npy 'descr' is neither a type string nor a list of fields");
  }
  const std::size_t dims = h.shape.size();
  if (h.structured ? dims != 1 : (dims != 1 && dims != 2)) {
    throw InputError(file + ": .npy array of " + std::to_string(dims) + " dimensions (expected " +
                     (h.structured ? "a 1-D structured array" : "1-D (one series) or 2-D (rows x columns)") +
                     ")");
  }
  return h;
}

}  // namespace imucal::host::readers
