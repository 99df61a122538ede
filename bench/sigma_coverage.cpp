// Monte Carlo coverage of every reported 1-sigma (issue #12, "Uncertainty that means what it says").
// Per seed s: the simulator (full noise model: white + flicker + rate random walk + quantisation,
// the preset's defaults) records the rig and the hand-held session, each method calibrates, and
// every estimated parameter's z = (estimate - truth) / sigma is collected. Per parameter group
// (method, sensor, bias / scale / misalignment) over seeds x axes it prints
//   % |z| <= 1,  % |z| <= 2,  median |z|
// For a Gaussian error with the right sigma: 68.3 %, 95.4 %, 0.674 (the band: 58-78 % and
// >= 90 %). A 1-sigma that is too small shows as a low % and a median far above 0.674.
//   six-position / rate-test / lsq   sim "six-position" (seed s) + "rate-test" (seed s + 1), the
//                                    site's latitude and gravity (as `imucal demo`); truth = spec.truth()
//   multi-position                   sim::simulate_multi_position (seed s, its defaults); the truth in
//                                    the fit's accel frame: M_a,true^-1 = Q U (QR), M_a ~ U^-1, M_g ~
//                                    M_g,true Q
//   noise terms (--allan H)          the IEEE 952 readings' 68.3 % intervals (noise/slope_readings.hpp)
//                                    on H-hour static records of the preset's noise, per axis
//                                    and the fit's terms against their 1-sigma (noise/term_sigma.hpp:
//                                    the sandwich over the correlated points)
//   ferraris                         sim "ferraris" (seed s; calib/ferraris_sigma.hpp's noise-only
//                                    sigma), against the truth and against the same session simulated
//                                    without noise ("about the noise-free answer": the method's own
//                                    error, the Earth's rate it ignores, taken out); its K the preset's
// Usage: sigma_coverage [SEEDS (60)] [PRESETS, comma separated (xsens-mti-g-710,mpu6050-class)]
//                       [--white]  (also print the white-noise-only sigmas, sigma_white)
//                       [--rig-only]  (six-position, rate-test, lsq and ferraris only)  [--mp-only]
//                       [--ferraris-only] [--ferraris-allan H]  (ferraris also with each axis' flicker
//                                        floor from the allan fit of an H-hour static record, as
//                                        calibrate --noise-from gives it)
//                       [--allan HOURS | --allan-only HOURS] (the noise terms' intervals too / only)
//                       [--init-s S]  (the multi-position session's initial static period, default 30 s)
//                       [--flicker-tau-max S]  (the flicker band's longest correlation time, default 100 s)
//                       [--flicker-tau-min S]  (its shortest, default 10^-2.5 s: flicker up to 50 Hz)
//                       [--band-model]  (lsq given where the flicker band ends:
//                                        --gyro-/--accel-flicker-tau-max, the preset's as the continuum's)
//                       [--band-end S]  (the same with S given instead: a wrong end)
//                       [--band-from-allan H]  (the same with the end a user gets from the allan fit
//                                        of an H-hour static record, the largest of the three axes,
//                                        none where an axis shows none: rows for end_upper_s, end_s,
//                                        and end_s with the fit's flicker floors, --noise-from's)
//                       diagnostics: [--by-axis] (a group per output axis)  [--by-flag] (rig rows split
//                                    by whether the axis' flicker excess c came out <= 0)  [--err-diag]
//                                    (errors' mean and sd beside the median sigma)  [--mp-diag] (per seed the
//                                    multi-position gyro bias error beside the noise's mean over the
//                                    initial period and over the motions, and the static poses'
//                                    scatter about the initial period's noise mean; the pooled flicker
//                                    level c against the simulator's floor, F_s, and the error about
//                                    the mean bias over the session after the rest, the prior's
//                                    reference)
//                                    [--mp-synth] (also the multi-position accel fit alone on the
//                                    detected poses' exact means plus white noise of variance N^2 rate /
//                                    n: the fit's own covariance, without the detector or correlated noise)
//                                    [--off white|flicker|walk|quantisation] (that noise term zeroed)
//                                    [--b-dump FILE] (per allan record: preset sensor axis B_true B_fit
//                                    sigma_fit sigma_band B_lo B_hi band_end unbanded_B end_upper)
// Each seed takes ~1 s per preset on one core.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "calib/calibrate.hpp"
#include "calib/ferraris.hpp"
#include "calib/multi_position.hpp"
#include "calib/multi_position_accel.hpp"
#include "io/errors.hpp"
#include "noise/edf.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "noise/slope_readings.hpp"
#include "noise/term_sigma.hpp"
#include "sim/imu_spec.hpp"
#include "sim/multi_position_scenario.hpp"
#include "sim/noise.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;

