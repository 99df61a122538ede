// Tables from the steps' outputs (summary.hpp). Units: deg/h = rad/s * 180/pi * 3600,
// ug = m/s^2 / 9.80665e-6, % = (M_ii - 1) * 100, deg = rad * 180/pi.
#include "experiment/summary.hpp"

#include <cmath>
#include <filesystem>

#include "experiment/csv_columns.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"

namespace imucal::host::experiment {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegH = 180.0 / kPi * 3600.0;
constexpr double kUg = 1.0 / 9.80665e-6;

nlohmann::json load(const std::string& dir, const std::string& rel) {
  const std::string p = (fs::path(dir) / rel).string();
  try {
    return nlohmann::json::parse(read_file(p));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(rel + ": not valid JSON: " + e.what());
  }
}

ojson col(const std::string& name, const std::string& unit) { return ojson{{"name", name}, {"unit", unit}}; }

ojson num_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& file) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(file + ": no '" + key + "' (expected from the step that wrote it)");
  return j.at(key);
}

ojson table(const std::string& id, const std::string& title, ojson columns, ojson rows,
            const std::string& note) {
  return ojson{{"id", id},
               {"title", title},
               {"columns", std::move(columns)},
               {"rows", std::move(rows)},
               {"note", note}};
}

std::string str_or(const JsonReader& r, const nlohmann::json& j, const std::string& key, const std::string& k,
                   const std::string& dflt) {
  return j.contains(k) ? r.string(j.at(k), key + "." + k) : dflt;
}

