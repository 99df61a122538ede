// The `npy` reader (io/readers/npy_header.*, npy_format.cpp): files written byte for byte as
// numpy.save writes them (magic, version, little-endian header length, the dict padded with blanks
// to a multiple of 64 bytes and ended by '\n'), read back against the values written: every dtype,
// C and Fortran order, structured arrays with padding, big-endian data; and each refusal.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../functional/cli_run.hpp"
#include "io/errors.hpp"
#include "io/readers/format_readers.hpp"
#include "io/readers/read_recording.hpp"

using imucal::host::InputError;
using imucal::host::Recording;
using imucal::host::readers::read_npy;

namespace {

// numpy.save's layout (format 1.0; 2.0 when the header needs a u32 length).
std::string npy_file(const std::string& dict, const std::string& data, int major = 1) {
  const std::size_t pre = major == 1 ? 10 : 12;
  std::string h = dict;
  while ((pre + h.size() + 1) % 64 != 0) h += ' ';
  h += '\n';
  std::string s = "\x93NUMPY";
  s += static_cast<char>(major);
  s += '\0';
  const std::size_t n = h.size();
  s += static_cast<char>(n & 0xff);
  s += static_cast<char>((n >> 8) & 0xff);
  if (major != 1) {
    s += static_cast<char>((n >> 16) & 0xff);
    s += static_cast<char>((n >> 24) & 0xff);
  }
  return s + h + data;
}

template <typename T>
void put(std::string& s, T v, bool big_endian = false) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string write(const cli::TempDir& d, const std::string& name, const std::string& bytes) {
  const std::string p = d / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// In separate statements: clang's default -ffp-contract=on makes `0.1 * col + 1e-3 * row` one fused
// multiply-add when it folds a constant call (value(17, 6)) but two roundings at run time, 1 ulp apart.
double value(int row, int col) {
  const double a = col == 0 ? 0.01 * row : 0.1 * col;
  const double b = col == 0 ? 0.0 : 1e-3 * row;
  const double sum = a + b;
  return sum - 0.35;
}

}  // namespace

TEST_CASE("npy: a 2-D float64 array of 7 columns is t gx gy gz ax ay az, bit for bit") {
  cli::TempDir d;
  std::string data;
  for (int r = 0; r < 50; ++r)
    for (int c = 0; c < 7; ++c) put(data, c == 0 ? 0.01 * r : value(r, c));
  const auto p =
      write(d, "a.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (50, 7), }", data));
  const Recording rec = read_npy(p, {}, 0.0L, 1.0L, false);
  REQUIRE(rec.rows() == 50);
  REQUIRE(rec.column_order == std::vector<std::string>{"t", "gx", "gy", "gz", "ax", "ay", "az"});
  CHECK(rec.col("t")[49] == 0.01 * 49);
  CHECK(rec.col("az")[17] == value(17, 6));
  CHECK(rec.col("gx")[0] == value(0, 1));
  CHECK(rec.metadata.at("format") == "npy");
  CHECK(rec.line_of(9) == 10);  // rows stand for lines
}

TEST_CASE("npy: float32, Fortran order, format 2.0 and a skipped column") {
  cli::TempDir d;
  std::string data;  // column-major: column c's 20 values, then the next column
  for (int c = 0; c < 8; ++c)
    for (int r = 0; r < 20; ++r) put(data, static_cast<float>(c == 0 ? 0.01 * r : value(r, c)));
  const auto p =
      write(d, "f.npy", npy_file("{'descr': '<f4', 'fortran_order': True, 'shape': (20, 8), }", data, 2));
  const Recording rec = read_npy(p, {"t", "gx", "gy", "gz", "-", "ax", "ay", "az"}, 0.0L, 1.0L, false);
  REQUIRE(rec.rows() == 20);
  CHECK_FALSE(rec.has("-"));
  CHECK(rec.col("t")[19] == static_cast<double>(static_cast<float>(0.01 * 19)));
  CHECK(rec.col("gz")[5] == static_cast<double>(static_cast<float>(value(5, 3))));
  CHECK(rec.col("ax")[5] == static_cast<double>(static_cast<float>(value(5, 5))));  // column 4 skipped
  CHECK(rec.col("az")[19] == static_cast<double>(static_cast<float>(value(19, 7))));
}

TEST_CASE("npy: a structured array is named by its fields; padding and mixed types") {
  cli::TempDir d;
  std::string data;
  for (int r = 0; r < 10; ++r) {
    put(data, 0.005 * r);                                                           // t  <f8
    for (int c = 0; c < 3; ++c) put(data, static_cast<std::int16_t>(100 * c - r));  // g  <i2
    put(data, std::int16_t{0});                                                     // 2 bytes of padding
    for (int c = 0; c < 3; ++c) put(data, static_cast<std::int32_t>(16384 * (c == 2) + r));  // a  <i4
    put(data, static_cast<std::uint8_t>(r));                                                 // counter |u1
  }
  const std::string dict =
      "{'descr': [('t', '<f8'), ('gx', '<i2'), ('gy', '<i2'), ('gz', '<i2'), ('', '|V2'), ('ax', '<i4'), "
      "('ay', '<i4'), ('az', '<i4'), ('counter', '|u1')], 'fortran_order': False, 'shape': (10,), }";
  const auto p = write(d, "s.npy", npy_file(dict, data));
  const Recording rec = read_npy(p, {}, 0.0L, 1.0L, false);
  REQUIRE(rec.column_order == std::vector<std::string>{"t", "gx", "gy", "gz", "ax", "ay", "az", "counter"});
  CHECK(rec.col("gy")[3] == 97.0);
  CHECK(rec.col("gz")[9] == 191.0);
  CHECK(rec.col("az")[4] == 16388.0);
  CHECK(rec.col("ax")[4] == 4.0);
  CHECK(rec.col("counter")[7] == 7.0);
  CHECK(rec.col("t")[2] == 0.01);
}