namespace {

struct Group {
  std::vector<double> z, err, sigma;
};

std::map<std::string, Group> g_groups;  // key "preset | method | sensor group"
std::vector<std::string> g_order;
bool g_by_axis = false;     // --by-axis: one group per output axis (diagnostics)
bool g_walk_model = true;   // --no-walk-model: calibrate without the rate random walk K
bool g_band_model = false;  // --band-model: lsq given where the preset's flicker band ends
double g_band_end = 0.0;    // --band-end S: give lsq S instead (s; sensitivity to a wrong end)
double g_band_from_allan_h =
    0.0;  // --band-from-allan H: lsq given the allan fit's upper end of an H-hour record
std::size_t g_band_from_allan_runs[2] = {0, 0}, g_band_from_allan_given[2] = {0, 0};  // gyro, accel
bool g_err_diag = false;          // --err-diag: per group the errors' mean and sd beside the median sigma
bool g_mp_diag = false;           // --mp-diag: per seed the multi-position gyro noise means (diagnostics)
bool g_mp_synth = false;          // --mp-synth: the accel fit alone on exact pose means + white noise
double g_init_s = 0.0;            // --init-s S: the multi-position initial static period, s (0: its default)
double g_ferraris_allan_h = 0.0;  // --ferraris-allan H: ferraris also with an H-hour allan fit's floors

bool g_by_flag = false;                        // --by-flag: rig rows split by no_flicker_axes
const std::array<bool, 3>* g_flags = nullptr;  // the output axes flagged for the rows being added

void add(std::string key, double err, double sigma, int axis) {
  if (!(sigma > 0.0)) return;  // not estimated
  if (g_by_axis) key += std::string(" ") + "xyz"[axis];
  if (g_by_flag && g_flags) key += (*g_flags)[std::size_t(axis)] ? " [c <= 0]" : " [c > 0]";
  if (!g_groups.count(key)) g_order.push_back(key);
  g_groups[key].z.push_back(err / sigma);
  g_groups[key].err.push_back(err);
  g_groups[key].sigma.push_back(sigma);
}

// Every estimated entry of one sensor: bias, diagonal (scale), off-diagonal (misalignment).
void collect(const std::string& prefix, const calib::SensorEstimate& est, const Eigen::Matrix3d& bias_sigma_m,
             const Eigen::Vector3d& bias_sigma, const Eigen::Matrix3d& m_true,
             const Eigen::Vector3d& b_true) {
  for (int i = 0; i < 3; ++i) {
    add(prefix + " bias", est.bias(i) - b_true(i), bias_sigma(i), i);
    for (int j = 0; j < 3; ++j) {
      add(prefix + (i == j ? " scale" : " misalignment"), est.matrix(i, j) - m_true(i, j), bias_sigma_m(i, j),
          i);
    }
  }
}

void collect(const std::string& prefix, const calib::SensorEstimate& est, const Eigen::Matrix3d& m_true,
             const Eigen::Vector3d& b_true) {
  collect(prefix, est, est.matrix_sigma, est.bias_sigma, m_true, b_true);
}

void qr_positive(const Eigen::Matrix3d& c, Eigen::Matrix3d& q, Eigen::Matrix3d& u) {
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(c);
  q = qr.householderQ();
  u = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i) {
    if (u(i, i) < 0) {
      u.row(i) *= -1;
      q.col(i) *= -1;
    }
  }
}

// One axis of a static record: the sensor's noise (white + flicker + random walk) at `rate` Hz,
// rounded to its LSB, into x (its length); stream selects the noise streams.
void static_axis(const sim::SensorSpec& ss, double rate, std::uint64_t seed, std::uint64_t stream,
                 std::vector<double>& x) {
  const double lsb = ss.lsb();
  sim::AxisNoise an(ss.noise(), rate, seed, stream);
  for (auto& v : x) {
    v = an.next();
    if (lsb > 0.0) v = lsb * std::round(v / lsb);
  }
}

