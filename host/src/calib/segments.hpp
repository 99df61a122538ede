// Static and constant-rate segments of calibration recordings (thesis 3.1 SPST, 3.2 angle rate
// test), taken from the `label` column or found automatically.
//
// Labels: x_up x_down y_up y_down z_up z_down (static; "x_up": body +x points up, the accel's x
// reads +g) and rot_x_ccw rot_x_cw ... (constant rate about that body axis; ccw = positive
// right-hand rate, cw = negative). Empty label = transition.
//
// Automatic detection, per file (windows of W ~ 1 s, one every W/8 samples):
//   noise floor  sigma0 = low percentile (10 %) of the window std, per sensor, learnt from the data,
//                at least q / sqrt(12), q the data's resolution (resolution.hpp: a channel that
//                sits on one or two values has window stds of 0 but is not noise-free)
//   steady       window std < 4 sigma0 (gyro and accel), with a floor of 1e-3 K (gyro) and
//                1e-3 g (accel) so that noise-free data still segments; a rotation's gyro may
//                exceed it up to rate_ripple |w_c| (a table servo's dither or ripple) when its
//                mean stays within the threshold of the windows one window before and after
//   static level b0 = the gyro mean shared by the most steady windows as a rest (|g - b0| < 0.1 K)
//                or a rotation about gravity at K (||g - b0| - K| < 0.25 K): the gyro bias, which
//                on a cheap part (20 deg/s) is no longer small against K. w_c = g - b0.
//   static       steady, |w_c| < 0.1 K and gravity does not turn within the window
//                (g |w_c x a^| W < the accel threshold: else a slow tilt, a transition); pose =
//                dominant accel axis and its sign
//   rate         steady, |w_c| >= 0.1 K, about gravity (|w_c x a^| < 0.2 |w_c|: else a tilt);
//                label = dominant axis of w_c and its sign
//   horizontal   gyro steady, |w_c| >= 0.5 K, the accel turning (not steady) but its component
//   rate         along the rotation axis steady and < 0.2 g, the other two of rms g (+-20 %):
//                a table whose axis is horizontal; same labels
//   edges        a run of equal window labels is trimmed by a further half window at each end,
//                so a full window W is dropped next to every transition; runs shorter than W
//                are dropped. Repeated labels are pooled later (observations.hpp).
// Rate segments (both paths) are then cut to whole turns so that what turns in the body frame
// averages out: about a vertical axis the horizontal Earth rate, n 2 pi / K s from the segment's
// start (by t when the segment has gaps; left as is when shorter than a turn); about a horizontal
// axis also gravity, so there the turns are counted on gravity itself, the angle of the accel in
// the plane normal to the axis (independent of the gyro's bias and scale), and a segment of less
// than one turn is not a rate hold (auto: dropped as a transition; labels: an error).
// Units: t in s, gyro in rad/s, accel in m/s^2 (K and g in the same units).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "io/units.hpp"

namespace imucal::host::calib {

enum class Motion { kStatic, kRate };

struct SegmentLabel {
  Motion motion = Motion::kStatic;
  int axis = 0;  // 0 x, 1 y, 2 z
  int sign = 1;  // static: +1 up, -1 down; rate: +1 ccw (positive rate), -1 cw
  std::string name() const;
  bool operator==(const SegmentLabel& o) const {
    return motion == o.motion && axis == o.axis && sign == o.sign;
  }
  bool operator!=(const SegmentLabel& o) const { return !(*this == o); }
};

std::optional<SegmentLabel> parse_label(const std::string& text);  // nullopt: not a label
std::vector<SegmentLabel> all_static_labels();                     // x_up .. z_down
std::vector<SegmentLabel> all_rate_labels();                       // rot_x_ccw .. rot_z_cw

struct Segment {
  SegmentLabel label;
  std::size_t file = 0;   // index of the recording
  std::string source;     // its file name
  std::size_t begin = 0;  // rows [begin, end)
  std::size_t end = 0;
  double t_start = 0.0;  // s, first and last sample
  double t_end = 0.0;
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d gyro_var = Eigen::Vector3d::Zero();    // sample variance, (rad/s)^2
  Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d accel_var = Eigen::Vector3d::Zero();   // (m/s^2)^2
  bool horizontal_axis = false;  // rate: the rotation axis is horizontal (set by find_segments)
  std::size_t samples() const { return end - begin; }
};

// A rate segment whose axis is horizontal: rms accel along the axis < 0.2 of the total rms.
bool is_horizontal_axis(const Segment& s);

enum class SegmentSource { kDefault, kAuto, kLabel };  // kDefault: labels when present, else auto

struct DetectOptions {
  double window_s = 1.0;              // window length, s
  double rate_ref = 1.0;              // K, rad/s
  double gravity = kStandardGravity;  // g, m/s^2
  double noise_percentile = 0.1;      // which window std is taken as the noise floor
  double steady_factor = 4.0;         // steady: window std < factor * noise floor
  bool whole_turns = true;            // cut rate segments to whole turns of 2 pi / rate_ref
  double rate_ripple = 0.015;         // a rate hold's gyro may ripple by this fraction of its rate
};

struct DetectReport {
  std::size_t window_samples = 0;
  double gyro_noise_floor = 0.0;   // rad/s, window std at the percentile
  double accel_noise_floor = 0.0;  // m/s^2
  double gyro_threshold = 0.0;     // rad/s
  double accel_threshold = 0.0;    // m/s^2
  double gyro_resolution = 0.0;    // rad/s, largest q of gx gy gz (resolution.hpp)
  double accel_resolution = 0.0;   // m/s^2
  Eigen::Vector3d gyro_static_level = Eigen::Vector3d::Zero();  // b0, rad/s
};

// Mean and variance of the rows [begin, end) of a recording.
Segment make_segment(const Recording& rec, std::size_t file, const SegmentLabel& label, std::size_t begin,
                     std::size_t end);

// Runs of one non-empty label; InputError "FILE:LINE: unknown label 'foo'" otherwise.
std::vector<Segment> segments_from_labels(const Recording& rec, std::size_t file);

std::vector<Segment> detect_segments(const Recording& rec, std::size_t file, const DetectOptions& opt,
                                     DetectReport* report = nullptr);

// Requires t, gx..az; picks labels or detection per `source`. `used` gets "label" or "auto".
std::vector<Segment> find_segments(const Recording& rec, std::size_t file, SegmentSource source,
                                   const DetectOptions& opt, std::string* used = nullptr,
                                   DetectReport* report = nullptr);

}  // namespace imucal::host::calib
