#include "sim/scenarios.hpp"

#include <cmath>

#include "io/errors.hpp"
#include "io/recording.hpp"
#include "model/earth.hpp"
#include "sim/gaussian_rng.hpp"

namespace imucal::host::sim {
namespace {

struct Scenario {
  const char* name;
  const char* summary;
};

const Scenario kScenarios[] = {
    {"six-position", "SPST: z_up z_down x_up x_down y_up y_down, 120 s each, smooth tips between"},
    {"rate-test",
     "turntable, each axis up: -1/+1 rad/s (rot_<a>_cw / rot_<a>_ccw) reversing every 90 s, 180 s each way, "
     "60 s rests"},
    {"step-rates",
     "--up axis (default z) up: rates about Up (--rates, default 60 from -1 to +1 rad/s), 120 s each"},
    {"dynamic",
     "420 s of sinusoidal rates (3 axes) and linear accelerations (--motion-seed, --motion-amplitude)"},
    {"heading-steps", "z up: heading 0..360 deg in 10 deg steps, 120 s each"},
    {"static", "one z_up hold of --duration seconds (default 3600) for Allan analysis"},
    {"ferraris",
     "Ferraris session: six poses 30 s each, after each +axis pose a -360 deg turn about it (rot_<a>, 10 s)"},
};

std::string rate_label(char axis, double w) {
  if (w == 0.0) return std::string(1, axis) + "_up";
  return std::string("rot_") + axis + (w < 0 ? "_cw" : "_ccw");
}

Pose up_pose(char axis) { return axis == 'x' ? Pose::kXUp : axis == 'y' ? Pose::kYUp : Pose::kZUp; }

// One term's range: amplitude in [amp_lo, amp_hi], frequency in [f_lo, f_hi] Hz (the spread of
// the default motion's matching terms).
struct Band {
  double amp_lo, amp_hi, f_lo, f_hi;
};
const Band kRateBands[3] = {{0.6, 1.0, 0.03, 0.07}, {0.3, 0.5, 0.2, 0.45}, {0.1, 0.2, 1.1, 2.3}};  // rad/s
const Band kAccelBands[2] = {{0.8, 1.5, 0.11, 0.17}, {0.3, 0.5, 0.9, 3.1}};                        // m/s^2

void six_position(MotionEngine& e, double k) {
  for (Pose p : {Pose::kZUp, Pose::kZDown, Pose::kXUp, Pose::kXDown, Pose::kYUp, Pose::kYDown}) {
    e.move_to(p);
    e.hold(120.0 * k, pose_label(p));
  }
}

// Per axis (that axis up): rest, then the turntable reverses every 90 s in the pattern
// cw 45 s, ccw 90 s, cw 90 s, ccw 90 s, cw 45 s (-1 / +1 rad/s; 180 s on each side), rest.
// The scale factor is (mean ccw - mean cw) / 2K: the symmetric pattern cancels a linear bias
// drift exactly, and the frequent reversals cancel most of the slow flicker wander, which a
// single cw / ccw pair would turn into a scale-factor error of ~0.5 B / K.
// A rate hold at w for `seconds`, with the servo dither of the options when set.
void rate_hold(MotionEngine& e, double w, double seconds, const std::string& label, const ScenarioOptions& o,
               int body_axis = -1) {
  if (o.rate_dither > 0.0 && w != 0.0) {
    e.dithered_hold(w, seconds, label, o.rate_dither, o.rate_dither_hz, body_axis);
  } else if (body_axis >= 0) {
    e.spin_about_body(body_axis, w, w, seconds, label);
  } else {
    e.ramp_rate(w, w, seconds, label);
  }
}

void rate_test(MotionEngine& e, double k, const ScenarioOptions& o) {
  const double ramp = 5.0, rest = 60.0 * k, spin = 90.0 * k, rate = 1.0;
  const std::pair<Pose, char> vertical[] = {{Pose::kXUp, 'x'}, {Pose::kYUp, 'y'}, {Pose::kZUp, 'z'}};
  const std::pair<Pose, char> horizontal[] = {{Pose::kZUp, 'x'}, {Pose::kZUp, 'y'}, {Pose::kXUp, 'z'}};
  const double pattern[] = {-rate, rate, -rate, rate, -rate};
  const double length[] = {0.5, 1.0, 1.0, 1.0, 0.5};  // in units of `spin`
  for (const auto& [pose, axis] : o.horizontal_table ? horizontal : vertical) {
    const std::string up = pose_label(pose);
    const int body = o.horizontal_table ? axis - 'x' : -1;
    auto ramp_to = [&](double w0, double w1, double seconds) {
      if (body >= 0) {
        e.spin_about_body(body, w0, w1, seconds, "");
      } else {
        e.ramp_rate(w0, w1, seconds, "");
      }
    };
    e.move_to(pose);
    e.hold(rest, up);
    double w_prev = 0.0;
    for (int i = 0; i < 5; ++i) {
      const double w = pattern[i];
      ramp_to(w_prev, w, w_prev == 0.0 ? ramp : 2.0 * ramp);
      rate_hold(e, w, length[i] * spin, rate_label(axis, w), o, body);
      w_prev = w;
    }
    ramp_to(w_prev, 0.0, ramp);
    if (body >= 0) e.move_to(pose);  // the spins about a horizontal axis end at some roll
    e.hold(rest, up);
  }
}

// 5 s spin-up from rest to the first level, 2 s between levels, 5 s spin-down.
void step_rates(MotionEngine& e, double k, const std::vector<double>& levels, char axis,
                const ScenarioOptions& o) {
  const std::string up = std::string(1, axis) + "_up";
  e.hold(10.0 * k, up);
  double w_prev = 0.0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double w = levels[i];
    e.ramp_rate(w_prev, w, i == 0 ? 5.0 : 2.0, "");
    rate_hold(e, w, 120.0 * k, rate_label(axis, w), o);
    w_prev = w;
  }
  e.ramp_rate(w_prev, 0.0, 5.0, "");
  e.hold(10.0 * k, up);
}

void dynamic(MotionEngine& e, double k, const DynamicMotion& m) {
  e.hold(10.0 * k, "z_up");
  e.dynamic(m, 420.0 * k, "");
  e.hold(10.0 * k, "");
}

void check_options(const std::string& name, const ScenarioOptions& o) {
  const double k = o.duration_scale;
  if (!(k > 0.0) || !std::isfinite(k)) throw InputError("duration scale must be a positive number");
  if (!(o.duration_s >= 0.0) || !std::isfinite(o.duration_s))
    throw InputError("duration must be >= 0 seconds");
  if (o.up_axis != 'x' && o.up_axis != 'y' && o.up_axis != 'z') {
    throw InputError(std::string("up axis must be x, y or z, got '") + o.up_axis + "'");
  }
  if (name != "step-rates" && o.up_axis != 'z')
    throw InputError("the up axis (--up) applies to the step-rates scenario only");
  if (name != "step-rates" && !o.step_rates.empty())
    throw InputError("step rates (--rates) apply to the step-rates scenario only");
  for (double w : o.step_rates) {
    if (!std::isfinite(w) || std::abs(w) > 100.0)
      throw InputError("step rates must be finite and within +-100 rad/s, got " + format_number(w));
  }
  if (name != "dynamic" && (o.motion_seed != 0 || o.motion_amplitude != 1.0)) {
    throw InputError("--motion-seed and --motion-amplitude apply to the dynamic scenario only");
  }
  if (!(o.motion_amplitude > 0.0) || !(o.motion_amplitude <= 10.0)) {
    throw InputError("motion amplitude must be in (0, 10], got " + format_number(o.motion_amplitude));
  }
  if (!(o.rate_dither >= 0.0 && o.rate_dither <= 0.2))
    throw InputError("rate dither must be a fraction in [0, 0.2], got " + format_number(o.rate_dither));
  if (o.rate_dither > 0.0 && name != "rate-test" && name != "step-rates")
    throw InputError("--rate-dither applies to the rate-test and step-rates scenarios only");
  if (!(o.rate_dither_hz > 0.0) || !std::isfinite(o.rate_dither_hz))
    throw InputError("rate dither frequency must be > 0 Hz, got " + format_number(o.rate_dither_hz));
  if (!(o.tilt_rate_deg_s >= 0.0 && o.tilt_rate_deg_s <= 90.0))
    throw InputError("tilt rate must be in (0, 90] deg/s (0: the default tips), got " +
                     format_number(o.tilt_rate_deg_s));
  if (o.tilt_rate_deg_s > 0.0 && name != "six-position" && name != "rate-test")
    throw InputError("--tilt-rate applies to the six-position and rate-test scenarios only");
  if (o.horizontal_table && name != "rate-test")
    throw InputError("--horizontal-table applies to the rate-test scenario only");
  if (!(o.drop_fraction >= 0.0 && o.drop_fraction <= 0.5))
    throw InputError("drop fraction must be in [0, 0.5], got " + format_number(o.drop_fraction));
  for (const auto& [start, length] : o.drop_gaps) {
    if (!(start >= 0.0) || !(length > 0.0) || !std::isfinite(start) || !std::isfinite(length)) {
      throw InputError("a dropped gap needs start >= 0 s and length > 0 s, got " + format_number(start) +
                       ":" + format_number(length));
    }
  }
}

// Ferraris et al. 1995's session (calib/ferraris.hpp): each pose held 30 k s; right after the
// +axis pose, with that axis up, a full turn about Up by kFerrarisTurnRad (the calibration's default
// -360 deg) in 8 s, 1 s at rest before and after it, all 10 s labelled rot_<axis> (one section:
// the closed form integrates the gyro over it). Order z_up rot_z z_down x_up rot_x x_down y_up
// rot_y y_down: every label one contiguous run.
void ferraris(MotionEngine& e, double k) {
  const Pose poses[6] = {Pose::kZUp, Pose::kZDown, Pose::kXUp, Pose::kXDown, Pose::kYUp, Pose::kYDown};
  for (int i = 0; i < 6; ++i) {
    e.move_to(poses[i]);
    e.hold(30.0 * k, pose_label(poses[i]));
    if (i % 2 == 0) {
      const std::string label = std::string("rot_") + pose_label(poses[i])[0];
      e.hold(1.0, label);
      e.turn(kFerrarisTurnRad, 8.0, label);
      e.hold(1.0, label);
    }
  }
}

void heading_steps(MotionEngine& e, double k) {
  e.hold(120.0 * k, "z_up");
  for (int step = 1; step <= 36; ++step) {
    e.turn(10.0 * kDegToRad, 3.0);
    e.hold(120.0 * k, "z_up");
  }
}

}  // namespace