void rig_methods(const std::string& preset, const sim::ImuSpec& spec, std::uint64_t seed, bool white) {
  std::vector<Recording> recs;
  recs.push_back(sim::simulate(spec, "six-position", seed));
  recs.push_back(sim::simulate(spec, "rate-test", seed + 1000));
  const Calibration truth = spec.truth();
  calib::CalibrateOptions co;
  co.latitude_deg = spec.site.latitude_deg;
  co.gravity_m_s2 = spec.gravity();
  if (g_walk_model) {  // the preset's K, as a long static run's Allan fit gives it (--rate-random-walk)
    co.gyro_rate_random_walk = Eigen::Vector3d::Constant(spec.gyro.rate_random_walk);
    co.accel_rate_random_walk = Eigen::Vector3d::Constant(spec.accel.rate_random_walk);
  }
  // --band-from-allan: as a user would, a long static record per sensor and `imucal allan`'s
  // band end (the largest of the three axes) to --gyro-/--accel-flicker-tau-max; none when an axis
  // shows no end. Three variants, each its own rows: the upper end (end_upper_s), the end (end_s),
  // and the end with each axis' flicker floor (2 ln2 / pi) B^2 and its 1-sigma from the fit's B
  // (noise/term_sigma.hpp), as calibrate --noise-from takes them.
  double allan_end[3][2] = {
      {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};  // [variant: upper, end, end + floor][sensor]
  Eigen::Vector3d floor[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                  floor_sigma[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (g_band_from_allan_h > 0.0) {
    for (int sensor = 0; sensor < 2; ++sensor) {
      const sim::SensorSpec& ss = sensor == 0 ? spec.gyro : spec.accel;
      const double rate = spec.rate_hz;
      std::vector<double> x(std::size_t(g_band_from_allan_h * 3600.0 * rate));
      double upper = 0.0, end = 0.0;
      for (int axis = 0; axis < 3 && upper >= 0.0; ++axis) {
        static_axis(ss, rate, seed, std::uint64_t(900 + 100 * sensor + 10 * axis), x);
        const noise::NoiseFit f = noise::fit_noise(noise::rate_to_phase(x, 1.0 / rate), 1.0 / rate);
        const bool taken = f.terms.flicker_band_end > 0.0 && std::isfinite(f.flicker_band_end_upper);
        upper = taken ? std::max(upper, f.flicker_band_end_upper) : -1.0;
        end = taken ? std::max(end, f.terms.flicker_band_end) : -1.0;
        const auto sg = taken ? noise::noise_term_sigmas(f) : std::nullopt;
        if (sg && f.terms.bias_instability > 0.0 && sg->bias_instability.sigma > 0.0) {  // as --noise-from
          const double k = noise::kBiasInstabilityFactor, b = f.terms.bias_instability;
          floor[sensor](axis) = k * b * b;
          floor_sigma[sensor](axis) = 2.0 * k * b * sg->bias_instability.sigma;
        }
      }
      ++g_band_from_allan_runs[sensor];
      if (upper > 0.0) ++g_band_from_allan_given[sensor];
      allan_end[0][sensor] = std::max(upper, 0.0);
      allan_end[1][sensor] = allan_end[2][sensor] = std::max(end, 0.0);
    }
  }
  if (g_band_model) {  // the band's end as the continuum's (noise/flicker_band_kernel.hpp)
    co.gyro_flicker_tau_max_s =
        g_band_end > 0.0 ? g_band_end : sim::FlickerNoise::continuum_band_end(spec.gyro.flicker);
    co.accel_flicker_tau_max_s =
        g_band_end > 0.0 ? g_band_end : sim::FlickerNoise::continuum_band_end(spec.accel.flicker);
  }
  for (int variant = 0; variant < (g_band_from_allan_h > 0.0 ? 3 : 1); ++variant) {
    if (g_band_from_allan_h > 0.0) {
      co.gyro_flicker_tau_max_s = allan_end[variant][0];
      co.accel_flicker_tau_max_s = allan_end[variant][1];
      const bool with_floor = variant == 2;
      co.gyro_flicker_floor = with_floor ? floor[0] : Eigen::Vector3d::Zero();
      co.gyro_flicker_floor_sigma = with_floor ? floor_sigma[0] : Eigen::Vector3d::Zero();
      co.accel_flicker_floor = with_floor ? floor[1] : Eigen::Vector3d::Zero();
      co.accel_flicker_floor_sigma = with_floor ? floor_sigma[1] : Eigen::Vector3d::Zero();
    }
    const std::string tag = g_band_from_allan_h > 0.0 ? (variant == 0   ? " (allan end_upper_s)"
                                                         : variant == 1 ? " (allan end_s)"
                                                                        : " (allan end_s + floor)")
                                                      : "";
    for (calib::Method m : {calib::Method::kSixPosition, calib::Method::kRateTest, calib::Method::kLsq}) {
      if (g_band_from_allan_h > 0.0 && m != calib::Method::kLsq) continue;  // the band is lsq's only
      co.method = m;
      const calib::CalibrationResult r = calib::calibrate_detailed(recs, co);
      const std::string p = preset + tag + " | " + calib::method_name(m);
      // --by-flag: the axes whose excess c came out <= 0 (at its bound, or none to bound it with)
      std::array<bool, 3> gf{}, af{};
      for (std::size_t i = 0; i < 3; ++i) {
        gf[i] = r.gyro_no_flicker[i] || r.correlated.gyro_at_bound[i];
        af[i] = r.accel_no_flicker[i] || r.correlated.accel_at_bound[i];
      }
      g_flags = &gf;
      collect(p + " | gyro", r.gyro, truth.gyro.matrix, truth.gyro.bias);
      g_flags = &af;
      collect(p + " | accel", r.accel, truth.accel.matrix, truth.accel.bias);
      g_flags = nullptr;
      if (white) {
        collect(p + " (white) | gyro", r.gyro, r.gyro.matrix_sigma_white, r.gyro.bias_sigma_white,
                truth.gyro.matrix, truth.gyro.bias);
        collect(p + " (white) | accel", r.accel, r.accel.matrix_sigma_white, r.accel.bias_sigma_white,
                truth.accel.matrix, truth.accel.bias);
      }
    }
  }
}

// One Ferraris result's rows: z against the truth and against the noise-free answer c0.
void ferraris_rows(const std::string& prefix, const Calibration& c, const Calibration& c0,
                   const sim::ImuSpec& spec, bool white) {
  const Calibration truth = spec.truth();
  const auto m3 = [](const nlohmann::json& j) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m(r, k) = j[r][k].get<double>();
    return m;
  };
  const auto v3 = [](const nlohmann::json& j) {
    return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  };
  for (const char* kind : {"sigma", "sigma_white"}) {
    if (std::string(kind) == "sigma_white" && !white) continue;
    const std::string tag = std::string(kind) == "sigma" ? "" : " (white)";
    const auto& gs = c.quality["gyro"][kind];
    const auto& as = c.quality["accel"][kind];
    for (int ref = 0; ref < 2; ++ref) {
      const Calibration& t = ref == 0 ? truth : c0;
      const std::string p = prefix + tag + (ref == 0 ? "" : " about the noise-free answer");
      for (int i = 0; i < 3; ++i) {
        add(p + " | gyro bias", c.gyro.bias(i) - t.gyro.bias(i), v3(gs["bias"])(i), i);
        add(p + " | accel bias", c.accel.bias(i) - t.accel.bias(i), v3(as["bias"])(i), i);
        for (int j = 0; j < 3; ++j) {
          const char* part = i == j ? " scale" : " misalignment";
          add(p + " | gyro" + part, c.gyro.matrix(i, j) - t.gyro.matrix(i, j), m3(gs["matrix"])(i, j), i);
          add(p + " | accel" + part, c.accel.matrix(i, j) - t.accel.matrix(i, j), m3(as["matrix"])(i, j), i);
          add(p + " | gyro g-sensitivity", c.g_sensitivity(i, j) - t.g_sensitivity(i, j),
              m3(gs["g_sensitivity"])(i, j), i);
        }
      }
    }
  }
}

// Each axis' flicker floor (2 ln2 / pi) B^2 and its 1-sigma from the allan fit of an H-hour static
// record (noise/term_sigma.hpp), as calibrate --noise-from gives ferraris them (0: B not fitted).
void allan_floors(const sim::ImuSpec& spec, std::uint64_t seed, double hours, Eigen::Vector3d floor[2],
                  Eigen::Vector3d floor_sigma[2]) {
  for (int sensor = 0; sensor < 2; ++sensor) {
    const sim::SensorSpec& ss = sensor == 0 ? spec.gyro : spec.accel;
    std::vector<double> x(std::size_t(hours * 3600.0 * spec.rate_hz));
    floor[sensor].setZero();
    floor_sigma[sensor].setZero();
    for (int axis = 0; axis < 3; ++axis) {
      static_axis(ss, spec.rate_hz, seed, std::uint64_t(900 + 100 * sensor + 10 * axis), x);
      const noise::NoiseFit f =
          noise::fit_noise(noise::rate_to_phase(x, 1.0 / spec.rate_hz), 1.0 / spec.rate_hz);
      const auto sg = noise::noise_term_sigmas(f);
      if (sg && f.terms.bias_instability > 0.0 && sg->bias_instability.sigma > 0.0) {
        const double k = noise::kBiasInstabilityFactor, b = f.terms.bias_instability;
        floor[sensor](axis) = k * b * b;
        floor_sigma[sensor](axis) = 2.0 * k * b * sg->bias_instability.sigma;
      }
    }
  }
}

// Ferraris: every parameter's z against the truth and against the noise-free session's answer;
// with --ferraris-allan H also with the floors of an H-hour allan fit (--noise-from's).
void ferraris(const std::string& preset, const sim::ImuSpec& spec, std::uint64_t seed, bool white) {
  calib::FerrarisOptions fo;
  fo.gravity = spec.gravity();
  fo.latitude_deg = spec.site.latitude_deg;  // as calibrate takes it from the recording's metadata
  if (g_walk_model) {
    fo.gyro_random_walk = spec.gyro.rate_random_walk;
    fo.accel_random_walk = spec.accel.rate_random_walk;
  }
  const Recording rec = sim::simulate(spec, "ferraris", seed);
  sim::ScenarioOptions quiet;
  quiet.noise = false;
  const Recording clean = sim::simulate(spec, "ferraris", seed, quiet);
  const Calibration c0 = calib::calibrate_ferraris(clean, calib::sections_from_labels(clean), fo);
  Eigen::Vector3d floor[2], floor_sigma[2];
  if (g_ferraris_allan_h > 0.0) allan_floors(spec, seed, g_ferraris_allan_h, floor, floor_sigma);
  for (int variant = 0; variant < (g_ferraris_allan_h > 0.0 ? 2 : 1); ++variant) {
    if (variant == 1) {
      fo.gyro_flicker_floor = floor[0];
      fo.gyro_flicker_floor_sigma = floor_sigma[0];
      fo.accel_flicker_floor = floor[1];
      fo.accel_flicker_floor_sigma = floor_sigma[1];
    }
    ferraris_rows(preset + " | ferraris" + (variant == 1 ? " (allan floors)" : ""),
                  calib::calibrate_ferraris(rec, calib::sections_from_labels(rec), fo), c0, spec, white);
  }
}

void multi_position(const std::string& preset, const sim::ImuSpec& spec, std::uint64_t seed, bool white) {
  sim::MultiPositionScenario sc;
  if (g_init_s > 0.0) sc.init_static_s = g_init_s;
  const Recording rec = sim::simulate_multi_position(spec, seed, sc);
  calib::MultiPositionOptions opt;
  opt.gravity = spec.gravity();
  opt.detect.init_static_s = sc.init_static_s - 1.0;
  const calib::MultiPositionResult r = calib::calibrate_multi_position(rec, opt);
  Eigen::Matrix3d q, u;
  qr_positive(spec.accel.matrix().inverse(), q, u);
  const std::string p = preset + " | multi-position";
  collect(p + " | gyro", r.gyro, spec.gyro.matrix() * q, spec.gyro.bias);
  collect(p + " | accel", r.accel, u.inverse(), spec.accel.bias);
  (void)white;       // its sigmas are residual-scaled (no white-only variant)
  if (g_mp_synth) {  // the accel fit alone: each pose mean M f + b + white noise of variance N^2 rate / n
    std::mt19937_64 gen(seed * 7919 + 1);
    std::normal_distribution<double> nd;
    const double per_sample = spec.accel.white_density * std::sqrt(spec.rate_hz);
    std::vector<calib::StaticPose> ps = r.poses;
    for (auto& pq : ps) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();  // the pose's true specific force, |f| = g
      for (std::size_t k = pq.begin; k < pq.end; ++k)
        f += Eigen::Vector3d(rec.col("true_ax")[k], rec.col("true_ay")[k], rec.col("true_az")[k]);
      f *= spec.gravity() / f.norm();
      const double sd = per_sample / std::sqrt(double(pq.samples()));
      pq.accel_mean =
          spec.accel.matrix() * f + spec.accel.bias + sd * Eigen::Vector3d(nd(gen), nd(gen), nd(gen));
    }
    calib::AccelFit start;
    if (calib::fit_accel(ps, spec.gravity(), start))
      collect(p + " (synthetic means) | accel",
              calib::fit_accel_with_sigma(ps, spec.gravity(), start).estimate, u.inverse(), spec.accel.bias);
  }
  if (g_mp_diag) {  // the gyro noise e = y - (M w_true + b) averaged over the init period, the motions
    const Eigen::Matrix3d mg = spec.gyro.matrix();
    const std::size_t n = rec.rows();
    for (int i = 0; i < 3; ++i) {
      double si = 0, sm = 0, ss_mean = 0;
      std::size_t ni = 0, nmo = 0, nss = 0;
      const calib::StaticPose& p0 = r.poses.front();
      for (std::size_t k = 0; k < n; ++k) {
        Eigen::Vector3d w(rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]);
        const double e = rec.col(std::string("g") + "xyz"[i])[k] - (mg * w)(i)-spec.gyro.bias(i);
        if (k >= p0.end && k < r.poses.back().end) {  // the session after the rest, the prior's reference
          ss_mean += e;
          ++nss;
        }
        if (k >= p0.begin && k < p0.end) {
          si += e;
          ++ni;
        }
        bool in_motion = false;
        for (std::size_t q = 0; q + 1 < r.poses.size(); ++q)
          if (k >= r.poses[q].end && k < r.poses[q + 1].begin) in_motion = true;
        if (in_motion) {
          sm += e;
          ++nmo;
        }
      }
      // The static-segment scatter: RMS over the static poses after the rest of (their noise mean -
      // the rest's), what the issue compares the bias 1-sigma with.
      double ss = 0.0, leak = 0.0;
      for (std::size_t q = 1; q < r.poses.size(); ++q) {
        double lq = 0.0;
        for (std::size_t k = r.poses[q].begin; k < r.poses[q].end; ++k) {
          Eigen::Vector3d w(rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]);
          lq += (mg * w)(i);
        }
        lq /= double(r.poses[q].end - r.poses[q].begin);
        leak += lq * lq;
      }
      for (std::size_t q = 1; q < r.poses.size(); ++q) {
        double sq = 0.0;
        for (std::size_t k = r.poses[q].begin; k < r.poses[q].end; ++k) {
          Eigen::Vector3d w(rec.col("true_gx")[k], rec.col("true_gy")[k], rec.col("true_gz")[k]);
          sq += rec.col(std::string("g") + "xyz"[i])[k] - (mg * w)(i)-spec.gyro.bias(i);
        }
        const double d = sq / double(r.poses[q].end - r.poses[q].begin) - si / double(ni);
        ss += d * d;
      }
      std::printf(
          "diag seed %llu axis %d err %.3e sigma %.3e prior_sigma(bias of r.gyro) e_init %.3e e_motion "
          "%.3e static-pose scatter %.3e\n",
          (unsigned long long)seed, i, r.gyro.bias(i) - spec.gyro.bias(i), r.gyro.bias_sigma(i),
          si / double(ni), sm / double(nmo), std::sqrt(ss / double(r.poses.size() - 1)));
      // The flicker level the prior takes (session_flicker.hpp) against the simulator's Allan floor
      // (0.664 B)^2, its session factor F_s, and the true rate's RMS pose mean (motion leaking in).
      const double floor2 = std::pow(0.664 * spec.gyro.bias_instability, 2);
      std::printf(
          "diag seed %llu axis %d flicker c %.3e = %.2f x (0.664 B)^2, F_s %.3f, %zu differences, "
          "pose true-rate RMS %.3e, err about the mean bias after the rest %.3e\n",
          (unsigned long long)seed, i, r.gyro_flicker.c(i), r.gyro_flicker.c(i) / floor2,
          r.gyro_flicker.f_session, r.gyro_flicker.differences, std::sqrt(leak / double(r.poses.size() - 1)),
          r.gyro.bias(i) - spec.gyro.bias(i) - ss_mean / double(std::max<std::size_t>(1, nss)));
    }
  }
}

