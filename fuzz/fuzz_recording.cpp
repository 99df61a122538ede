// libFuzzer target: every recording reader (host/src/io/readers/) through the one entry point of
// every command, readers::read_recording(), then describe_recording() and to_csv() of what it read.
// Input: byte 0 picks the format (csv, imutk, imucal, cuyo, xsens, euroc, column; mod 7), byte 1
// the read options (below), the rest is the file. imutk: the accelerometer file, a NUL byte, the
// gyro file.
//   byte 1 bits 0-1  --rate: none, 100 Hz, 0.5 Hz, 1e9 Hz
//          bit  2    allow_non_finite (apply, evaluate)
//          bit  3    need_sensors = false (allan)
//          bits 4-5  units: the format's, deg/s + g, counts with nominal sensitivities 131 / 16384,
//                    counts
//          bits 6-7  column names: by count, t gx gy gz ax ay az, counter gx gy gz ax ay az label,
//                    value
// Invariants (abort = finding): every column of an accepted recording has rows() entries, its
// values are finite (t always, the rest unless allow_non_finite), and refusals are InputError only.
#include <cmath>
#include <cstring>
#include <string>

#include "fuzz_support.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"

namespace {

using namespace imucal::host;

readers::ReadOptions options(std::uint8_t o) {
  readers::ReadOptions opt;
  static const double rates[4] = {0.0, 100.0, 0.5, 1e9};
  if (o & 3) opt.rate_hz = rates[o & 3];
  opt.allow_non_finite = (o & 4) != 0;
  opt.need_sensors = (o & 8) == 0;
  switch ((o >> 4) & 3) {
    case 1:
      opt.units.gyro = GyroUnit::kDegPerS;
      opt.units.accel = AccelUnit::kG;
      break;
    case 2:
      opt.units.gyro_counts_per_deg_s = 131.0;
      opt.units.accel_counts_per_g = 16384.0;
      break;
    case 3:
      opt.units.gyro = GyroUnit::kCounts;
      opt.units.accel = AccelUnit::kCounts;
      break;
    default: break;
  }
  switch ((o >> 6) & 3) {
    case 1: opt.column_names = {"t", "gx", "gy", "gz", "ax", "ay", "az"}; break;
    case 2: opt.column_names = {"counter", "gx", "gy", "gz", "ax", "ay", "az", "label"}; break;
    case 3: opt.column_names = {"value"}; break;
    default: break;
  }
  opt.warn = [](const std::string& w) {
    if (w.empty()) fuzz::broken("an empty warning");
  };
  return opt;
}

void check(const Recording& r, bool allow_non_finite) {
  const std::size_t n = r.rows();
  for (const auto& [name, v] : r.numeric) {
    if (v.size() != n) fuzz::broken("a numeric column's length differs from rows()");
    if (name == "t" || !allow_non_finite)
      for (double x : v)
        if (!std::isfinite(x)) fuzz::broken("a non-finite value in an accepted recording");
  }
  for (const auto& [name, v] : r.text)
    if (v.size() != n) fuzz::broken("a text column's length differs from rows()");
  (void)readers::describe_recording(r);
  if (n <= 64) (void)to_csv(r);  // the writer too, on short recordings (its cost grows with n)
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  static const std::vector<std::string> formats = readers::format_names();
  const std::string& format = formats[data[0] % formats.size()];
  readers::ReadOptions opt = options(data[1]);
  const std::uint8_t* body = data + 2;
  const std::size_t n = size - 2;
  std::string path;
  if (format == "imutk") {
    const void* nul = std::memchr(body, 0, n);
    const std::size_t na = nul ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - body) : n;
    opt.acc_path = fuzz::write_input("acc.txt", body, na);
    opt.gyro_path = fuzz::write_input("gyr.txt", body + na + (nul ? 1 : 0), n - na - (nul ? 1 : 0));
  } else {
    path = fuzz::write_input("rec", body, n);
  }
  try {
    check(readers::read_recording(format, path, opt), opt.allow_non_finite);
  } catch (const InputError&) {
  }
  return 0;
}