// ---- calibration ---------------------------------------------------------------------------
void calibration_tables(const JsonReader& r, const nlohmann::json& s, const std::string& key,
                        const std::string& dir, ojson& out) {
  r.known_keys(s, key,
               {"kind", "id", "title", "truth", "estimate", "estimate_name", "second", "second_name",
                "thesis", "note"});
  const std::string tf = r.string(s.at("truth"), key + ".truth"),
                    ef = r.string(s.at("estimate"), key + ".estimate");
  const nlohmann::json truth = load(dir, tf), est = load(dir, ef);
  nlohmann::json second;
  std::string sf;
  if (s.contains("second")) {
    sf = r.string(s.at("second"), key + ".second");
    second = load(dir, sf);
  }
  const nlohmann::json thesis = s.contains("thesis") ? s.at("thesis") : nlohmann::json::object();
  r.known_keys(thesis, key + ".thesis",
               {"gyro_bias_deg_h", "accel_bias_ug", "gyro_scale_percent", "accel_scale_percent"});
  const std::string id = str_or(r, s, key, "id", "calibration");
  const std::string title = str_or(r, s, key, "title", "calibration against the truth");
  const std::string en = str_or(r, s, key, "estimate_name", "estimate");
  const std::string sn = str_or(r, s, key, "second_name", "second estimate");
  const std::string note = str_or(r, s, key, "note", "");
  auto sigma_of = [&](const std::string& sensor, bool bias, int i) -> double {
    const auto& q = est.contains("quality") ? est.at("quality") : nlohmann::json();
    if (!q.is_object() || !q.contains(sensor) || !q.at(sensor).contains("sigma")) return NAN;
    const auto& sg = q.at(sensor).at("sigma");
    const double v = bias ? sg.at("bias").at(i).get<double>() : sg.at("matrix").at(i).at(i).get<double>();
    return v > 0 ? v : NAN;  // 0 = not estimated
  };
  auto value = [&](const nlohmann::json& c, const std::string& file, const std::string& sensor, bool bias,
                   int i) {
    const auto& sj = at(c, sensor, file);
    return bias ? at(sj, "bias", file).at(i).get<double>()
                : at(sj, "matrix", file).at(i).at(i).get<double>() - 1.0;
  };
  auto second_value = [&](const std::string& sensor, bool bias, int i) -> double {
    if (second.is_null()) return NAN;
    const double v = value(second, sf, sensor, bias, i);
    // six-position leaves the gyro scale at identity when no rotations were recorded: not estimated
    if (!bias && v == 0.0) return NAN;
    return v;
  };
  const char* axes[3] = {"x", "y", "z"};
  struct Block {
    std::string sensor, what, unit, thesis_key;
    bool bias;
    double factor;
  };
  const std::vector<Block> blocks = {{"gyro", "bias", "deg/h", "gyro_bias_deg_h", true, kDegH},
                                     {"accel", "bias", "ug", "accel_bias_ug", true, kUg},
                                     {"gyro", "scale factor", "%", "gyro_scale_percent", false, 100.0},
                                     {"accel", "scale factor", "%", "accel_scale_percent", false, 100.0}};
  const std::vector<std::pair<std::string, std::vector<int>>> groups = {
      {"gyro_bias", {0}}, {"accel_bias", {1}}, {"scale", {2, 3}}};
  for (const auto& g : groups) {
    const std::string unit = blocks[std::size_t(g.second[0])].unit;
    ojson columns = ojson::array({col("quantity", ""), col("truth", unit), col(en, unit), col("error", unit),
                                  col("1-sigma", unit), col("|error| / sigma", "")});
    if (!second.is_null()) columns.push_back(col(sn, unit));
    columns.push_back(col("thesis", unit));
    ojson rows = ojson::array();
    for (int b : g.second) {
      const Block& bl = blocks[std::size_t(b)];
      for (int i = 0; i < 3; ++i) {
        const double t = value(truth, tf, bl.sensor, bl.bias, i) * bl.factor;
        const double e = value(est, ef, bl.sensor, bl.bias, i) * bl.factor;
        const double sg = sigma_of(bl.sensor, bl.bias, i) * bl.factor;
        ojson row = ojson::array({bl.sensor + " " + axes[i] + " " + bl.what, t, e, e - t, num_or_null(sg),
                                  num_or_null(std::fabs(e - t) / sg)});
        if (!second.is_null()) row.push_back(num_or_null(second_value(bl.sensor, bl.bias, i) * bl.factor));
        // The thesis gives one magnitude per quantity; shown with the truth's sign.
        if (thesis.contains(bl.thesis_key))
          row.push_back(
              std::copysign(r.finite(thesis.at(bl.thesis_key), key + ".thesis." + bl.thesis_key), t));
        else
          row.push_back(nullptr);
        rows.push_back(std::move(row));
      }
    }
    const std::string gt = g.first == "scale"       ? "scale factor (M_ii - 1)"
                           : g.first == "gyro_bias" ? "gyro bias"
                                                    : "accel bias";
    out.push_back(table(id + "_" + g.first, title + ": " + gt, std::move(columns), std::move(rows), note));
  }
}

// ---- evaluation ----------------------------------------------------------------------------
double metric_of(const nlohmann::json& row, const std::string& sensor, const std::string& axis,
                 const std::string& metric, const std::string& file) {
  const auto& s = at(row, sensor, file);
  const auto& a = at(s, axis, file);
  const std::string k = metric + (sensor == "gyro" ? "_deg_h" : "_ug");
  const auto& v = at(a, k, file);
  return v.is_number() ? v.get<double>() : NAN;
}

