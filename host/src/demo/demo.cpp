#include "demo/demo.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "apply/apply_runtime.hpp"
#include "imucal/runtime.hpp"
#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"
#include "model/classical_params.hpp"
#include "model/earth.hpp"
#include "model/host_runtime.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

namespace imucal::host::demo {
namespace {

constexpr const char* kBlobName = "xsens-mti-g-710-default.bin";
constexpr const char* kCalName = "xsens-mti-g-710-default.cal.json";
constexpr const char* kCArray = "imucal_model_xsens_mti_g710_default";
constexpr const char* kCFile = "xsens_mti_g710_default_blob";

constexpr double kRadSToDegH = 180.0 / kPi * 3600.0;
constexpr double kMs2ToUg = 1e6 / kStandardGravity;

double duration(const Recording& r) {
  const auto& t = r.col("t");
  return t.empty() ? 0.0 : t.back() - t.front() + (t.size() > 1 ? t[1] - t[0] : 0.0);
}

// RMS over samples of (a - b) per axis for the named column triples.
Eigen::Vector3d rms_diff(const Recording& a, const char* const an[3], const Recording& b,
                         const char* const bn[3]) {
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    const auto& x = a.col(an[k]);
    const auto& y = b.col(bn[k]);
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
    out(k) = std::sqrt(s / static_cast<double>(x.size()));
  }
  return out;
}

// The oracle: the simulator's true deterministic errors removed exactly (double precision).
Recording correct_with_truth(const Recording& meas, const Calibration& truth) {
  Recording out = meas;
  const auto& gn = kGyroColumns;
  const auto& an = kAccelColumns;
  const CorrectionParams<double> p = correction_params(truth);
  for (std::size_t i = 0; i < meas.rows(); ++i) {
    double g[3], a[3], w[3], f[3];
    for (int k = 0; k < 3; ++k) {
      g[k] = meas.col(gn[k])[i];
      a[k] = meas.col(an[k])[i];
    }
    correct_classical(p, g, a, w, f);
    for (int k = 0; k < 3; ++k) {
      out.col(gn[k])[i] = w[k];
      out.col(an[k])[i] = f[k];
    }
  }
  return out;
}

}  // namespace

DemoResult run_demo(const DemoOptions& opt) {
  const sim::ImuSpec spec = opt.imu_spec.empty() ? sim::xsens_mti_g710() : sim::load_imu_spec(opt.imu_spec);
  sim::ScenarioOptions so;
  so.duration_scale = opt.duration_scale;
  DemoResult r;
  r.truth = spec.truth();

  std::vector<Recording> recs;
  recs.push_back(sim::simulate(spec, "six-position", opt.seed, so));
  recs.back().source = "simulated six-position (seed " + std::to_string(opt.seed) + ")";
  recs.push_back(sim::simulate(spec, "rate-test", opt.seed + 1, so));
  recs.back().source = "simulated rate-test (seed " + std::to_string(opt.seed + 1) + ")";
  r.six_position_s = duration(recs[0]);
  r.rate_test_s = duration(recs[1]);

  calib::CalibrateOptions co;
  co.latitude_deg = spec.site.latitude_deg;
  co.gravity_m_s2 = spec.gravity();
  co.method = calib::Method::kRateTest;
  r.classical = calib::calibrate_detailed(recs, co);
  co.method = calib::Method::kLsq;
  r.lsq = calib::calibrate_detailed(recs, co);

  Calibration cal = r.lsq.calibration;
  cal.sensor_id = spec.sensor_id;
  cal.rate_hz = spec.rate_hz;
  cal.gyro.range = spec.gyro.range;
  cal.accel.range = spec.accel.range;
  r.lsq.calibration = cal;
  r.blob = encode_blob(calibration_to_model(cal));

  auto rt = std::make_unique<HostRuntime>();
  const imucal_status_t st = rt->load(r.blob.data(), r.blob.size());
  if (st != IMUCAL_OK)
    throw InputError(std::string("demo: the runtime refused the blob: ") + imucal_status_name(st));

  const Recording dyn = sim::simulate(spec, "dynamic", opt.seed + 2, so);
  r.dynamic_s = duration(dyn);
  ApplyStats stats;
  const Recording corrected = apply_runtime(*rt, dyn, &stats);
  r.dynamic_samples = stats.samples;
  r.flagged_samples = stats.flagged;
  const Recording oracle = correct_with_truth(dyn, r.truth);
  const char* const* g = kGyroColumns.data();
  const char* const* a = kAccelColumns.data();
  const char* const* tg = kTruthColumns.data();
  const char* const* ta = kTruthColumns.data() + 3;
  r.raw = {rms_diff(dyn, g, dyn, tg), rms_diff(dyn, a, dyn, ta)};
  r.corrected = {rms_diff(corrected, g, dyn, tg), rms_diff(corrected, a, dyn, ta)};
  r.floor = {rms_diff(oracle, g, dyn, tg), rms_diff(oracle, a, dyn, ta)};
  r.residual = {rms_diff(corrected, g, oracle, g), rms_diff(corrected, a, oracle, a)};

  if (!opt.out_dir.empty()) {
    const std::string dir = opt.out_dir + "/";
    std::vector<std::unique_ptr<AtomicFile>> files;
    auto add = [&](const std::string& name, const std::string& bytes) {
      files.push_back(std::make_unique<AtomicFile>(dir + name));
      files.back()->write(bytes);
    };
    add(kBlobName, std::string(r.blob.begin(), r.blob.end()));
    add(kCalName, calibration_to_json(cal).dump(2) + "\n");
    add(std::string(kCFile) + ".h", blob_c_header(kCArray, r.blob));
    add(std::string(kCFile) + ".c", blob_c_source(r.blob, kCArray, std::string(kCFile) + ".h"));
    for (auto& f : files) {
      f->commit();
      r.written.push_back(f->path());
    }
  }
  return r;
}

