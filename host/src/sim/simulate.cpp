#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"
#include "sim/sensor_chain.hpp"

namespace imucal::host::sim {
namespace {

constexpr const char* kCounterColumn = "counter";

std::string levels_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + format_number(x);
  return s;
}

void add_metadata(Recording& rec, const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                  const ScenarioOptions& opt) {
  auto& m = rec.metadata;
  const double fs = spec.rate_hz;
  m["generator"] = "imucal simulate";
  m["scenario"] = scenario;
  m["seed"] = std::to_string(seed);
  m["duration_scale"] = format_number(opt.duration_scale);
  m["noise"] = opt.noise ? "on" : "off";
  m["sensor_id"] = spec.sensor_id;
  m["rate_hz"] = format_number(fs);
  m["latitude_deg"] = format_number(spec.site.latitude_deg);
  m["heading_deg"] = format_number(spec.site.heading_deg);
  m["gravity_m_s2"] = format_number(spec.gravity());
  m["earth_rate_rad_s"] = format_number(kEarthRateRadPerS);
  m["temperature_c"] = format_number(spec.temperature.start_c);
  m["temperature_profile"] = spec.temperature.describe();
  m["units"] = "t:s gyro:rad/s accel:m/s2 temp:degC true_heading:rad";
  m["gyro_units"] = unit_name(GyroUnit::kRadPerS);
  m["accel_units"] = unit_name(AccelUnit::kMPerS2);
  m["heading_convention"] =
      "yaw right-handed about Up (ccw from above), unwrapped; 0 = body x East when z up";
  // Noise terms, continuous and per-sample side by side (DESIGN note 15).
  m["gyro_arw_rad_s_per_sqrt_hz"] = format_number(spec.gyro.white_density);
  m["gyro_white_sigma_rad_s"] = format_number(spec.gyro.white_density * std::sqrt(fs));
  m["gyro_bias_instability_rad_s"] = format_number(spec.gyro.bias_instability);
  m["gyro_rrw_rad_s2_per_sqrt_hz"] = format_number(spec.gyro.rate_random_walk);
  m["gyro_lsb_rad_s"] = format_number(spec.gyro.lsb());
  m["accel_vrw_m_s2_per_sqrt_hz"] = format_number(spec.accel.white_density);
  m["accel_white_sigma_m_s2"] = format_number(spec.accel.white_density * std::sqrt(fs));
  m["accel_bias_instability_m_s2"] = format_number(spec.accel.bias_instability);
  m["accel_rrw_m_s3_per_sqrt_hz"] = format_number(spec.accel.rate_random_walk);
  m["accel_lsb_m_s2"] = format_number(spec.accel.lsb());
  // The scenario's own options (the others are refused by scenario_truth).
  if (scenario == "step-rates") {
    m["step_rates_rad_s"] = levels_text(step_rate_levels(opt));
    m["up_axis"] = std::string(1, opt.up_axis);
  }
  if (scenario == "dynamic") {
    m["motion_seed"] = std::to_string(opt.motion_seed);
    m["motion_amplitude"] = format_number(opt.motion_amplitude);
  }
  if (scenario == "static") m["duration_s"] = format_number(opt.duration_s > 0 ? opt.duration_s : 3600.0);
  // The bench and recording options, only when set (so a default run keeps its bytes).
  if (opt.rate_dither > 0.0) {
    m["rate_dither"] = format_number(opt.rate_dither);
    m["rate_dither_hz"] = format_number(opt.rate_dither_hz);
  }
  if (opt.tilt_rate_deg_s > 0.0) m["tilt_rate_deg_s"] = format_number(opt.tilt_rate_deg_s);
  if (opt.horizontal_table) m["table_axis"] = "horizontal";
  if (!opt.write_time) m["time_column"] = "none (t = counter / rate_hz)";
  if (opt.drop_fraction > 0.0) m["drop_fraction"] = format_number(opt.drop_fraction);
  if (!opt.drop_gaps.empty()) {
    std::string g;
    for (const auto& [start, length] : opt.drop_gaps)
      g += (g.empty() ? "" : ",") + format_number(start) + ":" + format_number(length);
    m["drop_gaps_s"] = g;
  }
  if (opt.sensor_filter_hz > 0.0) {
    m["sensor_filter_hz"] = format_number(opt.sensor_filter_hz);
    m["sensor_filter"] = "2nd-order Butterworth low-pass on signal + noise before quantisation";
  }
  if (opt.writes_counter()) m["counter"] = "nominal sample index, +1 per 1 / rate_hz; gaps = dropped samples";
  m["imu_spec"] = imu_spec_to_json(spec).dump();
  m["truth_calibration"] = calibration_to_json(spec.truth()).dump();
}

// The counter column, the dropped samples and the missing t column (ScenarioOptions): the
// recording as a logger with those defects would have written it; the truth columns stay aligned
// with the samples that are kept.
void apply_recording_defects(Recording& rec, const ScenarioOptions& opt, std::uint64_t seed_of_noise) {
  const std::size_t n = rec.rows();
  const std::vector<double>& t = rec.col(kTimeColumn);
  std::vector<bool> keep(n, true);
  SampleDrops drops(opt, seed_of_noise);
  for (std::size_t k = 0; k < n; ++k) keep[k] = drops.keep(t[k]);
  std::vector<std::string> counter;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) counter.push_back(std::to_string(k));
  if (counter.empty()) throw InputError("simulate: the drop options removed every sample");
  for (auto& [name, col] : rec.numeric) {
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (keep[k]) col[j++] = col[k];
    col.resize(j);
  }
  for (auto& [name, col] : rec.text) {
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (keep[k]) col[j++] = col[k];
    col.resize(j);
  }
  rec.text[kCounterColumn] = std::move(counter);
  auto& order = rec.column_order;
  order.insert(order.begin(), kCounterColumn);
  if (!opt.write_time) {
    rec.numeric.erase(kTimeColumn);
    order.erase(std::find(order.begin(), order.end(), std::string(kTimeColumn)));
  }
}

