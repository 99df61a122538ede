// The same short recording written in every input format (io/readers/), for the reader and CLI
// tests: kRows samples at 100 Hz, gyro and accel in integer counts, t = row / 100 s.
#pragma once

#include <cstdio>
#include <string>

#include "../functional/cli_run.hpp"

namespace fixtures {

inline constexpr int kRows = 64;
inline constexpr double kRate = 100.0;

// Counts of sample i, channel c (0..2 gyro x y z, 3..5 accel x y z): a static MPU-like part,
// z up (16384 counts = 1 g), gyro bias a few counts, a little deterministic wiggle.
inline int counts(int i, int c) {
  static const int base[6] = {-447, 156, -86, -12, -812, 15032};
  return base[c] + ((i * 7 + c * 3) % 5) - 2;
}

inline std::string row_values(int i, const char* sep, bool gyro_first) {
  std::string s;
  for (int k = 0; k < 6; ++k) {
    const int c = gyro_first ? k : (k + 3) % 6;
    s += (k ? sep : "") + std::to_string(counts(i, c));
  }
  return s;
}

inline std::string t_text(int i) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", i / kRate);
  return b;
}

// Writes FORMAT's file(s) into `d`; returns the -i path ("" for imutk: acc.txt + gyr.txt).
inline std::string write_format(const cli::TempDir& d, const std::string& format) {
  std::string s;
  if (format == "csv") {
    s = "t,gx,gy,gz,ax,ay,az\n";
    for (int i = 0; i < kRows; ++i) s += t_text(i) + "," + row_values(i, ",", true) + "\n";
    cli::write_text(d / "rec.csv", s);
    return d / "rec.csv";
  }
  if (format == "imutk") {
    std::string a, g;
    for (int i = 0; i < kRows; ++i) {
      a += t_text(i) + " " + std::to_string(counts(i, 3)) + " " + std::to_string(counts(i, 4)) + " " +
           std::to_string(counts(i, 5)) + "\n";
      g += t_text(i) + " " + std::to_string(counts(i, 0)) + " " + std::to_string(counts(i, 1)) + " " +
           std::to_string(counts(i, 2)) + "\n";
    }
    cli::write_text(d / "acc.txt", a);
    cli::write_text(d / "gyr.txt", g);
    return "";
  }
  if (format == "imucal") {
    s = "acc_x;acc_y;acc_z;gyr_x;gyr_y;gyr_z\n";
    for (int i = 0; i < kRows; ++i) s += row_values(i, ";", false) + "\n";
    cli::write_text(d / "rec.imucal.csv", s);
    return d / "rec.imucal.csv";
  }
  if (format == "cuyo") {
    s = "Fs,100\nax,ay,az,gx,gy,gz\n";
    for (int i = 0; i < kRows; ++i) s += row_values(i, ",", false) + "\n";
    cli::write_text(d / "rec.cuyo.csv", s);
    return d / "rec.cuyo.csv";
  }
  if (format == "xsens") {
    s = "// Update Rate: 100.0Hz\nPacketCounter\tGyr_X\tGyr_Y\tGyr_Z\tAcc_X\tAcc_Y\tAcc_Z\n";
    for (int i = 0; i < kRows; ++i) s += std::to_string(i + 7) + "\t" + row_values(i, "\t", true) + "\n";
    cli::write_text(d / "rec.xsens.txt", s);
    return d / "rec.xsens.txt";
  }
  if (format == "euroc") {
    s = "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],a_RS_S_x [m s^-2],"
        "a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";
    for (int i = 0; i < kRows; ++i)
      s += std::to_string(1403636579758555392LL + 10000000LL * i) + "," + row_values(i, ",", true) + "\n";
    cli::write_text(d / "data.csv", s);
    return d / "data.csv";
  }
  // column: t gx gy gz ax ay az, blank separated, no header
  s = "# t gx gy gz ax ay az\n";
  for (int i = 0; i < kRows; ++i) s += t_text(i) + " " + row_values(i, " ", true) + "\n";
  cli::write_text(d / "rec.txt", s);
  return d / "rec.txt";
}

inline const char* const kFormats[] = {"csv", "imutk", "imucal", "cuyo", "xsens", "euroc", "column"};

}  // namespace fixtures