namespace {

struct Row {
  std::string name, unit;
  double truth, classical, lsq, sigma, goal;
  char mark = ' ';  // '*': the 1-sigma leaves the flicker out (CalibrationResult::*_no_flicker);
                    // '+': its flicker excess at its 1-sigma bound (CorrelatedNoise::*_at_bound)
};

void append_row(std::string& s, const Row& row) {
  char buf[256];
  const double err = row.lsq - row.truth;
  std::snprintf(buf, sizeof buf, "  %-17s %-6s %11.3f %11.3f %11.3f %9.3f %8.3f%c%7.1f  %s\n",
                row.name.c_str(), row.unit.c_str(), row.truth, row.classical, row.lsq, err, row.sigma,
                row.mark, row.goal, std::abs(err) <= row.goal ? "yes" : "NO");
  s += buf;
}

void sensor_rows(std::string& s, const char* sensor, const SensorCal& t, const SensorCal& c,
                 const SensorCal& l, const calib::SensorEstimate& est, const std::array<bool, 3>& no_flicker,
                 const std::array<bool, 3>& at_bound, double bias_scale, const char* bias_unit,
                 double bias_goal) {
  const char* ax = "xyz";
  char mark[3];
  for (std::size_t i = 0; i < 3; ++i) mark[i] = no_flicker[i] ? '*' : at_bound[i] ? '+' : ' ';
  for (int i = 0; i < 3; ++i) {
    append_row(
        s, {std::string(sensor) + " bias " + ax[i], bias_unit, t.bias(i) * bias_scale, c.bias(i) * bias_scale,
            l.bias(i) * bias_scale, est.bias_sigma(i) * bias_scale, bias_goal, mark[i]});
  }
  for (int i = 0; i < 3; ++i) {
    append_row(s, {std::string(sensor) + " scale " + ax[i], "ppm", (t.matrix(i, i) - 1) * 1e6,
                   (c.matrix(i, i) - 1) * 1e6, (l.matrix(i, i) - 1) * 1e6, est.matrix_sigma(i, i) * 1e6,
                   100.0, mark[i]});
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      append_row(s, {std::string(sensor) + " N_" + ax[i] + ax[j], "mrad", t.matrix(i, j) * 1e3,
                     c.matrix(i, j) * 1e3, l.matrix(i, j) * 1e3, est.matrix_sigma(i, j) * 1e3, 0.2, mark[i]});
    }
  }
}

}  // namespace

