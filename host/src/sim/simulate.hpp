// `imucal simulate` in process: a scenario's truth track (scenarios.hpp) through the IMU's error
// model (imu_spec.hpp), per sample k, t_k = k / rate_hz, T_k = spec.temperature.at(t_k):
//   gyro  = clip(round_lsb(D_g(w, f, T_k) + n_g(k)))          n = white + flicker + random walk
//   accel = clip(round_lsb(D_a(f, T_k) + n_a(k)))             (noise.hpp), SI units
// D = deterministic_output() (deterministic_errors.hpp): M w + G f + b plus the temperature and
// quadratic terms; for a linear spec exactly imucal::sensor_forward. With `noise = false`:
// gyro = clip(D_g), accel = clip(D_a), no quantisation: an oracle for the deterministic model.
// Columns: t,gx,gy,gz,ax,ay,az,temp,label,true_gx,true_gy,true_gz,true_ax,true_ay,true_az,true_heading
// (s, rad/s, m/s^2, deg C, text, rad/s, m/s^2, rad); temp = T_k. Metadata "# key=value": scenario, seed,
// sensor_id, rate_hz, latitude_deg, heading_deg, gravity_m_s2, temperature_c (start),
// temperature_profile, noise terms, the scenario options, the spec and the truth calibration.
// ScenarioOptions::sensor_filter_hz > 0: every output axis, signal + noise, passes the sensor's
// 2nd-order low-pass (sensor_filter.hpp) before quantisation; metadata sensor_filter_hz.
// Same spec, scenario, seed and options -> the same bytes (gaussian_rng.hpp).
// Recording defects (ScenarioOptions::writes_counter()): an integer text column `counter` first
// (k of t_k = k / rate_hz, the nominal sample index), samples dropped per drop_fraction (each with
// that probability, its own seeded stream) and drop_gaps (t in [start, start + length)), every
// column of a dropped sample removed (the counter then jumps); write_time = false removes the t
// column. Metadata: rate_dither, rate_dither_hz, tilt_rate_deg_s, table_axis, time_column,
// drop_fraction, drop_gaps_s, counter, each only when its option is set.
#pragma once

#include <cstdint>
#include <string>

#include "io/recording.hpp"
#include "sim/deterministic_errors.hpp"
#include "sim/imu_spec.hpp"
#include "sim/scenarios.hpp"

namespace imucal::host::sim {

// The whole recording in memory (about 650 bytes a sample with the truth track; for long runs
// write it with simulate_csv_stream() instead, simulate_stream.hpp).
Recording simulate(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                   const ScenarioOptions& options = {});

// What simulate() returns without its rows: source, metadata and column_order (the counter first
// and no t column as the options ask), for a writer that streams the rows.
Recording simulation_header(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                            const ScenarioOptions& options = {});

}  // namespace imucal::host::sim
