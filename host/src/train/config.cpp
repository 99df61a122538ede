#include "train/config.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "io/units.hpp"
#include "model/activation_names.hpp"

namespace imucal::host::train {
namespace {

using nlohmann::json;

Activation activation(const JsonReader& r, const json& j, const std::string& key) {
  const std::string a = r.string(j, key);
  if (const std::optional<Activation> act = activation_from_name(a)) return *act;
  r.fail(key, "= '" + a + "' (expected " + activation_names_text() + ")");
}

// "data": the recordings and how to read them (docs/training.md), through the one reader.
void parse_data(const JsonReader& r, const json& d, TrainConfig& c) {
  r.known_keys(d, "data",
               {"train", "format", "gyro_units", "accel_units", "gyro_counts_per_deg_s", "accel_counts_per_g",
                "rate_hz", "column_names"});
  if (d.contains("format")) c.format = r.string(d["format"], "data.format");
  const std::vector<std::string> formats = readers::format_names();
  if (std::find(formats.begin(), formats.end(), c.format) == formats.end())
    r.fail("data.format", "= '" + c.format + "' (expected " + readers::format_names_text() + ")");
  if (!d.contains("train")) r.fail("data.train", "is required");
  const json& tr = d["train"];
  if (c.format == "imutk") {
    const json list = tr.is_array() ? tr : json::array({tr});
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "data.train[" + std::to_string(i) + "]";
      r.known_keys(list[i], key, {"acc", "gyro"});
      if (!list[i].contains("acc") || !list[i].contains("gyro"))
        r.fail(key, "needs \"acc\" and \"gyro\" files (imutk)");
      c.imutk_files.emplace_back(r.string(list[i]["acc"], key + ".acc"),
                                 r.string(list[i]["gyro"], key + ".gyro"));
    }
    if (c.imutk_files.empty()) r.fail("data.train", "names no recordings");
  } else {
    c.train_files =
        tr.is_string() ? std::vector<std::string>{tr.get<std::string>()} : r.strings(tr, "data.train");
  }
  if (d.contains("gyro_units")) {
    const std::string u = r.string(d["gyro_units"], "data.gyro_units");
    const std::optional<GyroUnit> g = gyro_unit_from_name(u);
    if (!g) r.fail("data.gyro_units", "= '" + u + "' (expected " + gyro_unit_names_text() + ")");
    c.read.units.gyro = *g;
  }
  if (d.contains("accel_units")) {
    const std::string u = r.string(d["accel_units"], "data.accel_units");
    const std::optional<AccelUnit> a = accel_unit_from_name(u);
    if (!a) r.fail("data.accel_units", "= '" + u + "' (expected " + accel_unit_names_text() + ")");
    c.read.units.accel = *a;
  }
  if (d.contains("gyro_counts_per_deg_s"))
    c.read.units.gyro_counts_per_deg_s = r.positive(d["gyro_counts_per_deg_s"], "data.gyro_counts_per_deg_s");
  if (d.contains("accel_counts_per_g"))
    c.read.units.accel_counts_per_g = r.positive(d["accel_counts_per_g"], "data.accel_counts_per_g");
  if (d.contains("rate_hz")) {  // for recordings without t (a file's own t is kept)
    c.read.rate_hz = r.positive(d["rate_hz"], "data.rate_hz");
    c.read.rate_for_untimed_only = true;
  }
  if (d.contains("column_names")) c.read.column_names = r.strings(d["column_names"], "data.column_names");
}

}  // namespace

