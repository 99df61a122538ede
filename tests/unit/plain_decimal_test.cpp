// The csv reader's fast number path (io/plain_decimal.hpp): wherever it takes a text, the double
// and the end are bit for bit fast_float::from_chars' (the reader's general path; std::from_chars
// gives the same doubles, but reports underflow and overflow as errors) -- shortest digits and %.12g / %.17g
// of random doubles of every exponent, random digit strings of 1-22 digits with exponents, the halfway and
// edge cases of double rounding -- and it leaves to the general path what is not its form.
#include <catch2/catch.hpp>

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "io/plain_decimal.hpp"

using imucal::host::parse_plain_decimal;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// parse_plain_decimal on `s` (in a padded buffer, followed by `after`); true if it took the text.
bool check(const std::string& s, char after = ',') {
  std::string buf = s + after + std::string(16, '\0');
  double v = 0.0;
  const char* end = parse_plain_decimal(buf.data(), v);
  if (end == nullptr) return false;
  double want = 0.0;
  const auto r = fast_float::from_chars(buf.data(), buf.data() + s.size() + 1, want);
  INFO("text '" << s << "'");
  REQUIRE(r.ec == std::errc());
  REQUIRE(end == r.ptr);
  REQUIRE(same_bits(v, want));
  return true;
}

}  // namespace

TEST_CASE("plain decimal: random doubles in the spellings writers use are read as from_chars reads them",
          "[readers][csv]") {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  int taken = 0, tried = 0;
  for (int k = 0; k < 200000; ++k) {
    double d;
    const std::uint64_t b = bits(rng);
    std::memcpy(&d, &b, sizeof d);
    if (!std::isfinite(d)) continue;
    char text[64];
    const auto r = std::to_chars(text, text + sizeof text, d);
    taken += check(std::string(text, r.ptr)) ? 1 : 0;
    std::snprintf(text, sizeof text, "%.12g", d);
    taken += check(text) ? 1 : 0;
    std::snprintf(text, sizeof text, "%.17g", d);
    taken += check(text, '\n') ? 1 : 0;
    tried += 3;
  }
  // Almost all of them take the fast path (the rest: 20+ digit significands of %.17g in fixed form).
  CHECK(taken > tried * 9 / 10);
}

TEST_CASE("plain decimal: random digit strings, fixed and exponent forms", "[readers][csv]") {
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<int> digit(0, 9), len(1, 22), exp10(-340, 330), coin(0, 3);
  for (int k = 0; k < 200000; ++k) {
    std::string s = coin(rng) == 0 ? "-" : "";
    const int n = len(rng);
    const int point = coin(rng) == 0 ? -1 : std::uniform_int_distribution<int>(1, n)(rng);
    for (int i = 0; i < n; ++i) {
      if (i == point) s += '.';
      s += static_cast<char>('0' + digit(rng));
    }
    if (coin(rng) == 1) s += (coin(rng) == 0 ? "E" : "e") + std::to_string(exp10(rng));
    check(s);
  }
}

TEST_CASE("plain decimal: rounding edges and the forms left to the general path", "[readers][csv]") {
  for (const char* s : {"0",
                        "-0",
                        "0.0",
                        "-0.000",
                        "9007199254740992",
                        "9007199254740993",
                        "9007199254740995",
                        "1e22",
                        "1e23",
                        "2.2250738585072011e-308",
                        "2.2250738585072014e-308",
                        "4.9406564584124654e-324",
                        "2.4703282292062327e-324",
                        "2.4703282292062328e-324",
                        "1.7976931348623157e308",
                        "1.7976931348623158e308",
                        "0.1",
                        "0.3",
                        "123456789012345678",
                        "18446744073709551615",
                        "1e-400",
                        "-1e-400",
                        "1.",
                        "1.e5",
                        "12345678.87654321",
                        "0.00000000000000000000000000000000000001",
                        "3.4e-05"}) {
    check(s);
    check(s, '\r');
  }
  // Infinite results are returned as inf (the reader then takes its general path, which refuses them).
  double v = 0.0;
  std::string big = std::string("1e400") + std::string(16, '\0');
  REQUIRE(parse_plain_decimal(big.data(), v) != nullptr);
  CHECK(std::isinf(v));
  for (const char* s : {"", "-", ".5", "+1", "nan", "inf", "-inf", "1e", "1e+", "e5", "1e123456", " 1", "--1",
                        "18446744073709551616", "0x10", "-.5"}) {
    std::string buf = std::string(s) + std::string(16, '\0');
    double w = 0.0;
    const char* end = parse_plain_decimal(buf.data(), w);
    INFO("text '" << s << "'");
    // Either refused, or (for a prefix that is a number, as "0" of "0x10") stopped where from_chars stops.
    if (end != nullptr) {
      double want = 0.0;
      const auto r = fast_float::from_chars(buf.data(), buf.data() + std::strlen(s), want);
      REQUIRE(r.ec == std::errc());
      CHECK(end == r.ptr);
      CHECK(same_bits(w, want));
    }
  }
  // The forms that must be refused outright.
  for (const char* s :
       {"", "-", ".5", "+1", "nan", "inf", "1e", "1e+", "1e123456", " 1", "18446744073709551616"}) {
    std::string buf = std::string(s) + std::string(16, '\0');
    double w = 0.0;
    INFO("text '" << s << "'");
    CHECK(parse_plain_decimal(buf.data(), w) == nullptr);
  }
}
