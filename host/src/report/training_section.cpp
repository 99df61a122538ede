// The training section (imucal.model JSON with its `training` object, interfaces.md 4, and the
// MODEL.train.csv log, 6.4): the training and validation RMSE per epoch of each output in the
// target's customary unit, never one number mixing rad/s and m/s^2:
//   gyro outputs  rad/s -> deg/h  (x 180/pi x 3600 = 206265)
//   accel outputs m/s^2 -> ug     (/ 9.80665e-6)
//   angle target  rad   -> deg
// from the log's train_rmse_<out> / validation_rmse_<out> columns; a log without them (written
// before they existed) is plotted from its combined train_rmse only when every output has the same
// unit, else the RMSE is not drawn and the page says so. The loss (z-scored, dimensionless; rad for
// the angle target) is drawn beside it.
#include <cmath>

#include "io/units.hpp"
#include "report/numbers.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

using nlohmann::json;

struct OutputUnit {
  double factor;
  std::string unit, kind;
};

OutputUnit unit_of(const std::string& out, bool angle) {
  if (angle) return {180.0 / M_PI, "deg", "angle"};
  if (!out.empty() && out[0] == 'a') return {kUgPerMPerS2, "ug", "accel"};
  return {kDegPerHourPerRadPerS, "deg/h", "gyro"};
}

std::vector<double> column(const CsvTable& t, const std::string& name) {
  std::vector<double> v;
  const int k = t.column(name);
  if (k < 0) return v;
  for (const auto& row : t.values) v.push_back(row[static_cast<std::size_t>(k)]);
  return v;
}

std::vector<double> scaled(std::vector<double> v, double f) {
  for (double& x : v) x *= f;
  return v;
}

}  // namespace

