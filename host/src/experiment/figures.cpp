// series/<id>.csv from `apply` outputs (figures.hpp).
#include "experiment/figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "experiment/csv_columns.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"

namespace imucal::host::experiment {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

// The unit of a column a `signal` figure may plot ("" when it may not).
std::string signal_unit_of(const std::string& c) {
  const std::string a = c.rfind("true_", 0) == 0 ? c.substr(5) : c;
  if (a == "gx" || a == "gy" || a == "gz") return "rad/s";
  if (a == "ax" || a == "ay" || a == "az") return "m/s^2";
  if (c == "true_heading") return "rad";
  return "";
}

}  // namespace

ojson build_figures(const nlohmann::json& specs, const std::string& run_dir, const std::string& source) {
  JsonReader r(source);
  ojson out = ojson::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string key = "figures[" + std::to_string(i) + "]";
    const auto& s = specs[i];
    r.known_keys(s, key, {"id", "title", "quantity", "channels", "sources", "bounds", "max_points"});
    const std::string id = r.string(s.at("id"), key + ".id");
    if (id.empty() || id.find_first_of("/ .") != std::string::npos)
      r.fail(key + ".id", "must be a word (it names series/ID.csv)");
    const std::string quantity =
        s.contains("quantity") ? r.string(s.at("quantity"), key + ".quantity") : "rate";
    if (quantity != "rate" && quantity != "angle" && quantity != "signal")
      r.fail(key + ".quantity", "must be rate, angle or signal");
    const auto channels = r.strings(s.at("channels"), key + ".channels");
    std::string signal_unit;
    for (const auto& c : channels) {
      if (quantity == "signal") {
        const std::string u = signal_unit_of(c);
        if (u.empty())
          r.fail(key + ".channels", "'" + c + "': expected gx..az, true_gx..true_az or true_heading");
        if (!signal_unit.empty() && u != signal_unit)
          r.fail(key + ".channels", "'" + c + "' is in " + u + ", the figure's first channel in " +
                                        signal_unit + ": one unit per figure");
        signal_unit = u;
        continue;
      }
      const bool gyro = c == "gx" || c == "gy" || c == "gz";
      const bool accel = c == "ax" || c == "ay" || c == "az";
      if (!gyro && !(accel && quantity == "rate"))
        r.fail(key + ".channels", "'" + c + "': expected gx gy gz (or ax ay az for rate)");
    }
    const std::size_t max_points =
        s.contains("max_points")
            ? std::size_t(r.integer_in(s.at("max_points"), key + ".max_points", 10, 100000))
            : 2000;
    const auto& srcs = s.at("sources");
    if (!srcs.is_array() || srcs.empty()) r.fail(key + ".sources", "must be a non-empty array");
    std::vector<std::vector<double>> ys;
    std::vector<double> xs, zeros;
    ojson yaxes = ojson::array();
    std::string header = "t";
    for (std::size_t k = 0; k < srcs.size(); ++k) {
      const std::string sk = key + ".sources[" + std::to_string(k) + "]";
      r.known_keys(srcs[k], sk, {"csv", "label"});
      const std::string f = r.string(srcs[k].at("csv"), sk + ".csv"),
                        label = r.string(srcs[k].at("label"), sk + ".label");
      std::vector<std::string> names = {"t"};
      for (const auto& c : channels) {
        names.push_back(c);
        if (quantity != "signal") names.push_back("true_" + c);
      }
      const Columns cols = read_columns((fs::path(run_dir) / f).string(), names);
      const auto& t = cols.at("t");
      const std::size_t n = t.size();
      if (n < 2) throw InputError(f + ": fewer than 2 samples to plot");
      const std::size_t block = (n + max_points - 1) / max_points;
      std::vector<double> x;
      for (std::size_t b = 0; b + block <= n; b += block) x.push_back(t[b + block / 2]);
      if (xs.empty()) xs = x;
      if (x.size() != xs.size())
        throw InputError(f + ": " + std::to_string(n) +
                         " samples, the figure's other source has a different length: plot them apart");
      for (const auto& c : channels) {
        if (quantity == "signal") zeros.assign(n, 0.0);
        const auto& v = cols.at(c);
        const auto& vt = quantity == "signal" ? zeros : cols.at("true_" + c);
        std::vector<double> y;
        double e = 0;
        std::size_t i0 = 0;
        for (std::size_t b = 0; b + block <= n; b += block) {
          if (quantity == "rate" || quantity == "signal") {
            double sum = 0;
            std::size_t m = 0;
            for (std::size_t j = b; j < b + block; ++j)
              if (std::isfinite(v[j] - vt[j])) {
                sum += v[j] - vt[j];
                ++m;
              }
            y.push_back(m ? sum / double(m) : NAN);
          } else {
            for (; i0 + 1 <= b + block / 2 && i0 + 1 < n; ++i0) {
              const double d0 = v[i0] - vt[i0], d1 = v[i0 + 1] - vt[i0 + 1];
              if (std::isfinite(d0) && std::isfinite(d1)) e += 0.5 * (t[i0 + 1] - t[i0]) * (d0 + d1);
            }
            y.push_back(e);
          }
        }
        ys.push_back(std::move(y));
        const bool signal = quantity == "signal";
        const std::string colname = (signal ? "sig_" : "err_") + std::to_string(k + 1) + "_" + c;
        header += "," + colname;
        const bool gyro = c[0] == 'g';
        const std::string unit = signal                ? signal_unit
                                 : quantity == "angle" ? "rad"
                                 : gyro                ? "rad/s"
                                                       : "m/s^2";
        yaxes.push_back(ojson{{"column", colname},
                              {"label", signal ? label + ", " + c : label + " - reference, " + c.substr(1)},
                              {"unit", unit}});
      }
    }
    std::string csv = header + "\n";
    char buf[48];
    for (std::size_t j = 0; j < xs.size(); ++j) {
      std::snprintf(buf, sizeof buf, "%.9g", xs[j]);
      csv += buf;
      for (const auto& y : ys) {
        std::snprintf(buf, sizeof buf, ",%.9g", y[j]);
        csv += std::isfinite(y[j]) ? std::string(buf) : std::string(",nan");
      }
      csv += "\n";
    }
    fs::create_directories(fs::path(run_dir) / "series");
    const std::string rel = "series/" + id + ".csv";
    write_file_atomic((fs::path(run_dir) / rel).string(), csv);
    ojson bounds = ojson::array();
    if (s.contains("bounds")) {
      for (std::size_t b = 0; b < s.at("bounds").size(); ++b) {
        const auto& bj = s.at("bounds")[b];
        const std::string bk = key + ".bounds[" + std::to_string(b) + "]";
        r.known_keys(bj, bk, {"value", "label", "unit"});
        bounds.push_back(ojson{{"value", r.finite(bj.at("value"), bk + ".value")},
                               {"label", r.string(bj.at("label"), bk + ".label")},
                               {"unit", r.string(bj.at("unit"), bk + ".unit")}});
      }
    }
    out.push_back(ojson{{"id", id},
                        {"title", s.contains("title") ? r.string(s.at("title"), key + ".title") : id},
                        {"kind", "lines"},
                        {"csv", rel},
                        {"x", ojson{{"column", "t"}, {"label", "time"}, {"unit", "s"}}},
                        {"y", yaxes},
                        {"bounds", bounds}});
  }
  return out;
}

}  // namespace imucal::host::experiment