// The noise terms' 68.3 % intervals (noise/slope_readings.hpp: the IEEE 952 readings N, B, K of
// `imucal allan`) against the simulator's truth: per seed and axis a static record of `hours` of
// the preset's noise (white + flicker + random walk, quantised to its LSB), its OADEV fit and
// readings; a reading "within 1 sigma" when its interval holds the true term, "within 2 sigma" when
// the 95.4 % interval (same edf, chi-squared) does.
struct IntervalGroup {
  std::size_t n = 0, in1 = 0, in2 = 0, on_slope = 0;
  std::size_t dev_in1 = 0, dev_in2 = 0;      // the interval holds the true deviation at the reading's tau
  std::size_t slope_in1 = 0, slope_in2 = 0;  // of the on-slope readings: the interval holds the term
  double sum_ratio = 0.0;                    // of reading / truth
};

// The simulator's exact Allan variance of one axis at tau (s), sensor units^2 (sim/noise.hpp):
// white N^2 / tau + rounding to the LSB (white, lsb^2 / 12 per sample: lsb^2 tau0 / (12 tau)) +
// each flicker pole as the simulator makes it, an AR(1) of variance s^2 sampled at tau0
// (phi = e^(-tau0 / T), m = tau / tau0; blocks of m samples: V their sum's variance, C the
// covariance of two adjacent ones, both / s^2):
//   A = s^2 (V - C) / m^2,  V = m (1 + phi) / (1 - phi) - 2 phi (1 - phi^m) / (1 - phi)^2,
//   C = phi (1 - phi^m)^2 / (1 - phi)^2
// (session 17: the continuous Gauss-Markov form s^2 (2x - 3 + 4 e^-x - e^-2x) / x^2, x = tau / T,
// is half the sampled one at tau0 for the poles shorter than a sample) + the random walk K^2 tau / 3.
double true_avar(const sim::SensorSpec& ss, double rate_hz, double tau) {
  const sim::AxisNoiseParams p = ss.noise();
  const double lsb = ss.lsb();
  double v = p.white_density * p.white_density / tau + lsb * lsb / (12.0 * rate_hz * tau) +
             p.rate_random_walk * p.rate_random_walk * tau / 3.0;
  if (p.bias_instability > 0.0) {
    const double s2 = p.bias_instability * p.bias_instability *
                      std::log(std::pow(10.0, 1.0 / p.band.poles_per_decade)) / 3.14159265358979323846;
    const double m = std::max(1.0, std::round(tau * rate_hz));
    for (double tc : sim::FlickerNoise::correlation_times(p.band)) {
      const double a = 1.0 / (rate_hz * tc);
      const double phi = std::exp(-a), one_minus = -std::expm1(-a), one_minus_m = -std::expm1(-m * a);
      const double big_v = m * (1.0 + phi) / one_minus - 2.0 * phi * one_minus_m / (one_minus * one_minus);
      const double big_c = phi * one_minus_m * one_minus_m / (one_minus * one_minus);
      v += s2 * (big_v - big_c) / (m * m);
    }
  }
  return v;
}
std::map<std::string, IntervalGroup> g_intervals;
std::vector<std::string> g_interval_order;
bool g_allan_band_end = true;   // --allan-no-band-end: the plain five-term fit
std::FILE* g_b_dump = nullptr;  // --b-dump FILE: per record, B's truth, fit, sigmas and band spread

