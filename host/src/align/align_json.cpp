#include "align/align_json.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace imucal::host::align {
namespace {

nlohmann::json matrix(const Eigen::Matrix3d& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) j.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return j;
}

}  // namespace

std::string align_json(const AlignResult& r, const std::string& imu_path, const std::string& reference_path,
                       const std::string& reference_kind, const std::string& frame) {
  const ClockFit& f = r.fit;
  nlohmann::json j;
  j["format"] = "imucal.align";
  j["version"] = 1;
  j["convention"] =
      "t_ref = (1 + skew) * t_imu + offset; t_imu, t_ref in s on each file's own clock, skew = skew_ppm * "
      "1e-6";
  j["imu"] = imu_path;
  j["reference"] = reference_path;
  j["reference_kind"] = reference_kind;
  j["offset_s"] = static_cast<double>(r.offset_s);
  j["offset_sigma_s"] = r.offset_sigma_s;
  j["skew_ppm"] = r.skew_ppm;
  j["skew_sigma_ppm"] = r.skew_sigma_ppm;
  j["t_mid_s"] = static_cast<double>(r.t_mid_s);
  j["offset_at_mid_s"] = static_cast<double>(r.offset_mid_s);
  j["offset_at_mid_sigma_s"] = r.offset_mid_sigma_s;
  j["sigma_covers"] =
      "1-sigma of the least-squares fit from the residual scatter, inflated for the residual's lag-1 "
      "autocorrelation (AR(1)); not model errors (a clock that is not linear, frames not rigidly connected)";
  j["sigma_inflation"] = f.inflation;
  j["residual_rms_rad_s"] = f.residual_rms;
  j["signal_rms_rad_s"] = f.signal_rms;
  j["samples_used"] = f.used;
  j["samples_masked"] = r.rows_masked;
  j["samples_uncovered"] = r.rows_uncovered;
  nlohmann::json m = nlohmann::json::array();
  for (const Stretch& s : f.masked) {
    m.push_back({{"t_start_s", static_cast<double>(r.t_mid_s - f.t_mid + s.t_start)},
                 {"t_end_s", static_cast<double>(r.t_mid_s - f.t_mid + s.t_end)},
                 {"from_start_s", s.t_start},
                 {"to_start_s", s.t_end},
                 {"samples", s.samples},
                 {"residual_rms_rad_s", s.rms}});
  }
  j["masked"] = m;
  j["mask_rounds"] = f.rounds;
  j["frame"] = frame;
  j["rotation"] = matrix(r.rotation);
  j["best_rotation_deg"] = r.rotation_deg;
  j["coarse"] = {{"offset_s", r.coarse_offset_s},
                 {"grid_s", r.coarse.coarse_step},
                 {"fine_grid_s", r.coarse.fine_step},
                 {"pearson", r.coarse.pearson},
                 {"second_peak_ratio", r.coarse.ambiguity},
                 {"skew_start_ppm", r.skew_start_ppm},
                 {"skew_chunks", r.skew_chunks}};
  j["imu_period_s"] = r.imu_period_s;
  j["reference_period_s"] = r.reference_period_s;
  j["reference_motion_rad_s"] = r.motion_rad_s;
  return j.dump(2) + "\n";
}

std::string align_summary(const AlignResult& r, const std::string& frame) {
  const ClockFit& f = r.fit;
  char b[2048];
  std::string s;
  std::snprintf(b, sizeof b,
                "coarse: offset %.6f s (grid %.3g ms, Pearson %.5f, second peak %.0f %% of the first)\n",
                r.coarse_offset_s, r.coarse.coarse_step * 1e3, r.coarse.pearson, 100.0 * r.coarse.ambiguity);
  s += b;
  std::snprintf(b, sizeof b,
                "offset %.9Lf s +- %.3g s, skew %.4f ppm +- %.3g ppm  (t_ref = (1 + skew) t_imu + offset)\n"
                "at t_imu = %.6Lf s (mid): t_ref - t_imu = %.9Lf s +- %.3g us\n",
                r.offset_s, r.offset_sigma_s, r.skew_ppm, r.skew_sigma_ppm, r.t_mid_s, r.offset_mid_s,
                r.offset_mid_sigma_s * 1e6);
  s += b;
  std::snprintf(b, sizeof b,
                "residual %.4g rad/s RMS (signal %.4g rad/s) over %zu samples; %zu masked, %zu not covered; "
                "%d mask rounds\n",
                f.residual_rms, f.signal_rms, f.used, r.rows_masked, r.rows_uncovered, f.rounds);
  s += b;
  for (const Stretch& m : f.masked) {
    std::snprintf(b, sizeof b,
                  "masked: %.3f .. %.3f s from the IMU's start (%zu samples, residual %.3g rad/s RMS)\n",
                  m.t_start, m.t_end, m.samples, m.rms);
    s += b;
  }
  std::snprintf(b, sizeof b, "frame %s: best rotation reference -> IMU %.2f deg%s\n", frame.c_str(),
                r.rotation_deg, frame == "fit" ? " (applied)" : " (not applied)");
  s += b;
  return s;
}

}  // namespace imucal::host::align