// t gx gy gz ax ay az temp label true_gx .. true_az true_heading
std::vector<std::string> simulated_columns() {
  std::vector<std::string> order = time_and_sensor_columns();
  for (const char* c : {kTempColumn, kLabelColumn}) order.emplace_back(c);
  order.insert(order.end(), kTruthColumns.begin(), kTruthColumns.end());
  order.emplace_back(kTrueHeadingColumn);
  return order;
}

}  // namespace

Recording simulation_header(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                            const ScenarioOptions& opt) {
  Recording rec;
  rec.source = "simulate:" + scenario;
  rec.column_order = simulated_columns();
  add_metadata(rec, spec, scenario, seed, opt);
  if (opt.writes_counter()) {
    auto& order = rec.column_order;
    order.insert(order.begin(), kCounterColumn);
    if (!opt.write_time) order.erase(std::find(order.begin(), order.end(), std::string(kTimeColumn)));
  }
  return rec;
}

Recording simulate(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                   const ScenarioOptions& opt) {
  TruthTrack tr = scenario_truth(spec, scenario, opt);
  const std::size_t n = tr.size();
  SensorChain chain(spec, scenario, seed, opt);
  std::vector<double> t(n), out[6], temp(n);
  for (auto& c : out) c.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double w[3] = {tr.wx[k], tr.wy[k], tr.wz[k]};
    const double f[3] = {tr.fx[k], tr.fy[k], tr.fz[k]};
    double y[6];
    chain.next(w, f, t[k], temp[k], y);
    for (int i = 0; i < 6; ++i) out[i][k] = y[i];
  }

  Recording rec;
  rec.source = "simulate:" + scenario;
  rec.column_order = simulated_columns();
  rec.numeric[kTimeColumn] = std::move(t);
  for (int i = 0; i < 6; ++i) rec.numeric[kSensorColumns[i]] = std::move(out[i]);
  rec.numeric[kTempColumn] = std::move(temp);
  rec.text[kLabelColumn] = std::move(tr.label);
  std::vector<double>* truth[6] = {&tr.wx, &tr.wy, &tr.wz, &tr.fx, &tr.fy, &tr.fz};
  for (int i = 0; i < 6; ++i) rec.numeric[kTruthColumns[i]] = std::move(*truth[i]);
  rec.numeric[kTrueHeadingColumn] = std::move(tr.heading);
  add_metadata(rec, spec, scenario, seed, opt);
  if (opt.writes_counter()) apply_recording_defects(rec, opt, noise_seed(seed, scenario));
  return rec;
}

}  // namespace imucal::host::sim