TrainConfig parse_train_config(const json& j, const std::string& src) {
  TrainConfig c;
  c.source = src;
  c.base_dir = std::filesystem::path(src).parent_path().string();
  const JsonReader r(src);
  r.known_keys(j, "", {"data", "calibration", "target", "model", "training"});
  if (!j.contains("data")) r.fail("data", "is required");
  const json& d = j["data"];
  parse_data(r, d, c);
  if (j.contains("calibration")) c.calibration = r.string(j["calibration"], "calibration");

  if (!j.contains("target")) r.fail("target", "is required");
  const json& t = j["target"];
  r.known_keys(t, "target", {"kind", "columns", "column", "axis", "mask", "still_threshold", "mask_margin"});
  const std::string kind = t.contains("kind") ? r.string(t["kind"], "target.kind") : "rate";
  if (kind == "rate") {
    c.target = TargetKind::kRate;
    if (!t.contains("columns")) r.fail("target.columns", "is required for kind 'rate'");
    c.target_columns = r.strings(t["columns"], "target.columns");
  } else if (kind == "angle") {
    c.target = TargetKind::kAngle;
    if (t.contains("column")) c.angle_column = r.string(t["column"], "target.column");
    if (t.contains("axis")) c.angle_axis = r.string(t["axis"], "target.axis");
    if (t.contains("mask")) c.mask = r.string(t["mask"], "target.mask");
    if (c.mask != "auto" && c.mask != "label" && c.mask != "still" && c.mask != "none") {
      r.fail("target.mask", "= '" + c.mask + "' (expected auto, label, still, none)");
    }
    if (t.contains("still_threshold"))
      c.still_threshold = r.number_in(t["still_threshold"], "target.still_threshold", 0, 1e3);
    if (t.contains("mask_margin"))
      c.mask_margin = r.integer_in(t["mask_margin"], "target.mask_margin", 0, 1000000);
  } else {
    r.fail("target.kind", "= '" + kind + "' (expected rate or angle)");
  }

  if (!j.contains("model")) r.fail("model", "is required");
  const json& m = j["model"];
  r.known_keys(m, "model", {"inputs", "outputs", "mode", "layers"});
  if (!m.contains("inputs")) r.fail("model.inputs", "is required");
  if (!m.contains("outputs")) r.fail("model.outputs", "is required");
  c.inputs = r.strings(m["inputs"], "model.inputs");
  c.outputs = r.strings(m["outputs"], "model.outputs");
  const std::string mode = m.contains("mode") ? r.string(m["mode"], "model.mode") : "residual";
  if (mode == "residual")
    c.mode = NnMode::kResidual;
  else if (mode == "replace")
    c.mode = NnMode::kReplace;
  else
    r.fail("model.mode", "= '" + mode + "' (expected residual or replace)");
  if (!m.contains("layers") || !m["layers"].is_array() || m["layers"].empty())
    r.fail("model.layers", "must be a non-empty array");
  for (std::size_t l = 0; l < m["layers"].size(); ++l) {
    const json& L = m["layers"][l];
    const std::string key = "model.layers[" + std::to_string(l) + "]";
    r.known_keys(L, key, {"type", "out", "hidden_size", "activation", "dropout"});
    LayerConfig lc;
    const std::string type = L.contains("type") ? r.string(L["type"], key + ".type") : "";
    if (type == "dense") {
      lc.type = LayerType::kDense;
      if (!L.contains("out")) r.fail(key + ".out", "is required");
      lc.size = r.integer_in(L["out"], key + ".out", 1, 100000);
      if (L.contains("activation")) lc.activation = activation(r, L["activation"], key + ".activation");
      if (L.contains("hidden_size")) r.fail(key + ".hidden_size", "belongs to lstm layers");
    } else if (type == "lstm") {
      lc.type = LayerType::kLstm;
      if (!L.contains("hidden_size")) r.fail(key + ".hidden_size", "is required");
      lc.size = r.integer_in(L["hidden_size"], key + ".hidden_size", 1, 100000);
      if (L.contains("activation") || L.contains("out"))
        r.fail(key, "an lstm layer takes hidden_size (and dropout) only");
    } else {
      r.fail(key + ".type", "= '" + type + "' (expected dense or lstm)");
    }
    if (L.contains("dropout")) lc.dropout = r.number_in(L["dropout"], key + ".dropout", 0, 0.95);
    c.layers.push_back(lc);
  }
  if (c.layers.back().size != static_cast<int>(c.outputs.size())) {
    r.fail("model.layers", "the last layer gives " + std::to_string(c.layers.back().size) +
                               " values but model.outputs names " + std::to_string(c.outputs.size()));
  }
  if (c.target == TargetKind::kRate && c.target_columns.size() != c.outputs.size()) {
    r.fail("target.columns", "names " + std::to_string(c.target_columns.size()) + " columns for " +
                                 std::to_string(c.outputs.size()) + " outputs");
  }
  if (c.target == TargetKind::kAngle && (c.outputs.size() != 1 || c.outputs[0] != c.angle_axis)) {
    r.fail("model.outputs", "must be [\"" + c.angle_axis +
                                "\"] for the angle target (the axis whose integral is the heading)");
  }

  const json tr = j.value("training", json::object());
  r.known_keys(tr, "training",
               {"optimizer",
                "max_epochs",
                "mini_batch_size",
                "sequence_length",
                "initial_learn_rate",
                "learn_rate_schedule",
                "learn_rate_drop_factor",
                "learn_rate_drop_period",
                "dropout",
                "loss",
                "split",
                "split_blocks",
                "validation_patience",
                "seed",
                "init_from",
                "shuffle",
                "stateful",
                "l2_regularization",
                "gradient_threshold",
                "warmup",
                "mu",
                "mu_dec",
                "mu_inc",
                "mu_max",
                "log",
                "rate_hz",
                "sample_stride"});
  if (tr.contains("optimizer")) {
    const std::string o = r.string(tr["optimizer"], "training.optimizer");
    if (o == "adam")
      c.optimizer = Optimizer::kAdam;
    else if (o == "lm" || o == "levenberg-marquardt" || o == "trainlm")
      c.optimizer = Optimizer::kLm;
    else
      r.fail("training.optimizer", "= '" + o + "' (expected adam or lm)");
  }
  if (tr.contains("max_epochs"))
    c.max_epochs = r.integer_in(tr["max_epochs"], "training.max_epochs", 1, 100000000);
  if (tr.contains("mini_batch_size"))
    c.mini_batch_size = r.integer_in(tr["mini_batch_size"], "training.mini_batch_size", 1, 100000000);
  if (tr.contains("sequence_length"))
    c.sequence_length = r.integer_in(tr["sequence_length"], "training.sequence_length", 1, 100000000);
  if (tr.contains("initial_learn_rate"))
    c.initial_learn_rate = r.number_in(tr["initial_learn_rate"], "training.initial_learn_rate", 1e-12, 10);
  if (tr.contains("learn_rate_schedule")) {
    const std::string s = r.string(tr["learn_rate_schedule"], "training.learn_rate_schedule");
    if (s == "piecewise")
      c.piecewise = true;
    else if (s != "none")
      r.fail("training.learn_rate_schedule", "= '" + s + "' (expected none or piecewise)");
  }
  if (tr.contains("learn_rate_drop_factor"))
    c.learn_rate_drop_factor =
        r.number_in(tr["learn_rate_drop_factor"], "training.learn_rate_drop_factor", 0, 1);
  if (tr.contains("learn_rate_drop_period"))
    c.learn_rate_drop_period =
        r.integer_in(tr["learn_rate_drop_period"], "training.learn_rate_drop_period", 1, 100000000);
  if (tr.contains("dropout")) c.dropout = r.number_in(tr["dropout"], "training.dropout", 0, 0.95);
  if (tr.contains("loss")) {
    try {
      c.loss = parse_loss(r.string(tr["loss"], "training.loss"));
    } catch (const InputError& e) {
      r.fail("training.loss", e.what());
    }
  }
  if (tr.contains("split")) {
    const json& s = tr["split"];
    if (!s.is_array() || s.empty() || s.size() > 3)
      r.fail("training.split", "must be [train], [train, validation] or [train, validation, test]");
    c.split.clear();
    double sum = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      c.split.push_back(r.number_in(s[k], "training.split", 0, 1));
      sum += c.split.back();
    }
    if (std::abs(sum - 1.0) > 1e-9 || c.split[0] <= 0)
      r.fail("training.split", "fractions must be positive and sum to 1");
  }
  if (tr.contains("split_blocks"))
    c.split_blocks = r.integer_in(tr["split_blocks"], "training.split_blocks", 1, 1000000);
  if (tr.contains("validation_patience"))
    c.validation_patience =
        r.integer_in(tr["validation_patience"], "training.validation_patience", 0, 100000000);
  if (tr.contains("seed")) {
    if (!tr["seed"].is_number_unsigned() &&
        !(tr["seed"].is_number_integer() && tr["seed"].get<long long>() >= 0))
      r.fail("training.seed", "must be a non-negative integer");
    c.seed = tr["seed"].get<std::uint64_t>();
  }
  if (tr.contains("init_from")) c.init_from = r.string(tr["init_from"], "training.init_from");
  if (tr.contains("shuffle")) c.shuffle = r.boolean(tr["shuffle"], "training.shuffle");
  if (tr.contains("stateful")) c.stateful = r.boolean(tr["stateful"], "training.stateful");
  if (tr.contains("l2_regularization"))
    c.l2_regularization = r.number_in(tr["l2_regularization"], "training.l2_regularization", 0, 1e6);
  if (tr.contains("gradient_threshold"))
    c.gradient_threshold = r.number_in(tr["gradient_threshold"], "training.gradient_threshold", 0, 1e300);
  if (tr.contains("warmup")) c.warmup = r.integer_in(tr["warmup"], "training.warmup", 0, 100000000);
  if (tr.contains("mu")) c.mu = r.number_in(tr["mu"], "training.mu", 1e-20, 1e20);
  if (tr.contains("mu_dec")) c.mu_dec = r.number_in(tr["mu_dec"], "training.mu_dec", 1e-6, 1);
  if (tr.contains("mu_inc")) c.mu_inc = r.number_in(tr["mu_inc"], "training.mu_inc", 1, 1e6);
  if (tr.contains("mu_max")) c.mu_max = r.number_in(tr["mu_max"], "training.mu_max", 1e-20, 1e300);
  if (tr.contains("log")) c.log = r.string(tr["log"], "training.log");
  if (tr.contains("rate_hz")) c.rate_hz = r.number_in(tr["rate_hz"], "training.rate_hz", 1e-6, 1e9);
  if (tr.contains("sample_stride"))
    c.sample_stride = r.integer_in(tr["sample_stride"], "training.sample_stride", 1, 1000000);
  if (c.sample_stride > 1) {
    bool dense_only = c.target == TargetKind::kRate;
    for (const auto& l : c.layers) dense_only = dense_only && l.type == LayerType::kDense;
    if (!dense_only) {
      r.fail("training.sample_stride",
             "thins the samples of a dense-only network with a rate target; an LSTM or the "
             "angle target needs every sample (the state and the integral run over them)");
    }
  }
  if (c.optimizer == Optimizer::kLm) {
    for (const auto& l : c.layers) {
      if (l.type == LayerType::kLstm)
        r.fail("training.optimizer", "lm trains feed-forward (dense-only) networks; use adam for lstm");
    }
  }
  return c;
}

TrainConfig read_train_config(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  return parse_train_config(j, path);
}

std::string resolve_path(const TrainConfig& c, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || c.base_dir.empty()) return path;
  return (std::filesystem::path(c.base_dir) / p).string();
}

}  // namespace imucal::host::train
