#include "calib/ferraris.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "calib/ferraris_closed_form.hpp"
#include "calib/ferraris_earth_rate.hpp"
#include "calib/ferraris_sigma.hpp"
#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/readers/time_base.hpp"
#include "io/units.hpp"

namespace imucal::host::calib {
namespace {

using nlohmann::json;

const char* kStatic[6] = {"x_p", "x_a", "y_p", "y_a", "z_p", "z_a"};
const char* kRot[3] = {"x_rot", "y_rot", "z_rot"};

std::string peer_name(const std::string& l) {
  static const std::map<std::string, std::string> ours = {
      {"x_up", "x_p"},        {"x_down", "x_a"},      {"y_up", "y_p"},       {"y_down", "y_a"},
      {"z_up", "z_p"},        {"z_down", "z_a"},      {"rot_x", "x_rot"},    {"rot_y", "y_rot"},
      {"rot_z", "z_rot"},     {"rot_x_cw", "x_rot"},  {"rot_y_cw", "y_rot"}, {"rot_z_cw", "z_rot"},
      {"rot_x_ccw", "x_rot"}, {"rot_y_ccw", "y_rot"}, {"rot_z_ccw", "z_rot"}};
  auto it = ours.find(l);
  return it == ours.end() ? l : it->second;
}

std::string advice(const std::string& name) {
  static const std::map<std::string, std::string> a = {
      {"x_p", "add a pose with +X up"},     {"x_a", "add a pose with -X up"},
      {"y_p", "add a pose with +Y up"},     {"y_a", "add a pose with -Y up"},
      {"z_p", "add a pose with +Z up"},     {"z_a", "add a pose with -Z up"},
      {"x_rot", "add a full turn about X"}, {"y_rot", "add a full turn about Y"},
      {"z_rot", "add a full turn about Z"}};
  return a.at(name);
}

// A rotation section's samples weighted by the time each stands for (trapezoid: half the step to
// either neighbour, half a nominal period T outward at the ends), so that a gap in t (dropped
// samples) is bridged by the samples either side instead of shortening the turn. missing = 0 (every
// step at most 1.5 T): equal weights, the plain mean and D = n T are used instead.
struct TurnWeights {
  std::vector<double> weight;
  double duration = 0.0;    // s, the weights' sum: t_last - t_first + T
  std::size_t missing = 0;  // samples the steps above 1.5 T would hold, round(step / T) - 1 summed
  std::size_t gaps = 0;
  double longest_s = 0.0;
};

TurnWeights turn_weights(const std::vector<double>& t, std::size_t b, std::size_t e, double period) {
  TurnWeights w;
  for (std::size_t k = b + 1; k < e; ++k) {
    const double step = t[k] - t[k - 1];
    if (step > 1.5 * period) {
      w.missing += static_cast<std::size_t>(std::llround(step / period)) - 1;
      ++w.gaps;
      w.longest_s = std::max(w.longest_s, step);
    }
  }
  if (w.missing == 0) return w;
  w.weight.resize(e - b);
  for (std::size_t k = b; k < e; ++k) {
    const double before = k == b ? period : t[k] - t[k - 1];
    const double after = k + 1 == e ? period : t[k + 1] - t[k];
    w.weight[k - b] = (before + after) / 2.0;
    w.duration += w.weight[k - b];
  }
  return w;
}

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// In SI every scale is within a few % of 1: a diagonal outside [0.8, 1.25] is a unit mistake
// (g-scaled accel ~0.102, deg/s gyro ~57.3, a counts sensitivity of another range: 2x) or wrong
// labels / --gravity / --rotation-deg (-720 for one turn: 0.5) (ferraris.hpp).
void check_si_scale(const Recording& rec, const FerrarisParams& p) {
  const auto diag = [](const Eigen::Matrix3d& m) {
    return short_number(m(0, 0)) + " " + short_number(m(1, 1)) + " " + short_number(m(2, 2));
  };
  const auto implausible = [](const Eigen::Matrix3d& m, double& typical) {
    bool bad = false;
    typical = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = std::abs(m(i, i));
      bad = bad || !(d >= kFerrarisScaleLow && d <= kFerrarisScaleHigh);
      typical += d / 3.0;
    }
    return bad;
  };
  double typical = 0.0;
  if (rec.metadata_or("accel_units", "m/s2") == "m/s2" && implausible(p.accel_matrix, typical)) {
    const bool in_g = std::abs(typical * kStandardGravity - 1.0) < 0.2;
    throw InputError(
        rec.source + ": ferraris: the accel matrix diagonal is " + diag(p.accel_matrix) +
        " where an accel in m/s2 gives ~1 (a real sensor's scale is within a few %; 0.8-1.25 accepted): " +
        (in_g ? "the file's accel reads g, not m/s2: give --accel-units g"
         : rec.metadata.count("accel_counts_per_g")
             ? "check --accel-counts-per-g (the sensitivity of the range the sensor was set to), the "
               "static sections' labels and --gravity"
             : "check the accel units (--accel-units), the static sections' labels and --gravity"));
  }
  if (rec.metadata_or("gyro_units", "rad/s") == "rad/s" && implausible(p.gyro_matrix, typical)) {
    const bool in_deg = std::abs(typical * M_PI / 180.0 - 1.0) < 0.2;
    throw InputError(
        rec.source + ": ferraris: the gyro matrix diagonal is " + diag(p.gyro_matrix) +
        " where a gyro in rad/s gives ~1 (a real sensor's scale is within a few %; 0.8-1.25 accepted): " +
        (in_deg ? "the file's gyro reads deg/s, not rad/s (180 / pi = 57.3): give --gyro-units deg/s"
         : rec.metadata.count("gyro_counts_per_deg_s")
             ? "check --gyro-counts-per-deg-s (the sensitivity of the range the sensor was set to), "
               "the rotation sections and --rotation-deg (the angle each turns, deg)"
             : "check the gyro units (--gyro-units), the rotation sections and --rotation-deg "
               "(the angle each turns, deg)"));
  }
}

}  // namespace

