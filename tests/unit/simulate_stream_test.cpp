// `imucal simulate` streams its recording (sim/simulate_stream.hpp): the streamed csv must be byte
// for byte the in-memory one, to_csv(simulate(...)) (or to_csv(without_truth(...)) for --no-truth),
// for every scenario and the options that touch the per-sample state (noise streams, temperature,
// the sensor filter, drops, no t column, truth columns), at any chunk size; the count-only motion
// (scenario_samples) must count exactly what scenario_truth makes; simulate_to_files commits all
// of its outputs or none.
#include <catch2/catch.hpp>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/simulate.hpp"
#include "sim/simulate_stream.hpp"
#include "sim/simulate_to_files.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

// Live heap bytes of this test executable and their peak (operator new / delete replaced here only).
static std::atomic<long long> g_live{0}, g_peak{0};
static void* counted(void* p) {
  if (p != nullptr) {
    const long long now = g_live += static_cast<long long>(malloc_usable_size(p));
    long long peak = g_peak.load();
    while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
    }
  }
  return p;
}
void* operator new(std::size_t n) {
  if (void* p = counted(std::malloc(n ? n : 1))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted(std::malloc(n ? n : 1)); }
void operator delete(void* p) noexcept {
  if (p != nullptr) g_live -= static_cast<long long>(malloc_usable_size(p));
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { operator delete(p); }

namespace {

struct Case {
  std::string name;
  ImuSpec spec;
  std::string scenario;
  std::uint64_t seed;
  ScenarioOptions opt;
};

ScenarioOptions scaled(double k) {
  ScenarioOptions o;
  o.duration_scale = k;
  return o;
}

// Short runs of every scenario, each with the options that change what a sample carries.
std::vector<Case> cases() {
  std::vector<Case> c;
  const ImuSpec lin = xsens_mti_g710();
  const ImuSpec nonlin = xsens_mti_g710_nonlinear();  // temperature profile, warm-up, quadratic terms
  for (const std::string& s : scenario_names()) {
    ScenarioOptions o = scaled(0.02);
    if (s == "static") o.duration_s = 30.0;
    if (s == "step-rates") o.step_rates = {-0.7, -0.2, 0.0, 0.4, 1.0};
    c.push_back({s + " default", lin, s, 1, o});
    // temperature profile and warm-up, the sensor's filter, drops (their stream and gaps), no t
    ScenarioOptions all = o;
    all.sensor_filter_hz = 15.0;
    all.drop_fraction = 0.2;
    all.drop_gaps = {{1.0, 0.5}, {3.0, 2.0}};
    all.drop_seed = 9;
    all.write_time = false;
    c.push_back({s + " nonlinear, sensor filter, drops, no t", nonlin, s, 5, all});
    if (s == "static" || s == "six-position" || s == "dynamic") {
      ScenarioOptions quiet = o;
      quiet.noise = false;
      quiet.drop_gaps = {{0.25, 0.1}};  // the counter, t kept
      c.push_back({s + " no noise, a gap", nonlin, s, 2, quiet});
    }
  }
  ScenarioOptions o = scaled(0.05);
  o.tilt_rate_deg_s = 30.0;
  c.push_back({"six-position slow tilts", xsens_mti_g710(), "six-position", 6, o});
  o = scaled(0.05);
  o.horizontal_table = true;
  o.tilt_rate_deg_s = 45.0;
  o.rate_dither = 0.05;
  c.push_back({"rate-test horizontal table, dither", xsens_mti_g710(), "rate-test", 7, o});
  o = scaled(0.05);
  o.step_rates = {0.5, -0.5, 0.0};
  o.up_axis = 'y';
  o.rate_dither = 0.1;
  o.rate_dither_hz = 2.0;
  c.push_back({"step-rates y up, dither", xsens_mti_g710_nonlinear(), "step-rates", 8, o});
  o = scaled(0.05);
  o.motion_seed = 4;
  o.motion_amplitude = 2.0;
  c.push_back({"dynamic motion seed, amplitude", xsens_mti_g710(), "dynamic", 9, o});
  return c;
}

std::string streamed(const Case& c, bool truth_columns, std::size_t chunk_rows,
                     std::size_t* max_rows = nullptr) {
  std::string out;
  bool header = true;
  simulate_csv_stream(c.spec, c.scenario, c.seed, c.opt, truth_columns, chunk_rows, [&](std::string_view t) {
    if (!header && max_rows != nullptr)
      *max_rows = std::max(*max_rows, static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n')));
    header = false;
    out.append(t);
  });
  return out;
}

std::size_t first_difference(const std::string& a, const std::string& b) {
  return static_cast<std::size_t>(std::mismatch(a.begin(), a.end(), b.begin(), b.end()).first - a.begin());
}

}  // namespace

TEST_CASE("the streamed csv is the in-memory one, byte for byte, every scenario and option",
          "[sim][stream]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    const Recording rec = simulate(c.spec, c.scenario, c.seed, c.opt);
    const std::string whole = to_csv(rec);
    const std::string s = streamed(c, true, 997);
    CHECK(s.size() == whole.size());
    CHECK(first_difference(s, whole) == whole.size());
    const std::string no_truth = to_csv(without_truth(rec));
    const std::string s2 = streamed(c, false, 331);
    CHECK(first_difference(s2, no_truth) == no_truth.size());
    CHECK(s2 == no_truth);
    CHECK(s == whole);
  }
}

TEST_CASE("the memory a stream holds does not grow with the duration", "[sim][stream]") {
  auto peak_of = [](double seconds) {
    ScenarioOptions o;
    o.duration_s = seconds;
    std::size_t bytes = 0;
    g_peak = g_live.load();
    const long long base = g_live.load();
    simulate_csv_stream(xsens_mti_g710_nonlinear(), "static", 1, o, true, kStreamChunkRows,
                        [&](std::string_view t) { bytes += t.size(); });
    CHECK(bytes > static_cast<std::size_t>(seconds * 200.0 * 250.0));
    return g_peak.load() - base;
  };
  const long long short_run = peak_of(30.0), long_run = peak_of(600.0);  // 6,000 and 120,000 rows
  INFO("peak heap growth: " << short_run << " B for 30 s, " << long_run << " B for 600 s");
  CHECK(long_run < 2'000'000);  // one 2000-row chunk of text (~0.7 MB) and the state; in memory: ~120 MB
  CHECK(long_run - short_run < 64'000);
}

TEST_CASE("the chunk size changes nothing but the pieces, each at most chunk_rows rows", "[sim][stream]") {
  Case c{"rate-test", xsens_mti_g710_nonlinear(), "rate-test", 11, scaled(0.03)};
  c.opt.sensor_filter_hz = 20.0;
  c.opt.drop_fraction = 0.1;
  std::size_t max1 = 0, max50 = 0;
  const std::string one = streamed(c, true, 1, &max1);
  const std::string fifty = streamed(c, true, 50, &max50);
  CHECK(one == to_csv(simulate(c.spec, c.scenario, c.seed, c.opt)));
  CHECK(fifty == one);
  CHECK(max1 == 1);
  CHECK(max50 == 50);
}

TEST_CASE("scenario_samples counts exactly what scenario_truth makes, without making it", "[sim][stream]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    CHECK(scenario_samples(c.spec, c.scenario, c.opt) == scenario_truth(c.spec, c.scenario, c.opt).size());
  }
  ScenarioOptions ten_hours;
  ten_hours.duration_s = 36000.0;
  CHECK(scenario_samples(xsens_mti_g710(), "static", ten_hours) == 7200000);
  ScenarioOptions endless;
  endless.duration_s = 1e300;  // llround would overflow: refused, not 1 sample
  CHECK_THROWS_AS(scenario_samples(xsens_mti_g710(), "static", endless), InputError);
  CHECK_THROWS_AS(scenario_samples(xsens_mti_g710(), "no-such", ScenarioOptions{}), InputError);
}

TEST_CASE("csv_row_bytes measures the rows as written", "[sim][stream]") {
  Case c{"six-position", xsens_mti_g710(), "six-position", 1, scaled(0.05)};
  const std::string text = streamed(c, true, 2000);
  const Recording header = simulation_header(c.spec, c.scenario, c.seed, c.opt);
  const double rows = static_cast<double>(scenario_samples(c.spec, c.scenario, c.opt));
  const double mean = static_cast<double>(text.size() - to_csv(header).size()) / rows;
  const double probe = csv_row_bytes(c.spec, c.scenario, c.seed, c.opt, true);
  CHECK(probe == Approx(mean).epsilon(0.15));
  CHECK(csv_row_bytes(c.spec, c.scenario, c.seed, c.opt, false) < probe);
}

TEST_CASE("simulate_to_files writes every output or none", "[sim][stream]") {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / "imucal_simulate_stream_test";
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  const std::string csv = (d / "s.csv").string(), truth = (d / "s.cal.json").string(),
                    proto = (d / "s.protocol.json").string();
  const ImuSpec spec = xsens_mti_g710_nonlinear();
  ScenarioOptions o = scaled(0.05);
  o.drop_fraction = 0.05;
  const ExtraOutputs extra = extra_outputs(spec, "six-position", o, proto, true);
  simulate_to_files(spec, "six-position", 3, o, csv, truth, extra);
  CHECK(read_file(csv) == to_csv(without_truth(simulate(spec, "six-position", 3, o))));
  CHECK(read_file(truth) == calibration_to_json(spec.truth()).dump(2) + "\n");
  CHECK(read_file(proto) == scenario_protocol(spec, "six-position", o).dump(2) + "\n");
  for (const auto& f : {csv, truth, proto}) std::filesystem::remove(f);
  ScenarioOptions none = o;
  none.drop_gaps = {{0.0, 1e6}};  // every sample dropped: found after the last row
  CHECK_THROWS_WITH(simulate_to_files(spec, "six-position", 3, none, csv, truth, extra),
                    Catch::Contains("removed every sample"));
  CHECK(std::filesystem::is_empty(d));  // no csv, no truth, no protocol, no *.tmp.*
  std::filesystem::remove_all(d);
}
