// Benchmark of reading a recording (issue #14, first row): `read_bench FILE.csv [repeats]` reads
// FILE with the one reader every command uses (readers::read_recording, format csv) and prints the
// file size, the best wall time, MB/s (10^6 bytes of file per second) and the peak resident set
// size (getrusage ru_maxrss) beside the size of the numeric data it holds (rows x numeric columns
// x 8 bytes). `read_bench --make FILE.csv ROWS [COLS]` writes a test file first: t at 200 Hz and
// COLS-1 (2..6, default 6) channels of gx gy gz ax ay az with shortest round-trip digits, the way
// `imucal simulate` writes them. Not a ctest test: timings depend on the machine; compare builds
// by running them alternately on the same file.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "io/readers/read_recording.hpp"
#include "io/recording.hpp"

using namespace imucal::host;

namespace {

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

int make_file(const char* path, std::size_t rows, int cols) {
  static const char* names[] = {"gx", "gy", "gz", "ax", "ay", "az"};
  std::FILE* f = std::fopen(path, "w");
  if (f == nullptr) return 1;
  std::fprintf(f, "# sensor_id=read-bench\n# rate_hz=200\nt");
  for (int c = 1; c < cols; ++c) std::fprintf(f, ",%s", names[c - 1]);
  std::fprintf(f, "\n");
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  std::string line;
  for (std::size_t r = 0; r < rows; ++r) {
    line = format_number(static_cast<double>(r) / 200.0);
    for (int c = 1; c < cols; ++c) line += "," + format_number((c <= 3 ? 0.01 : 9.81) * n(rng));
    line += '\n';
    std::fwrite(line.data(), 1, line.size(), f);
  }
  return std::fclose(f) == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::string(argv[1]) == "--make")
    return make_file(argv[2], static_cast<std::size_t>(std::atof(argv[3])),
                     argc > 4 ? std::atoi(argv[4]) : 7);
  if (argc < 2) {
    std::fprintf(stderr, "usage: read_bench FILE.csv [repeats] | read_bench --make FILE.csv ROWS [COLS]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  double best = 1e300;
  std::size_t rows = 0, numeric = 0;
  long long bytes = 0;
  if (std::FILE* f = std::fopen(argv[1], "rb")) {
    std::fseek(f, 0, SEEK_END);
    bytes = std::ftell(f);
    std::fclose(f);
  }
  readers::ReadOptions opt;
  opt.need_sensors = false;  // a t,gx,gy,gz file (allan's input) as well as the full set
  for (int k = 0; k < repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const Recording rec = readers::read_recording("csv", argv[1], opt);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = s < best ? s : best;
    rows = rec.rows();
    numeric = rec.numeric.size();
  }
  const double data_mib = static_cast<double>(rows * numeric * 8) / 1048576.0;
  std::printf("read_bench: %s, %lld bytes, %zu rows x %zu numeric columns\n", argv[1], bytes, rows, numeric);
  std::printf("best of %d: %.3f s, %.1f MB/s; peak RSS %.1f MiB, data %.1f MiB (%.2fx)\n", repeats, best,
              static_cast<double>(bytes) / best / 1e6, peak_rss_kib() / 1024.0, data_mib,
              peak_rss_kib() / 1024.0 / data_mib);
  return 0;
}