void evaluation_table(const JsonReader& r, const nlohmann::json& s, const std::string& key,
                      const std::string& dir, ojson& out) {
  r.known_keys(s, key, {"kind", "id", "title", "sensor", "axis", "metric", "rows", "columns", "note"});
  const std::string sensor = str_or(r, s, key, "sensor", "gyro");
  if (sensor != "gyro" && sensor != "accel") r.fail(key + ".sensor", "must be gyro or accel");
  const std::string axis = str_or(r, s, key, "axis", "all");
  const std::string metric = str_or(r, s, key, "metric", "rms_window");
  if (metric != "rms_window" && metric != "rms" && metric != "mean")
    r.fail(key + ".metric", "must be rms_window, rms or mean");
  const std::string unit = sensor == "gyro" ? "deg/h" : "ug";
  ojson columns = ojson::array({col("test", "")});
  const auto& cs = s.at("columns");
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const std::string ck = key + ".columns[" + std::to_string(c) + "]";
    r.known_keys(cs[c], ck, {"name", "model", "best_of"});
    columns.push_back(col(r.string(cs[c].at("name"), ck + ".name"), unit));
    if (cs[c].contains("best_of"))
      columns.push_back(col(r.string(cs[c].at("name"), ck + ".name") + ": method", ""));
  }
  ojson rows = ojson::array();
  const auto& rs = s.at("rows");
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::string rk = key + ".rows[" + std::to_string(i) + "]";
    r.known_keys(rs[i], rk, {"label", "eval", "test"});
    const std::string ef = r.string(rs[i].at("eval"), rk + ".eval");
    const nlohmann::json ev = load(dir, ef);
    const auto& tests = at(ev, "tests", ef);
    const int ti = rs[i].contains("test") ? r.integer_in(rs[i].at("test"), rk + ".test", 0, 1000) : 0;
    if (std::size_t(ti) >= tests.size())
      throw InputError(ef + ": has " + std::to_string(tests.size()) + " tests, the summary wants test " +
                       std::to_string(ti));
    const auto& mrows = at(tests[std::size_t(ti)], "rows", ef);
    auto find = [&](const std::string& name) -> const nlohmann::json& {
      for (const auto& m : mrows)
        if (m.value("name", "") == name) return m;
      std::string have;
      for (const auto& m : mrows) have += (have.empty() ? "" : ", ") + m.value("name", "");
      throw InputError(ef + ": no row '" + name + "' (rows: " + have + ")");
    };
    ojson row = ojson::array({r.string(rs[i].at("label"), rk + ".label")});
    for (std::size_t c = 0; c < cs.size(); ++c) {
      if (cs[c].contains("best_of")) {
        double best = NAN;
        std::string who;
        for (const auto& n : r.strings(cs[c].at("best_of"), key + ".columns.best_of")) {
          const double v = metric_of(find(n), sensor, axis, metric, ef);
          if (std::isfinite(v) && (!std::isfinite(best) || std::fabs(v) < std::fabs(best))) {
            best = v;
            who = n;
          }
        }
        row.push_back(num_or_null(best));
        row.push_back(who);
      } else {
        row.push_back(num_or_null(
            metric_of(find(r.string(cs[c].at("model"), key + ".columns.model")), sensor, axis, metric, ef)));
      }
    }
    rows.push_back(std::move(row));
  }
  std::string note = str_or(r, s, key, "note", "");
  note += std::string(note.empty() ? "" : " ") + "Values: " + metric + " of the " + sensor + " error (" +
          axis + " axes), " + unit +
          (metric == "rms_window" ? ", RMS of the error's means over the evaluation window" : "") + ".";
  out.push_back(table(str_or(r, s, key, "id", "evaluation"), str_or(r, s, key, "title", "evaluation"),
                      std::move(columns), std::move(rows), note));
}

// ---- angle ---------------------------------------------------------------------------------
double angle_metric(const std::string& dir, const std::string& rel, const std::string& axis,
                    const std::string& metric) {
  const std::string g = "g" + axis, tg = "true_g" + axis;
  const Columns c = read_columns((fs::path(dir) / rel).string(), {"t", g, tg});
  const auto &t = c.at("t"), &w = c.at(g), &wt = c.at(tg);
  double e = 0, sum2 = 0, mx = 0;
  std::size_t n = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double d0 = w[i - 1] - wt[i - 1], d1 = w[i] - wt[i];
    if (!std::isfinite(d0) || !std::isfinite(d1)) continue;
    e += 0.5 * (t[i] - t[i - 1]) * (d0 + d1);
    sum2 += e * e;
    mx = std::max(mx, std::fabs(e));
    ++n;
  }
  if (n == 0) throw InputError(rel + ": no finite samples to integrate");
  const double deg = 180.0 / kPi;
  if (metric == "final") return std::fabs(e) * deg;
  if (metric == "max") return mx * deg;
  return std::sqrt(sum2 / double(n)) * deg;
}

