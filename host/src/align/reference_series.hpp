// The reference of `imucal align`: a recording on its own clock (docs/align.md), read into the
// signal the clock fit correlates and the attitude the truth columns need.
//   rate        `gx gy gz` (rad/s): a second IMU or a rate log, in the reference's own frame;
//               optional `ax ay az` (m/s^2, the reference IMU's specific force)
//   angle       `angle` (rad): a table encoder about the IMU body axis `--axis` (x|y|z|-x|-y|-z),
//               which points up; the signal is d angle / dt (rad/s) from the angle's cubic spline
//   quaternion  `qw qx qy qz`: q_nb, reference body to ENU world (v_n = q v_b), scalar first, signs
//               made continuous; the signal is the body rate w_nb^b = 2 Im(q^* dq/dt) / |q|^2 (rad/s)
//               from the cubic spline of the four components (reference_signal.hpp)
// Formats: `csv` (a header with `t` and the columns above, any order, # comments; recording.hpp) or
// `column` (no header; the fields named by --reference-columns, e.g. gx,gy,gz,t). t is converted
// to s by `time_scale` (s per file unit: 1e-9 for ns) and kept as t0 (s, extended precision) plus
// t_rel = (t - t_first) * time_scale, so ns stamps of a phone (~1e6 s) lose nothing.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace imucal::host::align {

enum class ReferenceKind { kRate, kAngle, kQuaternion };
const char* reference_kind_name(ReferenceKind k);  // "rate" | "angle" | "quaternion"

struct ReferenceOptions {
  std::string format = "csv";             // csv | column
  std::vector<std::string> column_names;  // column: the fields' names ('-' skips one)
  double time_scale = 1.0;                // s per unit of the file's t
  std::string axis;                       // angle: the body axis of the table, "z", "-x", ...
};

struct ReferenceSeries {
  std::string source;
  ReferenceKind kind = ReferenceKind::kRate;
  long double t0 = 0.0L;                           // s, first stamp on the reference clock
  std::vector<double> t_rel;                       // s since t0
  std::vector<std::vector<double>> sig;            // the splined channels: rate gx gy gz (rad/s); quaternion
                                                   // qw qx qy qz; angle the angle itself (rad)
  std::vector<std::vector<double>> accel;          // rate with ax ay az: 3 channels, m/s^2; else empty
  std::vector<Eigen::Quaterniond> q_nb;            // quaternion: the attitude at each sample
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // angle: unit body axis (up)
  std::size_t rows() const { return t_rel.size(); }
  double median_step() const;  // s
};

// Throws InputError naming the file and line on a missing column, a bad number, t not increasing,
// fewer than 10 samples, or a quaternion far from unit norm.
ReferenceSeries read_reference(const std::string& path, const ReferenceOptions& opt);

// The unit body axis of "x", "-y", ... ; throws InputError otherwise.
Eigen::Vector3d parse_axis(const std::string& text);

}  // namespace imucal::host::align