// Where the fit puts the flicker's band end (noise_fit.hpp) against the simulator's continuum end
// (FlickerNoise::continuum_band_end): how often one is taken, its ratio to the truth, how often the
// truth lies at or below the reported upper end, and the fitted B and K over the spec's.
struct BandGroup {
  std::size_t n = 0, taken = 0, truth_below_upper = 0;
  std::size_t within[3] = {0, 0, 0};  // of the taken: the truth's profile deviance within 2, 4, 8
  std::vector<double> ratio, upper_ratio, b_ratio, k_ratio, evidence;
};
std::map<std::string, BandGroup> g_bands;
std::vector<std::string> g_band_order;

double median_of(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void add_band(const std::string& key, const noise::NoiseFit& fit, const sim::SensorSpec& ss) {
  if (!g_bands.count(key)) g_band_order.push_back(key);
  BandGroup& g = g_bands[key];
  ++g.n;
  g.evidence.push_back(fit.band_evidence);
  const double truth =
      ss.bias_instability > 0.0 ? sim::FlickerNoise::continuum_band_end(ss.noise().band) : 0.0;
  if (fit.terms.flicker_band_end > 0.0) {
    ++g.taken;
    if (truth > 0.0) g.ratio.push_back(fit.terms.flicker_band_end / truth);
    if (truth > 0.0) g.upper_ratio.push_back(fit.flicker_band_end_upper / truth);  // inf: unbounded
    g.truth_below_upper += truth > 0.0 && truth <= fit.flicker_band_end_upper;
    // The profile at the truth (log-interpolated; beyond the grid: the last point's).
    const auto& grid = fit.band_grid;
    const auto& dev = fit.band_deviance;
    double at = dev.empty() ? 0.0 : truth >= grid.back() ? dev.back() : dev.front();
    for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
      if (truth >= grid[i] && truth < grid[i + 1]) {
        const double w = std::log(truth / grid[i]) / std::log(grid[i + 1] / grid[i]);
        at = dev[i] + w * (dev[i + 1] - dev[i]);
      }
    }
    const double thr[3] = {2.0, 4.0, 8.0};
    for (int k = 0; k < 3; ++k) g.within[k] += at <= thr[k];
  }
  if (ss.bias_instability > 0.0) g.b_ratio.push_back(fit.terms.bias_instability / ss.bias_instability);
  if (ss.rate_random_walk > 0.0) g.k_ratio.push_back(fit.terms.random_walk / ss.rate_random_walk);
}

