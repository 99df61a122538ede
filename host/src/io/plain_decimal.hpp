// The csv reader's fast path for the numbers recordings are made of: [-]D+[.D*][(e|E)[+-]D+] (no
// '+', no blanks, no nan / inf, no leading '.'). The digits are read eight at a time (SWAR: the
// run of leading digits of an 8-byte word found with one mask, converted with three
// multiplications), giving the decimal significand w (exact while it fits in 64 bits) and the
// power of ten q, value = (-1)^s w 10^q. The double is then
//   Clinger's exact path   w <= 2^53 and |q| <= 22: w / 10^-q or w * 10^q, one correctly rounded
//                          operation on exact operands;
//   else Eisel-Lemire      fast_float::compute_float (the same routine fast_float::from_chars runs
//                          after its own parse), refused where it reports an unsure result.
// Both are correctly rounded (nearest, ties to even), so the value is bit for bit the one
// fast_float::from_chars and std::from_chars give for the same text. Anything else (more digits
// than 64 bits hold, an exponent of 6+ digits, an unsure Eisel-Lemire result, any other syntax)
// returns nullptr and the caller takes its general path, which judges the text and words the
// error. Reads up to 8 bytes past the number's last character: the caller's buffer must be padded.
#pragma once

#include <fast_float/fast_float.h>

#include <cstdint>
#include <cstring>

namespace imucal::host {

namespace plain_decimal_detail {

inline constexpr std::uint64_t kPow10[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
inline constexpr double kExact10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Appends the run of decimal digits at p to w (w = w 10^L + digits); p moves past them. Returns
// the number of digits; `overflow` is set when w no longer holds the significand exactly.
inline int digit_run(const char*& p, std::uint64_t& w, bool& overflow) noexcept {
  int total = 0;
  for (;;) {
    std::uint64_t u;
    std::memcpy(&u, p, 8);  // little-endian: byte 0 is the first character
    // High bit of each byte that is not '0'..'9'; the lowest one is the first non-digit (carries
    // and borrows only run from earlier bytes, which are digits, so they cannot reach it).
    const std::uint64_t not_digit =
        ((u + 0x4646464646464646ULL) | (u - 0x3030303030303030ULL)) & 0x8080808080808080ULL;
    const int n = not_digit != 0 ? __builtin_ctzll(not_digit) >> 3 : 8;
    if (n == 0) return total;
    // The n digits' values moved to the top n bytes (leading zero digits below), then 8 digits to
    // an integer by pairs, fours and eights.
    std::uint64_t v = (u - 0x3030303030303030ULL) << (64 - 8 * n);
    v = v * 10 + (v >> 8);
    v = (((v & 0x000000FF000000FFULL) * 0x000F424000000064ULL) +
         (((v >> 16) & 0x000000FF000000FFULL) * 0x0000271000000001ULL)) >>
        32;
    overflow |= __builtin_mul_overflow(w, kPow10[n], &w);
    overflow |= __builtin_add_overflow(w, v & 0xFFFFFFFFULL, &w);
    p += n;
    total += n;
    if (n < 8) return total;
  }
}

}  // namespace plain_decimal_detail

// Parses the number at p into v; returns the character after it, or nullptr (see above).
inline const char* parse_plain_decimal(const char* p, double& v) noexcept {
  using namespace plain_decimal_detail;
  const bool negative = *p == '-';
  p += negative ? 1 : 0;
  std::uint64_t w = 0;
  bool overflow = false;
  if (digit_run(p, w, overflow) == 0) return nullptr;
  std::int64_t q = 0;
  if (*p == '.') {
    ++p;
    q = -digit_run(p, w, overflow);
  }
  if (*p == 'e' || *p == 'E') {
    ++p;
    const bool neg_exp = *p == '-';
    p += (*p == '-' || *p == '+') ? 1 : 0;
    int e = 0, n = 0;
    for (; n < 6 && *p >= '0' && *p <= '9'; ++n, ++p) e = e * 10 + (*p - '0');
    if (n == 0 || n == 6) return nullptr;
    q += neg_exp ? -e : e;
  }
  if (overflow) return nullptr;
  if (w <= (std::uint64_t{1} << 53) && q >= -22 && q <= 22) {
    const double d = static_cast<double>(w);
    const double r = q < 0 ? d / kExact10[-q] : d * kExact10[q];
    v = negative ? -r : r;
    return p;
  }
  const fast_float::adjusted_mantissa am = fast_float::compute_float<fast_float::binary_format<double>>(q, w);
  if (am.power2 < 0) return nullptr;
  fast_float::to_float(negative, am, v);
  return p;
}

}  // namespace imucal::host