void training_section(ReportContext& c, const JsonInput* model, const CsvInput* log) {
  const std::string rel = model ? model->rel : log->rel;
  c.html.heading(2, "Training: " + rel, anchor("train", rel));
  const json& tr = model ? at(model->doc, "training") : json();
  const json& nn = model ? at(model->doc, "nn") : json();
  const bool angle = at(tr, "target") == "angle";
  std::vector<std::string> outputs;
  if (at(nn, "outputs").is_array())
    for (const json& o : at(nn, "outputs")) outputs.push_back(o);
  CsvTable t;
  if (log) t = read_csv_table(log->path);
  if (outputs.empty()) {  // a log alone: its per-output columns name the outputs
    for (const std::string& col : t.columns)
      if (col.rfind("train_rmse_", 0) == 0) outputs.push_back(col.substr(11));
  }
  std::vector<std::pair<std::string, std::string>> facts;
  if (model) facts.push_back({"model", model->rel});
  facts.push_back(
      {"training log", log ? log->rel : "not found (MODEL.train.csv beside the model, or train --log)"});
  if (tr.is_object()) {
    std::string layers;
    if (at(nn, "layers").is_array())
      for (const json& l : at(nn, "layers")) {
        const std::string type = at(l, "type").is_string() ? at(l, "type").get<std::string>() : "?";
        layers += (layers.empty() ? "" : " -> ") + type + " " +
                  (type == "lstm" ? num(at(l, "input_size")) + "->" + num(at(l, "hidden_size"))
                                  : num(at(l, "in")) + "->" + num(at(l, "out")));
      }
    std::string outs;
    for (const std::string& o : outputs) outs += (outs.empty() ? "" : ", ") + o;
    facts.push_back(
        {"network", (at(nn, "mode").is_string() ? at(nn, "mode").get<std::string>() + ": " : "") + layers});
    facts.push_back({"outputs", outs});
    facts.push_back({"optimiser / loss / target",
                     (at(tr, "optimizer").is_string() ? at(tr, "optimizer").get<std::string>() : "?") +
                         " / " + (at(tr, "loss").is_string() ? at(tr, "loss").get<std::string>() : "?") +
                         " / " + (at(tr, "target").is_string() ? at(tr, "target").get<std::string>() : "?")});
    facts.push_back(
        {"epochs (best kept)",
         num(at(tr, "epochs")) + " (" + num(at(tr, "best_epoch")) + "), stop: " +
             (at(tr, "stop_reason").is_string() ? at(tr, "stop_reason").get<std::string>() : "?")});
    const json& s = at(tr, "samples");
    facts.push_back(
        {"samples train / validation / test",
         num(at(s, "train")) + " / " + num(at(s, "validation")) + " / " + num(at(s, "test")) + " [samples]"});
  }
  c.html.facts(facts);
  if (!log) {
    c.html.paragraph("No training log found for " + rel + ": no curves per epoch to draw.", "warn");
    return;
  }
  const std::vector<double> epoch = column(t, "epoch");
  Figure fig;
  fig.columns = 3;
  fig.panel_width = 440;
  fig.panel_height = 380;
  bool per_output = !outputs.empty() && t.column("train_rmse_" + outputs.front()) >= 0;
  std::string how;
  for (const char* kind : {"gyro", "accel", "angle"}) {
    Panel p;
    int colour = 0;
    const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
    std::string unit;
    for (const std::string& o : outputs) {
      const OutputUnit u = unit_of(o, angle);
      if (u.kind != kind) continue;
      unit = u.unit;
      if (!per_output) continue;
      Curve tc, vc;
      tc.title = "train " + o;
      vc.title = "validation " + o;
      tc.colour = vc.colour = palette[colour++ % 6];
      vc.style = Curve::Style::kDashed;
      tc.x = vc.x = epoch;
      tc.y = scaled(column(t, "train_rmse_" + o), u.factor);
      vc.y = scaled(column(t, "validation_rmse_" + o), u.factor);
      p.curves.push_back(tc);
      p.curves.push_back(vc);
    }
    if (unit.empty()) continue;
    if (!per_output) {
      bool one_unit = true;
      for (const std::string& o : outputs) one_unit = one_unit && unit_of(o, angle).kind == kind;
      if (!one_unit) continue;
      const double f = unit_of(outputs.front(), angle).factor;
      Curve tc, vc;
      tc.title = "train (all outputs)";
      vc.title = "validation (all outputs)";
      vc.style = Curve::Style::kDashed;
      tc.x = vc.x = epoch;
      tc.y = scaled(column(t, "train_rmse"), f);
      vc.y = scaled(column(t, "validation_rmse"), f);
      p.curves.push_back(tc);
      p.curves.push_back(vc);
    }
    p.title = std::string(kind) + " outputs: RMSE per epoch";
    p.x_label = "epoch";
    p.y_label = "RMSE [" + unit + "]";
    p.log_y = true;
    if (at(tr, "best_epoch").is_number())
      p.notes.push_back("best epoch " + num(at(tr, "best_epoch")) + " (kept)");
    fig.panels.push_back(p);
  }
  Panel loss;
  loss.title = "loss per epoch";
  loss.x_label = "epoch";
  loss.y_label = angle ? "loss [rad]" : "loss [1, z-scored outputs]";
  loss.log_y = true;
  Curve tl, vl;
  tl.title = "train";
  vl.title = "validation";
  vl.style = Curve::Style::kDashed;
  tl.x = vl.x = epoch;
  tl.y = column(t, "train_loss");
  vl.y = column(t, "validation_loss");
  loss.curves = {tl, vl};
  fig.panels.push_back(loss);
  if (!per_output && !outputs.empty()) {
    bool mixed = false;
    for (const std::string& o : outputs)
      mixed = mixed || unit_of(o, angle).kind != unit_of(outputs.front(), angle).kind;
    c.html.paragraph(
        mixed ? "This log has no per-output RMSE columns (written before they existed) and its outputs "
                "mix gyro and accel: its train_rmse mixes rad/s and m/s^2, so no RMSE is drawn. Retrain "
                "with this imucal for train_rmse_<output> columns."
              : "This log has no per-output RMSE columns (written before they existed): the RMSE drawn "
                "is the combined one over the outputs, which share one unit.",
        "warn");
  }
  c.figure(
      fig, "train", "training curves of " + rel,
      "Training (solid) and validation (dashed) RMSE per epoch of each output, converted from the log's SI "
      "columns (train_rmse_<output>, validation_rmse_<output>: rad/s, m/s^2, rad) to deg/h (x 206264.8), ug "
      "(/ 9.80665e-6) and deg; the loss in the network's z-scored units (rad for the angle target). Adam's "
      "training values are the epoch's mini-batch averages with dropout; validation is a full pass without. "
      "Source: " +
          log->rel + ".");
}

}  // namespace imucal::host::report