// truth: the term; dev_scaled: the true deviation at the reading's tau times the reading's scale
// (sqrt(tau) for N, 1 / 0.664 for B, sqrt(3 / tau) for K), what the interval is the interval of.
void add_interval(const std::string& key, const std::optional<noise::SlopeReading>& r, double truth,
                  const sim::SensorSpec& ss, double rate_hz, int term) {
  if (!r || !(truth > 0.0)) return;
  if (!g_intervals.count(key)) g_interval_order.push_back(key);
  IntervalGroup& g = g_intervals[key];
  ++g.n;
  g.in1 += truth >= r->lo && truth <= r->hi;
  const double sigma = 1.0;  // the reading's deviation, scaled: interval factors of a unit deviation
  const noise::Interval two = noise::deviation_interval(sigma, r->edf, 0.954499736103642);
  const noise::Interval one = noise::deviation_interval(sigma, r->edf);
  // value = s * scale and lo = one.lo * s * scale: the 2-sigma bounds are value * two / one.
  const double s_scaled = r->lo / one.lo;
  g.in2 += truth >= two.lo * s_scaled && truth <= two.hi * s_scaled;
  const double scale = term == 0 ? std::sqrt(r->tau) : term == 1 ? 1.0 / 0.66428 : std::sqrt(3.0 / r->tau);
  const double dev = std::sqrt(true_avar(ss, rate_hz, r->tau)) * scale;
  g.dev_in1 += dev >= r->lo && dev <= r->hi;
  g.dev_in2 += dev >= two.lo * s_scaled && dev <= two.hi * s_scaled;
  g.on_slope += r->on_slope;
  if (r->on_slope) {
    g.slope_in1 += truth >= r->lo && truth <= r->hi;
    g.slope_in2 += truth >= two.lo * s_scaled && truth <= two.hi * s_scaled;
  }
  g.sum_ratio += r->value / truth;
}

void noise_terms(const std::string& preset, const sim::ImuSpec& spec, std::uint64_t seed, double hours) {
  const double rate = spec.rate_hz, tau0 = 1.0 / rate;
  const std::size_t n = std::size_t(hours * 3600.0 * rate);
  std::vector<double> x(n);
  for (int sensor = 0; sensor < 2; ++sensor) {
    const sim::SensorSpec& ss = sensor == 0 ? spec.gyro : spec.accel;
    const double lsb = ss.lsb();
    for (int axis = 0; axis < 3; ++axis) {
      static_axis(ss, rate, seed, std::uint64_t(500 + 100 * sensor + 10 * axis), x);
      noise::FitRange range;
      range.band_end = g_allan_band_end;
      const noise::NoiseFit fit = noise::fit_noise(noise::rate_to_phase(x, tau0), tau0, range);
      const noise::SlopeReadings r = noise::slope_readings(fit);
      const std::string p = preset + " | allan reading | " + (sensor == 0 ? "gyro " : "accel ");
      add_band(preset + (sensor == 0 ? " | gyro" : " | accel"), fit, ss);
      // N of the output: a rate rounded to its LSB carries the rounding as white rate noise
      // (lsb^2 / 12 per sample, N_q^2 = lsb^2 tau0 / 12), the white level a filter of this output
      // sees and the -1/2 line measures (IEEE 952's Q, slope -1, is an angle output's rounding).
      const double n_out = std::sqrt(ss.white_density * ss.white_density + lsb * lsb * tau0 / 12.0);
      add_interval(p + "N (white, rounding incl.)", r.white, n_out, ss, rate, 0);
      add_interval(p + "B (bias instability)", r.bias_instability, ss.bias_instability, ss, rate, 1);
      add_interval(p + "K (rate random walk)", r.random_walk, ss.rate_random_walk, ss, rate, 2);
      // The fit's own terms and their 1-sigma (noise/term_sigma.hpp): z = (fit - truth) / sigma for a
      // fitted term; a pinned term's group holds truth / bound (within "1 sigma": truth <= its bound).
      if (const auto sg = noise::noise_term_sigmas(fit)) {
        const std::string f = preset + " | allan fit | " + (sensor == 0 ? "gyro " : "accel ");
        const auto term = [&](const char* name, double est, const noise::TermSigma& ts, double truth) {
          if (est > 0.0 && ts.sigma > 0.0)
            add(f + name, est - truth, ts.sigma, axis);
          else if (ts.bound > 0.0)
            add(f + name + " (pinned or within 1 sigma of 0: truth / bound)", truth, ts.bound, axis);
        };
        term("N", fit.terms.white, sg->white, n_out);
        term("B", fit.terms.bias_instability, sg->bias_instability, ss.bias_instability);
        const noise::TermSigma& bs = sg->bias_instability;
        if (g_b_dump && bs.band_hi > 0.0) {
          std::fprintf(g_b_dump, "%s %s %d %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", preset.c_str(),
                       sensor == 0 ? "gyro" : "accel", axis, ss.bias_instability, fit.terms.bias_instability,
                       bs.sigma_fit, bs.sigma_band, bs.band_lo, bs.band_hi, fit.terms.flicker_band_end,
                       fit.unbanded_b, fit.flicker_band_end_upper);
        }
        term("K", fit.terms.random_walk, sg->random_walk, ss.rate_random_walk);
      }
    }
  }
}