void angle_table(const JsonReader& r, const nlohmann::json& s, const std::string& key, const std::string& dir,
                 ojson& out) {
  r.known_keys(s, key, {"kind", "id", "title", "axis", "metric", "rows", "columns", "note"});
  const std::string axis = str_or(r, s, key, "axis", "z");
  if (axis != "x" && axis != "y" && axis != "z") r.fail(key + ".axis", "must be x, y or z");
  const std::string metric = str_or(r, s, key, "metric", "rms");
  if (metric != "rms" && metric != "final" && metric != "max")
    r.fail(key + ".metric", "must be rms, final or max");
  ojson columns = ojson::array({col("trajectory", "")});
  const auto names = r.strings(s.at("columns"), key + ".columns");
  for (const auto& n : names) columns.push_back(col(n, "deg"));
  ojson rows = ojson::array();
  const auto& rs = s.at("rows");
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::string rk = key + ".rows[" + std::to_string(i) + "]";
    r.known_keys(rs[i], rk, {"label", "files"});
    const auto files = r.strings(rs[i].at("files"), rk + ".files");
    if (files.size() != names.size())
      r.fail(rk + ".files", "needs one file per column (" + std::to_string(names.size()) + ")");
    ojson row = ojson::array({r.string(rs[i].at("label"), rk + ".label")});
    for (const auto& f : files) row.push_back(num_or_null(angle_metric(dir, f, axis, metric)));
    rows.push_back(std::move(row));
  }
  std::string note = str_or(r, s, key, "note", "");
  note += std::string(note.empty() ? "" : " ") + "Values: " + metric + " over time of the integrated " +
          axis + "-rate error e(t) = int (w - w_true) dt, aligned at the first sample, deg.";
  out.push_back(table(str_or(r, s, key, "id", "angle"), str_or(r, s, key, "title", "integrated angle error"),
                      std::move(columns), std::move(rows), note));
}

// ---- training ------------------------------------------------------------------------------
void training_table(const JsonReader& r, const nlohmann::json& s, const std::string& key,
                    const std::string& dir, ojson& out) {
  r.known_keys(s, key, {"kind", "id", "title", "models", "note"});
  ojson rows = ojson::array();
  std::string unit;
  const auto& ms = s.at("models");
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const std::string mk = key + ".models[" + std::to_string(i) + "]";
    r.known_keys(ms[i], mk, {"label", "model"});
    const std::string mf = r.string(ms[i].at("model"), mk + ".model");
    const nlohmann::json m = load(dir, mf);
    const auto& t = at(m, "training", mf);
    // The RMSE's unit from what the network outputs: rad (angle target), rad/s, m/s^2, or both.
    std::string u = t.value("target", "rate") == "angle" ? "rad" : "";
    if (u.empty() && m.contains("nn") && m.at("nn").is_object()) {
      bool g = false, a = false;
      for (const auto& o : m.at("nn").value("outputs", nlohmann::json::array()))
        (o.get<std::string>()[0] == 'g' ? g : a) = true;
      u = g && a ? "rad/s | m/s^2" : g ? "rad/s" : "m/s^2";
    }
    if (unit.empty()) unit = u;
    if (u != unit)
      throw InputError(mf + ": RMSE in " + u + ", the table's other models in " + unit +
                       ": put it in its own table");
    auto n = [&](const char* k) {
      return t.contains(k) && t.at(k).is_number() ? ojson(t.at(k).get<double>()) : ojson(nullptr);
    };
    const auto& sm = t.contains("samples") ? t.at("samples") : nlohmann::json::object();
    auto c = [&](const char* k) { return sm.contains(k) ? ojson(sm.at(k).get<double>()) : ojson(nullptr); };
    rows.push_back(
        ojson::array({r.string(ms[i].at("label"), mk + ".label"), t.value("optimizer", ""), n("epochs"),
                      n("best_epoch"), t.value("stop_reason", ""), c("train"), c("validation"), c("test"),
                      n("final_train_rmse"), n("validation_rmse"), n("test_rmse")}));
  }
  ojson columns =
      ojson::array({col("model", ""), col("optimizer", ""), col("epochs", ""), col("best epoch", ""),
                    col("stop reason", ""), col("train samples", ""), col("validation samples", ""),
                    col("test samples", ""), col("train RMSE", unit), col("validation RMSE", unit),
                    col("test RMSE", unit)});
  out.push_back(table(str_or(r, s, key, "id", "training"), str_or(r, s, key, "title", "training"),
                      std::move(columns), std::move(rows), str_or(r, s, key, "note", "")));
}