Sections sections_from_labels(const Recording& rec) {
  auto it = rec.text.find("label");
  if (it == rec.text.end())
    throw InputError(rec.source + ": no section labels (a part/label column, or --sections FILE)");
  const auto& l = it->second;
  Sections s;
  std::size_t i = 0;
  while (i < l.size()) {
    std::size_t j = i;
    while (j < l.size() && l[j] == l[i]) ++j;
    const std::string name = peer_name(l[i]);
    if (!l[i].empty()) {
      if (s.count(name)) {
        throw InputError(where(rec.source, rec.line_of(i)) + "section '" + l[i] +
                         "' appears twice (rows must be contiguous)");
      }
      s[name] = {i, j};
    }
    i = j;
  }
  return s;
}

Sections read_section_list(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object())
    throw InputError(path + ": expected an object {\"x_p\": {\"start\": N, \"end\": N}, ...}");
  Sections s;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& v = it.value();
    if (!v.is_object() || !v.contains("start") || !v.contains("end") || !v["start"].is_number_integer() ||
        !v["end"].is_number_integer()) {
      throw InputError(path + ": section '" + it.key() +
                       "': expected {\"start\": integer, \"end\": integer}");
    }
    const long long b = v["start"].get<long long>(), e = v["end"].get<long long>();
    if (b < 0 || e <= b) throw InputError(path + ": section '" + it.key() + "': need 0 <= start < end");
    s[peer_name(it.key())] = {std::size_t(b), std::size_t(e)};
  }
  return s;
}