TEST_CASE("npy: big-endian int16 and a 1-D series; offset and scale act on the values") {
  cli::TempDir d;
  std::string data;
  for (int r = 0; r < 30; ++r) put(data, static_cast<std::int16_t>(-300 + 17 * r), true);
  const auto p =
      write(d, "v.npy", npy_file("{'descr': '>i2', 'fortran_order': False, 'shape': (30,), }", data));
  const Recording rec = read_npy(p, {}, 10.0L, 0.5L, false);
  REQUIRE(rec.column_order == std::vector<std::string>{"value"});
  CHECK(rec.col("value")[0] == (-300.0 - 10.0) * 0.5);
  CHECK(rec.col("value")[29] == (-300.0 + 17 * 29 - 10.0) * 0.5);
}

TEST_CASE("npy: the same numbers as the csv of the same recording, through read_recording") {
  cli::TempDir d;
  std::string data, csv = "t,gx,gy,gz,ax,ay,az\n";
  for (int r = 0; r < 40; ++r) {
    std::string line;
    for (int c = 0; c < 7; ++c) {
      const double v = c == 0 ? 0.01 * r : value(r, c);
      put(data, v);
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", v);
      line += (c ? "," : "") + std::string(b);
    }
    csv += line + "\n";
  }
  const auto np =
      write(d, "r.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (40, 7), }", data));
  const auto cp = write(d, "r.csv", csv);
  imucal::host::readers::ReadOptions o;
  o.need_sensors = true;
  const Recording a = imucal::host::readers::read_recording("npy", np, o);
  const Recording b = imucal::host::readers::read_recording("csv", cp, o);
  for (const char* c : {"t", "gx", "gy", "gz", "ax", "ay", "az"}) CHECK(a.col(c) == b.col(c));
  CHECK(a.metadata.at("gyro_units") == "rad/s");
  CHECK(a.metadata.at("format") == "npy");
  // three named columns where six sensors are needed: the message names the flag, not a header row
  std::string three;
  for (int i = 0; i < 6; ++i) put(three, 0.1 * i);
  const auto tp =
      write(d, "g.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", three));
  o.column_names = {"gx", "gy", "gz"};
  try {
    imucal::host::readers::read_recording("npy", tp, o);
    FAIL("accepted a recording without accelerometer columns");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("missing column(s) ax, ay, az (name the fields with --column-names)") !=
          std::string::npos);
  }
}

TEST_CASE("npy: refusals name the file and what to do") {
  cli::TempDir d;
  auto refused = [&](const std::string& name, const std::string& bytes, const std::string& part,
                     std::vector<std::string> names = {}, bool allow = false) {
    const auto p = write(d, name, bytes);
    try {
      read_npy(p, names, 0.0L, 1.0L, allow);
      FAIL("accepted " << name);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(p) != std::string::npos);
      CHECK(std::string(e.what()).find(part) != std::string::npos);
    }
  };
  std::string six;
  for (int i = 0; i < 12; ++i) put(six, 1.0 * i);
  const std::string hdr6 = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 6), }";
  refused("magic.npy", "t,gx\n1,2\n", "not a NumPy .npy file");
  refused("object.npy", npy_file("{'descr': '|O', 'fortran_order': False, 'shape': (2, 6), }", six),
          "dtype '|O'");
  refused("complex.npy", npy_file("{'descr': '<c16', 'fortran_order': False, 'shape': (1, 6), }", six),
          "not a numeric scalar type");
  refused("cut.npy", npy_file(hdr6, six.substr(0, 90)), "file cut short");
  refused("trail.npy", npy_file(hdr6, six + "xx"), "trailing bytes");
  refused("dims.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2, 6), }", six),
          "3 dimensions");
  refused("five.npy", npy_file("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 6), }", six),
          "--column-names", {"t", "gx", "gy"});
  refused("sub.npy",
          npy_file("{'descr': [('g', '<f8', (3,))], 'fortran_order': False, 'shape': (2,), }", six),
          "sub-array");
  refused("syntax.npy", npy_file("{'descr': '<f8' 'fortran_order': False}", six), "expected ',' or '}'");
  refused("nokey.npy", npy_file("{'descr': '<f8', 'shape': (2, 6), }", six), "no 'fortran_order' key");
  std::string nan = six;
  const double q = std::nan("");
  std::memcpy(&nan[8 * 4], &q, 8);
  refused("nan.npy", npy_file(hdr6, nan), "row 1, column 'ay': value is nan");
  const auto p = write(d, "nan_ok.npy", npy_file(hdr6, nan));
  CHECK(std::isnan(read_npy(p, {}, 0.0L, 1.0L, true).col("ay")[0]));
  // Two bad values: the first in row order is named (an inf in row 2's first column loses to
  // the nan of row 1's fifth), as the row-by-row check met them before the float64 fast path.
  std::string two = nan;
  const double inf = HUGE_VAL;
  std::memcpy(&two[8 * 6], &inf, 8);
  refused("two.npy", npy_file(hdr6, two), "row 1, column 'ay': value is nan");
  std::string late = six;
  std::memcpy(&late[8 * 6], &inf, 8);
  std::memcpy(&late[8 * 10], &q, 8);
  refused("late.npy", npy_file(hdr6, late), "row 2, column 'gx': value is inf");
}
