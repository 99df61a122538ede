// One reader per recording format of docs/interfaces (spec/interfaces.md), all streaming line by
// line into the kept columns only (recording_builder.hpp). Each returns t in s and the sensors in
// the units of `units` (defaults per format below), with metadata format, rate_hz when known.
//   imutk   two files `t x y z` (blank-separated; MATLAB save -ascii), accel and gyro sharing
//           their timestamps row by row. Default units: counts (imu_tk's data are raw ADC counts).
//   imucal  header with acc_x..acc_z, gyr_x..gyr_z (any order), optional `part` (section label,
//           becomes `label`) and `samples` / `n_samples` (a sample counter; not the time itself:
//           the peer's annotated sessions list sections out of recording order); t advances by
//           1 / rate a row, by (counter step) / rate where the counter steps forward by more than
//           one within a section (rows dropped there: a gap in t, which the readers' time base
//           reports and ferraris bridges), and 1 / rate at a new section or where the counter
//           goes back (rate required). Default units: counts.
//   cuyo    rows `key,value` (Fs, Logging Type, Initialization time, Waiting time) then the header
//           ax,ay,az,gx,gy,gz; t = row / Fs. Metadata init_static_s, pose_wait_s. Default: counts.
//   xsens   MT Manager ASCII export: `//` comment lines ("Update Rate: 100.0Hz"), a header naming
//           PacketCounter and/or SampleTimeFine, Acc_X..Acc_Z, Gyr_X..Gyr_Z, optional Temperature;
//           tab, ';' or ',' separated. t from SampleTimeFine (1e-4 s ticks, 32-bit wrap), else
//           PacketCounter (16-bit wrap) / rate. PacketCounter is also kept as `counter` (its gaps
//           are dropped packets, time_base.hpp). Default units: m/s2, rad/s.
//   column  no header: one sample a line, numbers separated by blanks, tabs, ',' or ';' (`#`, `%`
//           comments). Fields named by `names` in order ("-" skips one; `label` is text, the rest
//           numbers), else by their count: 1 value,
//           6 gx gy gz ax ay az, 7 t gx gy gz ax ay az. Every field but t and counter becomes
//           (v - offset) * scale, parsed in long double (a 10 MHz frequency record keeps its digits).
//           No time unless a field is t (or counter): read_recording makes it. Default units: SI.
//   npy     NumPy .npy (numpy.save): float/int/bool columns, C or Fortran order, or a structured
//           array of named fields; read in blocks straight into the kept columns. Default: SI.
//   euroc   imu0/data.csv (or a folder holding it, or mav0/imu0/data.csv): #timestamp [ns],
//           w_RS_S_x..z [rad s^-1], a_RS_S_x..z [m s^-2]; t = (ts - ts_0) 1e-9. Default: SI.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/readers/recording_builder.hpp"
#include "io/recording.hpp"

namespace imucal::host::readers {

struct Units {
  std::optional<GyroUnit> gyro;  // unset: the format's default
  std::optional<AccelUnit> accel;
  // Nominal sensitivities (datasheet) that take counts to SI; unset: counts stay counts.
  std::optional<double> gyro_counts_per_deg_s;  // counts per deg/s
  std::optional<double> accel_counts_per_g;     // counts per g (9.80665 m/s^2)
};

Recording read_imutk(const std::string& acc_path, const std::string& gyro_path, const Units& units);
Recording read_imucal(const std::string& path, std::optional<double> rate_hz, const Units& units);
Recording read_cuyo(const std::string& path, std::optional<double> rate_hz, const Units& units);
Recording read_xsens(const std::string& path, std::optional<double> rate_hz, const Units& units);
Recording read_euroc(const std::string& path, const Units& units);
// The column and npy formats' names for a line of `fields` numbers when none are given: 1 value,
// 6 gx gy gz ax ay az, 7 t gx gy gz ax ay az; empty for any other count.
std::vector<std::string> names_by_count(std::size_t fields);
// The columns as read, numeric, no unit conversion (read_recording applies the units).
Recording read_column_table(const std::string& path, const std::vector<std::string>& names,
                            long double offset = 0.0L, long double scale = 1.0L);
// The `npy` format (npy_header.hpp): a 1-D or 2-D numeric array, its columns named as the column
// format's (names, else by count), or a structured array, named by its fields (names renames
// them). Every column but t and counter becomes (v - offset) * scale. NaN / inf refused unless
// allow_non_finite (then only outside t and counter). Row numbers stand for lines in messages.
Recording read_npy(const std::string& path, const std::vector<std::string>& names, long double offset,
                   long double scale, bool allow_non_finite);

}  // namespace imucal::host::readers