std::string format_report(const DemoResult& r) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "imucal demo: simulated %s (thesis Table 5.1 budget), %g Hz\n"
                "  recordings: six-position %.0f s, rate-test %.0f s; site: latitude %.2f deg (%s), "
                "g = %.5f m/s^2 (%s)\n\n",
                r.truth.sensor_id.c_str(), r.truth.rate_hz, r.six_position_s, r.rate_test_s,
                r.lsq.site.latitude_deg.value_or(0.0), r.lsq.site.latitude_source.c_str(), r.lsq.site.gravity,
                r.lsq.site.gravity_source.c_str());
  s += buf;
  s += "Calibration: true vs estimated (classical = Eq. 3.1-3.3 rate-test method; lsq = Eq. 3.6-3.10,\n"
       "exported). error = lsq - true; 1-sigma = uncertainty of the lsq fit (white + correlated noise).\n";
  std::snprintf(buf, sizeof buf, "  %-17s %-6s %11s %11s %11s %9s %8s %7s  %s\n", "parameter", "unit", "true",
                "classical", "lsq", "error", "1-sigma", "goal", "within");
  s += buf;
  sensor_rows(s, "gyro", r.truth.gyro, r.classical.calibration.gyro, r.lsq.calibration.gyro, r.lsq.gyro,
              r.lsq.gyro_no_flicker, r.lsq.correlated.gyro_at_bound, kRadSToDegH, "deg/h", 10.0);
  sensor_rows(s, "accel", r.truth.accel, r.classical.calibration.accel, r.lsq.calibration.accel, r.lsq.accel,
              r.lsq.accel_no_flicker, r.lsq.correlated.accel_at_bound, kMs2ToUg, "ug", 50.0);
  bool any_no_flicker = false, any_at_bound = false;
  for (std::size_t i = 0; i < 3; ++i) {
    any_no_flicker = any_no_flicker || r.lsq.gyro_no_flicker[i] || r.lsq.accel_no_flicker[i];
    any_at_bound = any_at_bound || r.lsq.correlated.gyro_at_bound[i] || r.lsq.correlated.accel_at_bound[i];
  }
  if (any_at_bound) {
    s += "  + flicker at its bound in this 1-sigma: the static poses' flicker excess on that output axis\n"
         "    came out <= 0 (not resolved from their white noise), so its 1-sigma upper bound is taken;\n"
         "    `imucal calibrate --method lsq --noise-from ALLAN.json` (an allan run of a long static\n"
         "    record) gives one from the measured flicker.\n";
  }
  if (any_no_flicker) {
    s += "  * no flicker in this 1-sigma: the static poses' flicker excess on that output axis came out\n"
         "    <= 0 (not resolved from their white noise), so it covers white noise only and is too small;\n"
         "    `imucal calibrate --method lsq --noise-from ALLAN.json` (an allan run of a long static\n"
         "    record) gives one that covers it.\n";
  }
  std::snprintf(buf, sizeof buf,
                "\nTarget runtime (x86 build, float32) on an unseen dynamic trajectory: %zu samples, %.0f s, "
                "%zu flagged.\nRMS error against the true motion; floor = the simulator's true calibration "
                "removed (noise only);\ncalibration residual = RMS(corrected - floor).\n",
                r.dynamic_samples, r.dynamic_s, r.flagged_samples);
  s += buf;
  std::snprintf(buf, sizeof buf, "  %-8s %-6s %12s %12s %12s %14s\n", "axis", "unit", "raw", "corrected",
                "floor", "cal. residual");
  s += buf;
  const char* ax = "xyz";
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "  gyro %c   %-6s %12.2f %12.2f %12.2f %14.3f\n", ax[i], "deg/h",
                  r.raw.gyro(i) * kRadSToDegH, r.corrected.gyro(i) * kRadSToDegH,
                  r.floor.gyro(i) * kRadSToDegH, r.residual.gyro(i) * kRadSToDegH);
    s += buf;
  }
  for (int i = 0; i < 3; ++i) {
    std::snprintf(buf, sizeof buf, "  accel %c  %-6s %12.2f %12.2f %12.2f %14.3f\n", ax[i], "ug",
                  r.raw.accel(i) * kMs2ToUg, r.corrected.accel(i) * kMs2ToUg, r.floor.accel(i) * kMs2ToUg,
                  r.residual.accel(i) * kMs2ToUg);
    s += buf;
  }
  if (!r.written.empty()) {
    s += "\nwrote:";
    for (const auto& f : r.written) s += " " + f;
    s += "\n";
  }
  return s;
}

}  // namespace imucal::host::demo
