// The block csv reader (io/csv_read.cpp): every double it reads equals std::from_chars' (the
// shortest digits of 10^5 random doubles, and the spellings other tools write), its messages name
// the line and column as before, the row count comes before a bad value, a line longer than the
// 4 MiB block and a last line without '\n' are read, and each row keeps its source line across
// comments and blank lines (io/row_lines.hpp).
#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "../functional/cli_run.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"

using Catch::Contains;
using imucal::host::CsvReadOptions;
using imucal::host::read_csv;
using imucal::host::Recording;

namespace {

Recording read_text(const cli::TempDir& d, const std::string& text, CsvReadOptions o = {}) {
  cli::write_text(d / "in.csv", text);
  return read_csv(d / "in.csv", o);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("csv reader: every value is the double std::from_chars reads", "[readers][csv]") {
  cli::TempDir d;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::string text = "t,gx,gy\n";
  std::vector<double> want;
  for (int r = 0; r < 100000; ++r) {
    double v;
    do {
      const std::uint64_t b = bits(rng);
      std::memcpy(&v, &b, sizeof v);
    } while (!std::isfinite(v));
    const double small = std::ldexp(static_cast<double>(bits(rng) >> 11), -53) - 0.5;
    text += std::to_string(r) + "," + imucal::host::format_number(v) + "," +
            imucal::host::format_number(small) + "\n";
    want.push_back(v);
    want.push_back(small);
  }
  const Recording rec = read_text(d, text);
  REQUIRE(rec.rows() == 100000);
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < rec.rows(); ++r) {
    mismatches += !same_bits(rec.col("gx")[r], want[2 * r]);
    mismatches += !same_bits(rec.col("gy")[r], want[2 * r + 1]);
  }
  CHECK(mismatches == 0);
  // Spellings: a leading '+', blanks around a field, exponents, a tiny value (reads as a number),
  // nan / inf in any case where allowed.
  CsvReadOptions any;
  any.allow_non_finite = true;
  const Recording s = read_text(d,
                                "t,gx,gy,gz\n0, +1.5 ,\t-2e-3\t,1E2\n1,.5,5.,1e-400\n2,NaN,-Infinity,+inf\n"
                                "3,-nan,inf,-INF\n",
                                any);
  CHECK(s.col("gx")[0] == 1.5);
  CHECK(s.col("gy")[0] == -2e-3);
  CHECK(s.col("gz")[0] == 100.0);
  CHECK(s.col("gx")[1] == 0.5);
  CHECK(s.col("gy")[1] == 5.0);
  CHECK(s.col("gz")[1] == 0.0);
  CHECK(std::isnan(s.col("gx")[2]));
  CHECK(s.col("gy")[2] == -INFINITY);
  CHECK(s.col("gz")[2] == INFINITY);
  CHECK(std::isnan(s.col("gx")[3]));
  CHECK(s.col("gz")[3] == -INFINITY);
}

TEST_CASE("csv reader: messages name the line and the column; the field count first", "[readers][csv]") {
  cli::TempDir d;
  const std::string p = d / "in.csv";
  CHECK_THROWS_WITH(read_text(d, "t,gx,gy\n0,1,2\n1,x,2\n"),
                    Contains(p + ":3: column 'gx': expected a number, got 'x'"));
  CHECK_THROWS_WITH(read_text(d, "t,gx,gy\n0,1,2\n1,1\n"),
                    Contains(p + ":3: expected 3 fields as in the header, got 2"));
  CHECK_THROWS_WITH(read_text(d, "t,gx,gy\n0,1,2,3\n"),
                    Contains(p + ":2: expected 3 fields as in the header, got 4"));
  // A cuyo recording read as csv: the message says which format it looks like.
  CHECK_THROWS_WITH(
      read_text(d, "Fs,100\nLogging Type,1\nax,ay,az,gx,gy,gz\n1,2,3,4,5,6\n"),
      Contains(p + ":3: expected 2 fields as in the header, got 6 (the file opens with 'Fs,...' "
                   "rows, as a cuyo recording does: read it with --format cuyo)"));
  // A bad value on a row of the wrong width: the width is what is reported.
  CHECK_THROWS_WITH(read_text(d, "t,gx,gy\n0,x\n"),
                    Contains(p + ":2: expected 3 fields as in the header, got 2"));
  CHECK_THROWS_WITH(read_text(d, "t,gx,gy\n0,1,\n"),
                    Contains(p + ":2: column 'gy': expected a number, got ''"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n0,nan\n"),
                    Contains(p + ":2: column 'gx': value is nan (not finite)"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n0,1e400\n"),
                    Contains(p + ":2: column 'gx': 1e400 is beyond the range of a double"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n0,1e5x\n"),
                    Contains(p + ":2: column 'gx': expected a number, got '1e5x'"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n0,1 2\n"),
                    Contains(p + ":2: column 'gx': expected a number, got '1 2'"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n0,++1\n"), Contains("expected a number, got '++1'"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n1,0\n# c\n1,0\n"),
                    Contains(p + ":4: column 't': time goes backwards or repeats (1 after 1)"));
  CHECK_THROWS_WITH(read_text(d, "t,gx,gx\n"), Contains(p + ":1: column 'gx' appears twice"));
  CHECK_THROWS_WITH(read_text(d, "# only\n\n"), Contains(p + ": no header row (empty file?)"));
  CHECK_THROWS_WITH(read_text(d, "t,gx\n"), Contains(p + ": no data rows after the header"));
  CHECK_THROWS_WITH(read_csv(d / "missing.csv"), Contains("missing.csv: cannot open"));
}

TEST_CASE("csv reader: BOM, CRLF, comments, metadata, long lines, no final newline; rows keep their lines",
          "[readers][csv]") {
  cli::TempDir d;
  const std::string label(5u << 20, 'L');  // longer than a 4 MiB block
  const Recording r = read_text(d,
                                "\xEF\xBB\xBF# sensor_id = abc\r\n# imucal "
                                "rate_hz=200\r\nt,gx,label,,\r\n0,1,a,,\r\n\r\n# mid\r\n  \r\n"
                                "0.005,2," +
                                    label + "\r\n0.01,3,c");
  CHECK(r.metadata.at("sensor_id") == "abc");
  CHECK(r.metadata.at("rate_hz") == "200");
  REQUIRE(r.rows() == 3);
  CHECK(r.col("gx")[2] == 3.0);
  CHECK(r.text.at("label")[1] == label);
  CHECK(r.text.at("label")[2] == "c");
  CHECK(r.header_line == 3);
  CHECK(r.line_of(0) == 4);
  CHECK(r.line_of(1) == 8);
  CHECK(r.line_of(2) == 9);
  CHECK(r.line.runs() == 2);
  CHECK(r.line_of(3) == 0);  // beyond the rows
}

TEST_CASE(
    "csv reader: plain rows (fast path) and other rows mixed across blocks keep values, lines, messages",
    "[readers][csv]") {
  cli::TempDir d;
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> kind(0, 39);
  std::normal_distribution<double> g(0.0, 1.0);
  // ~9 MB: the rows cross two 4 MiB block ends; one row in 40 is not plain (blanks, '+', CRLF,
  // a comment or a blank line between rows, an exponent, a value beyond 19 digits).
  std::string text = "# rate_hz=200\nt,gx,gy\n";
  std::vector<double> want;
  std::vector<std::size_t> lines;
  std::size_t line = 2;
  for (int r = 0; r < 300000; ++r) {
    const double v = 0.01 * g(rng);
    std::string a = imucal::host::format_number(v), b = imucal::host::format_number(9.81 + v);
    std::string t = imucal::host::format_number(r / 200.0);
    std::string row = t + "," + a + "," + b + "\n";
    switch (kind(rng)) {
      case 0: row = t + ", " + a + "," + b + "\n"; break;
      case 1: row = t + "," + (a[0] == '-' ? a : "+" + a) + "," + b + "\r\n"; break;
      case 2: row = "# c\n" + row, ++line; break;
      case 3: row = "\n" + row, ++line; break;
      case 4: row = t + "," + a + "," + b + "\r\n"; break;
      case 5: row = t + "," + a + "," + b + "000000000000000000000\n"; break;
      default: break;
    }
    text += row;
    double av = 0.0, bv = 0.0;
    std::from_chars(a.data(), a.data() + a.size(), av);
    std::from_chars(b.data(), b.data() + b.size(), bv);
    want.push_back(av);
    want.push_back(bv);
    lines.push_back(++line);
  }
  const Recording rec = read_text(d, text);
  REQUIRE(rec.rows() == 300000);
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < rec.rows(); ++r) {
    mismatches += !same_bits(rec.col("gx")[r], want[2 * r]);
    mismatches += rec.col("gy")[r] != want[2 * r + 1];  // the 0-padded spelling reads the same value
    mismatches += rec.line_of(r) != lines[r];
    mismatches += rec.col("t")[r] != r / 200.0;
  }
  CHECK(mismatches == 0);
  // A defect after many plain rows is reported at its own line, as the general path words it.
  const std::string p = d / "in.csv";
  std::string bad = "t,gx\n";
  for (int r = 0; r < 250000; ++r) bad += std::to_string(r) + ",0.5\n";
  CHECK_THROWS_WITH(read_text(d, bad + "250000,0.5x\n"),
                    Contains(p + ":250002: column 'gx': expected a number, got '0.5x'"));
  CHECK_THROWS_WITH(
      read_text(d, bad + "249999,1\n"),
      Contains(p + ":250002: column 't': time goes backwards or repeats (249999 after 249999)"));
  CHECK_THROWS_WITH(read_text(d, bad + "250000,1e400\n"),
                    Contains(p + ":250002: column 'gx': 1e400 is beyond the range of a double"));
  CHECK_THROWS_WITH(read_text(d, bad + "250000,1,2\n"),
                    Contains(p + ":250002: expected 2 fields as in the header, got 3"));
}