std::vector<std::string> scenario_names() {
  std::vector<std::string> names;
  for (const auto& s : kScenarios) names.emplace_back(s.name);
  return names;
}

std::string scenario_summary(const std::string& name) {
  for (const auto& s : kScenarios) {
    if (name == s.name) return s.summary;
  }
  return "";
}

std::vector<double> linspace(double from, double to, int count) {
  if (count < 1) throw InputError("a linspace needs count >= 1, got " + std::to_string(count));
  std::vector<double> v;
  if (count == 1) return {from};
  for (int i = 0; i < count - 1; ++i) v.push_back(from + (to - from) * i / (count - 1));
  v.push_back(to);
  return v;
}

std::vector<double> step_rate_levels() { return linspace(-1.0, 1.0, 60); }

std::vector<double> step_rate_levels(const ScenarioOptions& o) {
  return o.step_rates.empty() ? step_rate_levels() : o.step_rates;
}

DynamicMotion default_dynamic_motion() {
  DynamicMotion m;
  m.rate_b[0] = {{0.8, 0.05, 0.3}, {0.4, 0.31, 1.1}, {0.15, 1.7, 2.0}};
  m.rate_b[1] = {{0.6, 0.07, 0.9}, {0.5, 0.23, 2.5}, {0.1, 2.3, 0.4}};
  m.rate_b[2] = {{1.0, 0.03, 1.7}, {0.3, 0.41, 0.2}, {0.2, 1.1, 3.0}};
  m.accel_n[0] = {{1.5, 0.11, 0.5}, {0.5, 0.9, 1.3}};
  m.accel_n[1] = {{1.0, 0.13, 2.2}, {0.4, 1.3, 0.1}};
  m.accel_n[2] = {{0.8, 0.17, 1.0}, {0.3, 3.1, 2.7}};
  return m;
}

