// The csv reader on two threads (io/csv_second_half.hpp): whatever the file holds past its middle
// -- plain rows, comments and blank lines, nan, a defect, t going backwards at or near the split,
// a last line without '\n', rows across the worker's 4 MiB blocks -- the recording (every value's
// bits, every row's line, the metadata) or the message is the same as on one thread
// (IMUCAL_THREADS=1). The split is forced on small files with CsvReadOptions::split_min_bytes.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "../functional/cli_run.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "io/worker_threads.hpp"

using imucal::host::CsvReadOptions;
using imucal::host::format_number;
using imucal::host::read_csv;
using imucal::host::Recording;

namespace {

// The recording, or the message, with IMUCAL_THREADS set to `threads`.
struct Outcome {
  Recording rec;
  std::string error;
};
Outcome read_with(const std::string& path, const char* threads, CsvReadOptions o) {
  setenv("IMUCAL_THREADS", threads, 1);
  o.split_min_bytes = 1;
  Outcome out;
  try {
    out.rec = read_csv(path, o);
  } catch (const imucal::host::InputError& e) {
    out.error = e.what();
  }
  unsetenv("IMUCAL_THREADS");
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Reads `text` on one thread and on two and checks that the outcomes agree; returns the outcome.
Outcome check_same(const cli::TempDir& d, const std::string& text, CsvReadOptions o = {}) {
  cli::write_text(d / "in.csv", text);
  const Outcome one = read_with(d / "in.csv", "1", o);
  const Outcome two = read_with(d / "in.csv", "2", o);
  CHECK(two.error == one.error);
  CHECK(two.rec.column_order == one.rec.column_order);
  CHECK(two.rec.metadata == one.rec.metadata);
  CHECK(two.rec.header_line == one.rec.header_line);
  REQUIRE(two.rec.rows() == one.rec.rows());
  for (const auto& [name, col] : one.rec.numeric) CHECK(same_bits(two.rec.numeric.at(name), col));
  CHECK(two.rec.text == one.rec.text);
  std::size_t line_mismatches = 0;
  for (std::size_t r = 0; r < one.rec.rows(); ++r)
    line_mismatches += two.rec.line_of(r) != one.rec.line_of(r);
  CHECK(line_mismatches == 0);
  return two;
}

std::string rows_text(int n, int from = 0, const std::string& eol = "\n") {
  std::mt19937_64 rng(static_cast<std::uint64_t>(n + from));
  std::normal_distribution<double> g(0.0, 1.0);
  std::string s;
  for (int r = from; r < from + n; ++r)
    s += format_number(r / 200.0) + "," + format_number(0.01 * g(rng)) + "," + format_number(9.81 + g(rng)) +
         eol;
  return s;
}

}  // namespace

TEST_CASE("worker threads: IMUCAL_THREADS is read and checked", "[readers][csv][threads]") {
  setenv("IMUCAL_THREADS", "3", 1);
  CHECK(imucal::host::worker_threads() == 3);
  for (const char* bad : {"0", "-2", "abc", "2x", "65"}) {
    setenv("IMUCAL_THREADS", bad, 1);
    CHECK_THROWS_WITH(imucal::host::worker_threads(),
                      Catch::Contains("IMUCAL_THREADS: expected a whole number"));
  }
  unsetenv("IMUCAL_THREADS");
  CHECK(imucal::host::worker_threads() >= 1);
  // Every task runs once, and a task's exception reaches the caller after all have joined.
  setenv("IMUCAL_THREADS", "2", 1);
  std::vector<int> ran(7, 0);
  imucal::host::run_on_workers(7, [&](std::size_t t) { ++ran[t]; });
  CHECK(ran == std::vector<int>(7, 1));
  CHECK_THROWS_WITH(imucal::host::run_on_workers(4,
                                                 [](std::size_t t) {
                                                   if (t == 3) throw imucal::host::InputError("task 3");
                                                 }),
                    "task 3");
  unsetenv("IMUCAL_THREADS");
}

TEST_CASE("csv reader on two threads: the same recording as on one", "[readers][csv][threads]") {
  cli::TempDir d;
  const std::string head = "# rate_hz=200\nt,gx,gy\n";
  SECTION("plain rows, LF and CRLF") {
    CHECK(check_same(d, head + rows_text(5000)).rec.rows() == 5000);
    CHECK(check_same(d, head + rows_text(5000, 0, "\r\n")).rec.rows() == 5000);
  }
  SECTION("comments, metadata and blank lines in the second half") {
    const Outcome o = check_same(
        d, head + rows_text(3000) + "# late=1\n\n" + rows_text(10, 3000) + "  \n" + rows_text(2000, 3010));
    CHECK(o.rec.metadata.at("late") == "1");
    CHECK(o.rec.rows() == 5010);
  }
  SECTION("no final newline, a last line alone") {
    CHECK(check_same(d, head + rows_text(4000) + "20,1,2").rec.rows() == 4001);
  }
  SECTION("nan past the middle: refused with its line, or kept with allow_non_finite") {
    const std::string text = head + rows_text(3000) + "15,nan,1\n" + rows_text(1000, 3001);
    CHECK_THAT(check_same(d, text).error, Catch::Contains(":3003: column 'gx': value is nan (not finite)"));
    CsvReadOptions o;
    o.allow_non_finite = true;
    CHECK(check_same(d, text, o).rec.rows() == 4001);
  }
  SECTION("a defect past the middle is reported at its line") {
    CHECK_THAT(check_same(d, head + rows_text(3000) + "15,1,x\n" + rows_text(10, 3001)).error,
               Catch::Contains(":3003: column 'gy': expected a number, got 'x'"));
    CHECK_THAT(check_same(d, head + rows_text(3000) + "15,1\n").error,
               Catch::Contains(":3003: expected 3 fields as in the header, got 2"));
  }
  SECTION("t repeating at every row around the split") {
    for (int at = 1900; at < 2100; ++at) {
      const std::string text = head + rows_text(at) + rows_text(4000 - at, at - 1);
      const Outcome o = check_same(d, text);
      CHECK_THAT(o.error,
                 Catch::Contains(":" + std::to_string(at + 3) + ": column 't': time goes backwards"));
      CsvReadOptions any_t;
      any_t.require_increasing_time = false;
      CHECK(check_same(d, text, any_t).rec.rows() == 4000);
    }
  }
  SECTION("a text column: one thread (nothing to split), the same result") {
    std::string text = "t,gx,label\n";
    for (int r = 0; r < 3000; ++r) text += std::to_string(r) + ",1,a\n";
    CHECK(check_same(d, text).rec.rows() == 3000);
  }
  SECTION("~20 MB: the worker's rows cross its 4 MiB blocks") {
    CHECK(check_same(d, head + rows_text(400000) + "# mid=2\n" + rows_text(200000, 400000)).rec.rows() ==
          600000);
  }
}