// ---- options -------------------------------------------------------------------------------
void options_table(const JsonReader& r, const nlohmann::json& s, const std::string& key,
                   const std::string& dir, ojson& out) {
  r.known_keys(s, key, {"kind", "id", "title", "configs", "rows", "note"});
  const auto configs = r.strings(s.at("configs"), key + ".configs");
  std::vector<nlohmann::json> docs;
  for (const auto& c : configs) docs.push_back(load(dir, c));
  ojson columns = ojson::array({col("training option", ""), col("thesis", "")});
  for (const auto& c : configs) columns.push_back(col(fs::path(c).stem().string(), ""));
  ojson rows = ojson::array();
  const auto& rs = s.at("rows");
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::string rk = key + ".rows[" + std::to_string(i) + "]";
    r.known_keys(rs[i], rk, {"option", "thesis", "key"});
    const auto& th = rs[i].at("thesis");
    if (!th.is_number() && !th.is_string() && !th.is_null())
      r.fail(rk + ".thesis", "must be a number, a string or null");
    ojson row = ojson::array({r.string(rs[i].at("option"), rk + ".option"), ojson(th)});
    const std::string path = rs[i].contains("key") ? r.string(rs[i].at("key"), rk + ".key") : "";
    for (const auto& d : docs) {
      const nlohmann::json* p = &d;
      std::size_t a = 0;
      while (!path.empty() && p) {
        const std::size_t b = path.find('.', a);
        const std::string part = path.substr(a, b == std::string::npos ? std::string::npos : b - a);
        const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
        if (p->is_array() && index)
          p = std::stoul(part) < p->size() ? &p->at(std::stoul(part)) : nullptr;
        else
          p = (p->is_object() && p->contains(part)) ? &p->at(part) : nullptr;
        if (b == std::string::npos) break;
        a = b + 1;
      }
      // A cell is a number, a string or null: lists and flags are shown as their JSON text.
      if (path.empty() || !p)
        row.push_back(nullptr);
      else if (p->is_number() || p->is_string())
        row.push_back(ojson(*p));
      else
        row.push_back(p->dump());
    }
    rows.push_back(std::move(row));
  }
  std::string note = str_or(r, s, key, "note", "");
  note +=
      std::string(note.empty() ? "" : " ") +
      "null: not set in the config (the trainer's default, docs/training.md) or no such option in imucal.";
  out.push_back(table(str_or(r, s, key, "id", "options"), str_or(r, s, key, "title", "training options"),
                      std::move(columns), std::move(rows), note));
}

}  // namespace

ojson build_tables(const nlohmann::json& specs, const std::string& run_dir, const std::string& source) {
  JsonReader r(source);
  ojson out = ojson::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string key = "tables[" + std::to_string(i) + "]";
    const auto& s = specs[i];
    r.object(s, key);
    const std::string kind = r.string(s.at("kind"), key + ".kind");
    if (kind == "calibration")
      calibration_tables(r, s, key, run_dir, out);
    else if (kind == "evaluation")
      evaluation_table(r, s, key, run_dir, out);
    else if (kind == "angle")
      angle_table(r, s, key, run_dir, out);
    else if (kind == "training")
      training_table(r, s, key, run_dir, out);
    else if (kind == "options")
      options_table(r, s, key, run_dir, out);
    else
      r.fail(key + ".kind",
             "'" + kind + "' is not a table kind (calibration, evaluation, angle, training, options)");
  }
  return out;
}

}  // namespace imucal::host::experiment