DynamicMotion dynamic_motion(std::uint64_t seed, double amplitude) {
  DynamicMotion m = default_dynamic_motion();
  if (seed != 0) {
    GaussianRng rng(seed, 0xD7A41CULL);  // one stream, drawn in a fixed order
    auto draw = [&](const Band& b) {
      const double amp = b.amp_lo + (b.amp_hi - b.amp_lo) * rng.uniform_open();
      const double f = b.f_lo + (b.f_hi - b.f_lo) * rng.uniform_open();
      return Sinusoid{amp, f, 2.0 * kPi * rng.uniform_open()};
    };
    for (int axis = 0; axis < 3; ++axis) {
      for (int i = 0; i < 3; ++i) m.rate_b[axis][i] = draw(kRateBands[i]);
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (int i = 0; i < 2; ++i) m.accel_n[axis][i] = draw(kAccelBands[i]);
    }
  }
  if (amplitude != 1.0) {
    for (int axis = 0; axis < 3; ++axis) {
      for (auto& s : m.rate_b[axis]) s.amp *= amplitude;
      for (auto& s : m.accel_n[axis]) s.amp *= amplitude;
    }
  }
  return m;
}

namespace {

// The scenario's motion into `e`'s sink or track (scenario_truth, scenario_stream).
// count != nullptr: count only (MotionEngine::set_count_only), the count into *count.
TruthTrack run_scenario(const ImuSpec& spec, const std::string& name, const ScenarioOptions& o,
                        const TruthSink* sink, std::size_t* count = nullptr) {
  std::string known;
  for (const auto& s : kScenarios) known += (known.empty() ? "" : ", ") + std::string(s.name);
  bool found = false;
  for (const auto& s : kScenarios) found = found || name == s.name;
  if (!found) throw InputError("unknown scenario '" + name + "' (expected one of: " + known + ")");
  check_options(name, o);
  const double k = o.duration_scale;

  const Pose start = name == "rate-test"    ? (o.horizontal_table ? Pose::kZUp : Pose::kXUp)
                     : name == "step-rates" ? up_pose(o.up_axis)
                                            : Pose::kZUp;
  MotionEngine e(spec.rate_hz, spec.gravity(), spec.earth_rate_enu(), spec.site.heading_deg * kDegToRad,
                 start);
  if (o.rate_dither > 0.0 && !(o.rate_dither_hz <= spec.rate_hz / 4.0)) {
    throw InputError("rate dither frequency must be <= rate_hz / 4 = " + format_number(spec.rate_hz / 4.0) +
                     " Hz, got " + format_number(o.rate_dither_hz));
  }
  e.set_tilt_rate(o.tilt_rate_deg_s * kDegToRad);
  if (sink != nullptr) e.set_sink(*sink);
  if (count != nullptr) e.set_count_only();
  if (name == "six-position") six_position(e, k);
  if (name == "rate-test") rate_test(e, k, o);
  if (name == "step-rates") step_rates(e, k, step_rate_levels(o), o.up_axis, o);
  if (name == "dynamic") dynamic(e, k, dynamic_motion(o.motion_seed, o.motion_amplitude));
  if (name == "heading-steps") heading_steps(e, k);
  if (name == "ferraris") ferraris(e, k);
  if (name == "static") e.hold((o.duration_s > 0 ? o.duration_s : 3600.0) * k, "z_up");
  if (count != nullptr) *count = e.samples();
  return std::move(e.track());
}

}  // namespace

TruthTrack scenario_truth(const ImuSpec& spec, const std::string& name, const ScenarioOptions& o) {
  return run_scenario(spec, name, o, nullptr);
}

void scenario_stream(const ImuSpec& spec, const std::string& name, const ScenarioOptions& o,
                     const TruthSink& sink) {
  run_scenario(spec, name, o, &sink);
}

std::size_t scenario_samples(const ImuSpec& spec, const std::string& name, const ScenarioOptions& o) {
  std::size_t n = 0;
  run_scenario(spec, name, o, nullptr, &n);
  return n;
}

TruthTrack scenario_truth(const ImuSpec& spec, const std::string& name, double duration_scale,
                          double duration_s) {
  ScenarioOptions o;
  o.duration_scale = duration_scale;
  o.duration_s = duration_s;
  return scenario_truth(spec, name, o);
}

}  // namespace imucal::host::sim