double pct_within(const std::vector<double>& z, double k) {
  std::size_t n = 0;
  for (double v : z) n += std::abs(v) <= k;
  return 100.0 * double(n) / double(z.size());
}

double median_abs(std::vector<double> z) {
  for (double& v : z) v = std::abs(v);
  std::sort(z.begin(), z.end());
  const std::size_t n = z.size();
  return n % 2 ? z[n / 2] : 0.5 * (z[n / 2 - 1] + z[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 60;
  std::vector<std::string> presets = {"xsens-mti-g-710", "mpu6050-class"};
  bool white = false, rig_only = false, mp_only = false, ferraris_only = false;
  double allan_hours = 0.0;      // --allan H: also the noise terms' intervals on H-hour static records
  std::vector<std::string> off;  // --off TERM: white | flicker | walk | quantisation (diagnostics)
  double flicker_tau_max =
      0.0;  // --flicker-tau-max S: the flicker's longest correlation time, s (0: preset's)
  double flicker_tau_min = 0.0;  // --flicker-tau-min S: its shortest, s (0: preset's)
  int positional = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--white") {
      white = true;
    } else if (s == "--rig-only") {
      rig_only = true;
    } else if (s == "--mp-only") {
      mp_only = true;
    } else if (s == "--ferraris-only") {
      ferraris_only = true;
    } else if (s == "--ferraris-allan" && a + 1 < argc) {
      g_ferraris_allan_h = std::atof(argv[++a]);
    } else if (s == "--allan" && a + 1 < argc) {
      allan_hours = std::atof(argv[++a]);
    } else if (s == "--allan-only" && a + 1 < argc) {
      allan_hours = std::atof(argv[++a]);
      rig_only = mp_only = true;  // neither rig nor multi-position
    } else if (s == "--allan-no-band-end") {
      g_allan_band_end = false;
    } else if (s == "--no-walk-model") {
      g_walk_model = false;
    } else if (s == "--band-model") {
      g_band_model = true;
    } else if (s == "--band-end" && a + 1 < argc) {
      g_band_model = true;
      g_band_end = std::atof(argv[++a]);
    } else if (s == "--band-from-allan" && a + 1 < argc) {
      g_band_from_allan_h = std::atof(argv[++a]);
    } else if (s == "--flicker-tau-max" && a + 1 < argc) {
      flicker_tau_max = std::atof(argv[++a]);
    } else if (s == "--flicker-tau-min" && a + 1 < argc) {
      flicker_tau_min = std::atof(argv[++a]);
    } else if (s == "--init-s" && a + 1 < argc) {
      g_init_s = std::atof(argv[++a]);
    } else if (s == "--b-dump" && a + 1 < argc) {
      g_b_dump = std::fopen(argv[++a], "w");
      if (!g_b_dump) {
        std::fprintf(stderr, "sigma_coverage: --b-dump %s: cannot open\n", argv[a]);
        return 1;
      }
    } else if (s == "--err-diag") {
      g_err_diag = true;
    } else if (s == "--mp-diag") {
      g_mp_diag = true;
    } else if (s == "--mp-synth") {
      g_mp_synth = true;
    } else if (s == "--by-flag") {
      g_by_flag = true;
    } else if (s == "--by-axis") {
      g_by_axis = true;
    } else if (s == "--off" && a + 1 < argc) {
      off.push_back(argv[++a]);
    } else if (positional == 0) {
      seeds = std::atoi(argv[a]);
      ++positional;
    } else {
      presets.clear();
      std::stringstream ss(s);
      std::string item;
      while (std::getline(ss, item, ',')) presets.push_back(item);
    }
  }
  if (seeds < 1) {
    std::fprintf(stderr, "usage: sigma_coverage [SEEDS >= 1] [PRESET,PRESET...] [--white]\n");
    return 1;
  }
  try {
    for (const auto& preset : presets) {
      sim::ImuSpec spec = sim::imu_preset(preset);
      if (flicker_tau_max > 0.0) spec.gyro.flicker.tau_max_s = spec.accel.flicker.tau_max_s = flicker_tau_max;
      if (flicker_tau_min > 0.0) spec.gyro.flicker.tau_min_s = spec.accel.flicker.tau_min_s = flicker_tau_min;
      for (const auto& term : off) {
        for (sim::SensorSpec* ss : {&spec.gyro, &spec.accel}) {
          if (term == "white") {
            ss->white_density = 0.0;
          } else if (term == "flicker") {
            ss->bias_instability = 0.0;
          } else if (term == "walk") {
            ss->rate_random_walk = 0.0;
          } else if (term == "quantisation") {
            ss->adc_bits = 0;
            ss->resolution = 0.0;
          } else {
            std::fprintf(stderr, "sigma_coverage: --off %s: expected white, flicker, walk or quantisation\n",
                         term.c_str());
            return 1;
          }
        }
      }
      for (int s = 1; s <= seeds; ++s) {
        if (ferraris_only) {
          ferraris(preset, spec, std::uint64_t(s), white);
          continue;
        }
        if (!mp_only) rig_methods(preset, spec, std::uint64_t(s), white);
        if (!mp_only && g_band_from_allan_h <= 0.0) ferraris(preset, spec, std::uint64_t(s), white);
        if (!rig_only) multi_position(preset, spec, std::uint64_t(s), white);
        if (allan_hours > 0.0) noise_terms(preset, spec, std::uint64_t(s), allan_hours);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sigma_coverage: %s\n", e.what());
    return 1;
  }
  std::printf("1-sigma coverage over %d seeds (n = seeds x axes; Gaussian: 68.3 %% / 95.4 %% / 0.674;\n",
              seeds);
  std::printf("issue #12 band: 58-78 %% within 1 sigma, >= 90 %% within 2 sigma)\n");
  if (g_band_from_allan_h > 0.0) {
    std::printf(
        "lsq's band ends from the allan fit of %.3g h records: given for %zu of %zu gyros, %zu of %zu "
        "accels\n",
        g_band_from_allan_h, g_band_from_allan_given[0], g_band_from_allan_runs[0],
        g_band_from_allan_given[1], g_band_from_allan_runs[1]);
  }
  std::printf("%-62s %5s %8s %8s %9s %s\n", "preset | method | sensor parameter", "n", "<=1sig%", "<=2sig%",
              "med|z|", "");
  for (const auto& key : g_order) {
    const auto& z = g_groups[key].z;
    const double p1 = pct_within(z, 1.0), p2 = pct_within(z, 2.0);
    const bool ok = p1 >= 58.0 && p1 <= 78.0 && p2 >= 90.0;
    std::printf("%-62s %5zu %8.1f %8.1f %9.3f %s\n", key.c_str(), z.size(), p1, p2, median_abs(z),
                ok ? "ok" : "OUT");
  }
  if (g_err_diag) {
    std::printf("\n%-62s %12s %12s %12s %12s\n", "errors: preset | method | sensor parameter", "mean err",
                "sd err", "med sigma", "sd/med sig");
    for (const auto& key : g_order) {
      const Group& g = g_groups[key];
      double m = 0.0, v = 0.0;
      for (double e : g.err) m += e / double(g.err.size());
      for (double e : g.err) v += (e - m) * (e - m) / double(std::max<std::size_t>(g.err.size() - 1, 1));
      std::vector<double> sg = g.sigma;
      std::sort(sg.begin(), sg.end());
      const double med = sg[sg.size() / 2];
      std::printf("%-62s %12.4g %12.4g %12.4g %12.3f\n", key.c_str(), m, std::sqrt(v), med,
                  std::sqrt(v) / med);
    }
  }
  if (!g_interval_order.empty()) {
    std::printf(
        "\nnoise terms: 68.3 %% interval of each IEEE 952 reading holds the true term (%.3g h records;\n"
        "within 2 sigma: the 95.4 %% interval); on-slope %% = readings where the curve has the line's "
        "slope\n",
        allan_hours);
    std::printf(
        "dev<=1sig%% / dev<=2sig%%: the same intervals against the simulator's exact Allan deviation at\n"
        "the reading's tau (the chi-squared / edf interval math itself)\n");
    std::printf(
        "slope<=1sig%% / slope<=2sig%%: the term's coverage over the on-slope readings only (those\n"
        "printed without \"<=\": the others are bounds)\n");
    std::printf("%-62s %5s %8s %8s %9s %9s %10s %10s %12s %12s %s\n", "preset | allan reading | sensor term",
                "n", "<=1sig%", "<=2sig%", "on-slope%", "read/true", "dev<=1sig%", "dev<=2sig%",
                "slope<=1sig%", "slope<=2sig%", "");
    for (const auto& key : g_interval_order) {
      const IntervalGroup& g = g_intervals[key];
      const double p1 = 100.0 * double(g.in1) / double(g.n), p2 = 100.0 * double(g.in2) / double(g.n);
      const bool ok = p1 >= 58.0 && p1 <= 78.0 && p2 >= 90.0;
      const double ns = double(std::max<std::size_t>(g.on_slope, 1));
      std::printf("%-62s %5zu %8.1f %8.1f %9.1f %9.3f %10.1f %10.1f %12.1f %12.1f %s\n", key.c_str(), g.n, p1,
                  p2, 100.0 * double(g.on_slope) / double(g.n), g.sum_ratio / double(g.n),
                  100.0 * double(g.dev_in1) / double(g.n), 100.0 * double(g.dev_in2) / double(g.n),
                  100.0 * double(g.slope_in1) / ns, 100.0 * double(g.slope_in2) / ns, ok ? "ok" : "OUT");
    }
  }
  if (!g_band_order.empty()) {
    std::printf(
        "\nflicker band end of the fit (noise_fit.hpp) against the simulator's continuum end; B, K: the\n"
        "fit's terms over the spec's (medians); truth<=upper: of the records with a band end taken\n");
    std::printf("%-40s %5s %8s %10s %10s %12s %9s %9s %12s %12s\n", "preset | sensor", "n", "taken%",
                "end/true", "upper/true", "truth<=upp%", "B/spec", "K/spec", "med evidence", "p90 evidence");
    std::printf("(then: %% of the taken whose truth lies within 2 / 4 / 8 of the best deviance)\n");
    for (const auto& key : g_band_order) {
      const BandGroup& g = g_bands[key];
      std::vector<double> ev = g.evidence;
      std::sort(ev.begin(), ev.end());
      std::printf("%-40s %5zu %8.1f %10.3f %10.3f %12.1f %9.3f %9.3f %12.2f %12.2f\n", key.c_str(), g.n,
                  100.0 * double(g.taken) / double(g.n), median_of(g.ratio), median_of(g.upper_ratio),
                  100.0 * double(g.truth_below_upper) / double(std::max<std::size_t>(g.taken, 1)),
                  median_of(g.b_ratio), median_of(g.k_ratio), median_of(g.evidence),
                  ev.empty() ? 0.0 : ev[ev.size() * 9 / 10]);
      const double nt = double(std::max<std::size_t>(g.taken, 1));
      std::printf("%-40s %5s %8.1f %8.1f %8.1f\n", "", "", 100.0 * double(g.within[0]) / nt,
                  100.0 * double(g.within[1]) / nt, 100.0 * double(g.within[2]) / nt);
    }
  }
  return 0;
}