Calibration calibrate_ferraris(const Recording& rec, const Sections& sec, const FerrarisOptions& opt) {
  rec.require(time_and_sensor_columns());
  const std::size_t n = rec.rows();
  std::string missing;
  for (const char* name : kStatic)
    if (!sec.count(name))
      missing += (missing.empty() ? "" : "; ") + std::string("no ") + name + " section: " + advice(name);
  for (const char* name : kRot)
    if (!sec.count(name))
      missing += (missing.empty() ? "" : "; ") + std::string("no ") + name + " section: " + advice(name);
  if (!missing.empty()) throw InputError(rec.source + ": ferraris: " + missing);
  for (const auto& [name, r] : sec) {
    if (r.second - r.first < 2) {
      throw InputError(rec.source + ": section '" + name + "' has " + std::to_string(r.second - r.first) +
                       " sample: a section needs at least 2 (its noise is estimated from them); give it the "
                       "rows of the whole pose or turn");
    }
    if (r.second > n) {
      throw InputError(rec.source + ": section '" + name + "' ends at row " + std::to_string(r.second) +
                       " but the file has " + std::to_string(n) + " data rows");
    }
  }
  if (!(opt.gravity > 0)) throw InputError(rec.source + ": gravity must be positive");
  if (opt.rotation_rad == 0.0) throw InputError(rec.source + ": the rotation angle must not be zero");
  double rate = opt.rate_hz;
  if (!(rate > 0)) {
    auto it = rec.metadata.find("rate_hz");
    if (it != rec.metadata.end()) rate = std::stod(it->second);
    const auto& t = rec.col("t");
    if (!(rate > 0) && n > 2) rate = 1.0 / readers::median_step(t);  // dropped samples do not slow it
  }
  if (!(rate > 0)) throw InputError(rec.source + ": ferraris needs the sample rate (--rate HZ)");

  const std::vector<double>* g[3] = {&rec.col("gx"), &rec.col("gy"), &rec.col("gz")};
  const std::vector<double>* a[3] = {&rec.col("ax"), &rec.col("ay"), &rec.col("az")};
  const std::array<const std::vector<double>*, 6> channels = {a[0], a[1], a[2], g[0], g[1], g[2]};
  const std::vector<double>& t = rec.col("t");
  FerrarisSections fs;
  std::array<std::pair<std::size_t, std::size_t>, 6> static_rows;
  std::string gap_note;
  for (int j = 0; j < kFerrarisSections; ++j) {
    const auto [b, e] = sec.at(j < 6 ? kStatic[j] : kRot[j - 6]);
    const TurnWeights tw = j < 6 ? TurnWeights{} : turn_weights(t, b, e, 1.0 / rate);
    for (int c = 0; c < 6; ++c) {
      const std::vector<double>& x = *channels[static_cast<std::size_t>(c)];
      double sum = 0.0;
      if (tw.missing == 0) {
        for (std::size_t k = b; k < e; ++k) sum += x[k];
        fs.mean(c, j) = sum / double(e - b);
      } else {  // bridged gaps: each sample weighted by the time it stands for
        for (std::size_t k = b; k < e; ++k) sum += tw.weight[k - b] * x[k];
        fs.mean(c, j) = sum / tw.duration;
      }
    }
    fs.samples[static_cast<std::size_t>(j)] = double(e - b);
    fs.t_start[static_cast<std::size_t>(j)] = t[b] - t.front();
    fs.t_end[static_cast<std::size_t>(j)] = t[e - 1] - t.front() + 1.0 / rate;  // n samples span n / rate
    if (tw.missing > 0 && tw.longest_s > kFerrarisLongestGap * tw.duration) {
      throw InputError(rec.source + ": ferraris: " + kRot[j - 6] + " has a gap of " +
                       short_number(tw.longest_s) + " s in t in a turn of " + short_number(tw.duration) +
                       " s: more than 5 % of it, too much of the turn to bridge (the rate across a gap is "
                       "interpolated): re-record the turn");
    }
    if (tw.missing > 0) {
      fs.duration[static_cast<std::size_t>(j)] = tw.duration;
      gap_note += std::string(gap_note.empty() ? "" : "; ") + kRot[j - 6] + ": " +
                  std::to_string(tw.missing) + " samples missing over " + std::to_string(tw.gaps) +
                  " gaps, the longest " + short_number(tw.longest_s) + " s";
    }
    if (j < 6) static_rows[static_cast<std::size_t>(j)] = {b, e};
  }
  bool singular = false;
  FerrarisParams p = ferraris_closed_form(fs, rate, opt.gravity, opt.rotation_rad, &singular);
  if (singular) throw InputError(rec.source + ": ferraris: accel matrix singular");
  const std::string gyro_units = rec.metadata_or("gyro_units", "rad/s");
  if (opt.latitude_deg) {
    if (gyro_units != "rad/s") {
      throw InputError(
          rec.source +
          ": ferraris with a latitude needs the gyro in rad/s to remove the Earth's "
          "rate (it is held in " +
          gyro_units +
          "): give --gyro-counts-per-deg-s, or drop --latitude (and the recording's latitude_deg)");
    }
    p = ferraris_without_earth_rate(fs, rate, opt.gravity, opt.rotation_rad, *opt.latitude_deg, rec.source);
  }
  check_si_scale(rec, p);
  Calibration cal;
  cal.accel.matrix = p.accel_matrix;
  cal.accel.bias = p.accel_bias;
  cal.gyro.bias = p.gyro_bias;
  cal.g_sensitivity = p.g_sensitivity;
  cal.has_g_sensitivity = true;
  cal.gyro.matrix = p.gyro_matrix;
  const Eigen::Matrix3d ainv = cal.accel.matrix.inverse();
  Eigen::Matrix3d up, ua;
  std::size_t static_n = 0;
  for (int ax = 0; ax < 3; ++ax) {
    up.col(ax) = fs.mean.block<3, 1>(0, 2 * ax);
    ua.col(ax) = fs.mean.block<3, 1>(0, 2 * ax + 1);
    static_n += std::size_t(fs.samples[std::size_t(2 * ax)] + fs.samples[std::size_t(2 * ax + 1)]);
  }
  cal.accel.units = rec.metadata_or("accel_units", "m/s2");
  cal.gyro.units = rec.metadata_or("gyro_units", "rad/s");
  cal.sensor_id = rec.metadata_or("sensor_id", "unknown");
  cal.rate_hz = rate;
  FerrarisNoise noise = ferraris_noise(channels, static_rows);
  bool floors_given = false;
  for (int i = 0; i < 3; ++i) {
    FerrarisChannelNoise &na = noise[std::size_t(i)], &ng = noise[std::size_t(3 + i)];
    na.random_walk = opt.accel_random_walk;
    ng.random_walk = opt.gyro_random_walk;
    if (opt.accel_flicker_floor(i) > 0.0) {
      na.flicker_c = opt.accel_flicker_floor(i);
      na.flicker_c_sigma = opt.accel_flicker_floor_sigma(i);
      floors_given = true;
    }
    if (opt.gyro_flicker_floor(i) > 0.0) {
      ng.flicker_c = opt.gyro_flicker_floor(i);
      ng.flicker_c_sigma = opt.gyro_flicker_floor_sigma(i);
      floors_given = true;
    }
  }
  const FerrarisSigma sg = ferraris_sigma(fs, noise, rate, opt.gravity, opt.rotation_rad);
  if (!sg.sigma.allFinite() || !sg.sigma_white.allFinite()) {
    throw InputError(rec.source +
                     ": ferraris: the 1-sigma came out non-finite (the section times in column t "
                     "are not increasing?); check the sections");
  }

  // Quality: the closed form fits exactly, so report what it rests on and the static residuals.
  json q;
  q["method"] = "ferraris";
  q["reference"] = "Ferraris et al. 1995; formulas as mad-lab-fau/imucal FerrarisCalibration";
  q["gravity_m_s2"] = opt.gravity;
  q["rotation_deg"] = opt.rotation_rad * 180.0 / M_PI;
  q["rate_hz"] = rate;
  if (opt.latitude_deg) {
    q["latitude_deg"] = *opt.latitude_deg;
    q["earth_rate"] =
        "the vertical part Omega sin(lat) removed from the static gyro means and added to each turn "
        "(calib/ferraris_earth_rate.hpp); the horizontal part Omega cos(lat) (heading unknown) is left in "
        "b_g and G's off-diagonal entries, and through b_g in M_g (b_g's error over each turn's length)";
  } else {
    q["latitude_deg"] = nullptr;
    q["earth_rate"] = "ignored (no latitude), as the peer does: b_g and G carry it, up to Omega / g in G";
  }
  json secs = json::object();
  for (const auto& [name, r] : sec) secs[name] = {{"start", r.first}, {"end", r.second}};
  q["sections"] = secs;
  Eigen::Vector3d gres;
  for (int ax = 0; ax < 3; ++ax) {
    const double np = (ainv * (up.col(ax) - cal.accel.bias)).norm(),
                 na = (ainv * (ua.col(ax) - cal.accel.bias)).norm();
    gres(ax) =
        std::sqrt(0.5 * ((np - opt.gravity) * (np - opt.gravity) + (na - opt.gravity) * (na - opt.gravity)));
  }
  q["accel"] = {{"gravity_magnitude_residual_rms", {gres(0), gres(1), gres(2)}},
                {"residual_rms_units", "m/s2"},
                {"residual_over", "| |M^-1 (mean - b)| - g | of each axis's +-g pair"}};
  q["gyro"] = {{"g_sensitivity_units", cal.gyro.units + " per m/s2"},
               {"bias_from",
                std::to_string(static_n) + " static samples (" +
                    (opt.latitude_deg ? "the Earth's vertical rate removed" : "Earth's rate ignored") + ")"}};
  const auto v3 = [&](int at) { return Eigen::Vector3d(sg.sigma(at), sg.sigma(at + 1), sg.sigma(at + 2)); };
  const auto v3w = [&](int at) {
    return Eigen::Vector3d(sg.sigma_white(at), sg.sigma_white(at + 1), sg.sigma_white(at + 2));
  };
  const auto m3 = [](const Eigen::Matrix<double, kFerrarisParams, 1>& v, int at) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = v(at + 3 * r + c);
    return m;
  };
  const std::string walk_note =
      opt.gyro_random_walk > 0.0 || opt.accel_random_walk > 0.0
          ? " + the bias's rate random walk K given (--gyro-/--accel-rate-random-walk or --noise-from)"
          : "";
  const std::string floor_note =
      floors_given
          ? " (the flicker level c of the axes with a floor from --noise-from: (2 ln2 / pi) B^2 of a "
            "long static run, quality.noise)"
          : "";
  const std::string from =
      "white + flicker of the nine section means (calib/ferraris_sigma.hpp: the white level and the "
      "flicker excess from the six static sections, the flicker's 1/f covariance from where the sections "
      "lie)" +
      floor_note + walk_note +
      ", propagated through the closed form; noise only: the Earth's rate (quality.earth_rate) and a turn "
      "other than rotation_deg are not in it";
  q["accel"]["sigma"] = {{"bias", vector3_json(v3(9))},
                         {"bias_units", cal.accel.units},
                         {"matrix", matrix3_json(m3(sg.sigma, 0))},
                         {"matrix_units", cal.accel.units + " per m/s2"},
                         {"from", from}};
  q["accel"]["sigma_white"] = {{"bias", vector3_json(v3w(9))},
                               {"matrix", matrix3_json(m3(sg.sigma_white, 0))},
                               {"from", "white noise only (the same units)"}};
  q["gyro"]["sigma"] = {{"bias", vector3_json(v3(12))},
                        {"bias_units", cal.gyro.units},
                        {"g_sensitivity", matrix3_json(m3(sg.sigma, 15))},
                        {"g_sensitivity_units", cal.gyro.units + " per m/s2"},
                        {"matrix", matrix3_json(m3(sg.sigma, 24))},
                        {"matrix_units", cal.gyro.units + " per rad/s"},
                        {"from", from}};
  q["gyro"]["sigma_white"] = {{"bias", vector3_json(v3w(12))},
                              {"g_sensitivity", matrix3_json(m3(sg.sigma_white, 15))},
                              {"matrix", matrix3_json(m3(sg.sigma_white, 24))},
                              {"from", "white noise only (the same units)"}};
  json nj = json::object();
  const char* names[6] = {"ax", "ay", "az", "gx", "gy", "gz"};
  for (int c = 0; c < 6; ++c) {
    const FerrarisChannelNoise& ch = noise[std::size_t(c)];
    nj[names[c]] = {{"white_variance", ch.white},
                    {"flicker_c", ch.flicker_c},
                    {"flicker_c_sigma", ch.flicker_c_sigma},
                    {"random_walk", ch.random_walk}};
  }
  q["noise"] = nj;
  q["noise_units"] =
      "white_variance per sample, flicker_c (a static section mean's excess) and its 1-sigma: the "
      "channel's units^2; random_walk: units/sqrt(s)";
  q["notes"] = json::array({"peer mapping: M_a = K_a R_a, M_g = K_g R_g (per rad/s), G = K_ga"});
  if (!gap_note.empty()) {
    q["notes"].push_back(std::string(kFerrarisGapNote) + gap_note +
                         " (t steps above 1.5 sample periods: dropped samples): each turn integrated over "
                         "its t span, every sample weighted by the time it stands for (trapezoid), not n / "
                         "rate; a gap inside a fast part of the turn leaves an error the 1-sigma does not "
                         "cover: re-record it if the gaps are long");
  }
  cal.quality = q;
  return cal;
}

}  // namespace imucal::host::calib
