// The experiment section (imucal.experiment v1, /docs/experiments.md and docs/reports.md): its
// title, thesis section and reference, description, the scale note (a run scaled down from the
// thesis's size says so first), its tables (units in the column headers), its declared figures
// (kind "lines": the y columns of figures[].csv against its x column; a bound listed without its
// negative is drawn at +-value, the thesis's bias bounds being symmetric), and the steps with their commands
// and links to their logs (copied beside the page, so the report keeps working when moved).
#include <algorithm>
#include <cmath>

#include "report/numbers.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string str(const json& j, const std::string& key, const std::string& fallback = "") {
  const json& v = at(j, key);
  return v.is_string() ? v.get<std::string>() : fallback;
}

std::string with_unit_label(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

// A relative path that stays inside the experiment's directory (no absolute path, no "..").
bool inside(const std::string& rel) {
  if (rel.empty() || rel[0] == '/') return false;
  for (const auto& part : fs::path(rel))
    if (part == "..") return false;
  return true;
}

}  // namespace

void experiment_section(ReportContext& c, const JsonInput& in) {
  const json& e = in.doc;
  const fs::path base = in.path.parent_path();
  c.html.heading(2, "Experiment " + str(e, "name", "?") + ": " + str(e, "title"), anchor("exp", in.rel));
  const json& scale = at(e, "scale");
  const double factor = number_or_nan(at(scale, "factor"));
  if (std::isfinite(factor) && factor != 1.0)
    c.html.paragraph(
        "Scaled down from the thesis's size by a factor " + num(factor) + " [1]: " + str(scale, "note"),
        "warn");
  c.html.facts(
      {{"thesis", "section " + str(e, "thesis_section", "?") + ", " + str(e, "thesis_reference", "-")},
       {"description", str(e, "description")},
       {"scale", num(factor) + " [1] (1 = the thesis's size): " + str(scale, "note")},
       {"command", str(e, "command")},
       {"imucal version", str(e, "imucal_version", "?")},
       {"wall time", with_unit(number_or_nan(at(e, "seconds")), "s")},
       {"file", in.rel}});
  if (at(e, "tables").is_array()) {
    for (const json& tab : at(e, "tables")) {
      std::vector<std::string> header;
      std::vector<std::string> units;
      if (at(tab, "columns").is_array())
        for (const json& col : at(tab, "columns")) {
          header.push_back(with_unit_label(str(col, "name"), str(col, "unit")));
          units.push_back(str(col, "unit"));
        }
      std::vector<std::vector<Cell>> rows;
      if (at(tab, "rows").is_array())
        for (const json& r : at(tab, "rows")) {
          std::vector<Cell> row;
          if (r.is_array())
            for (const json& cell : r) {
              if (cell.is_string())
                row.push_back(text_cell(cell.get<std::string>()));
              else if (cell.is_null())
                row.push_back(number_cell("n/a"));
              else
                row.push_back(number_cell(num(number_or_nan(cell), 5)));
            }
          rows.push_back(row);
        }
      c.html.table(header, rows, str(tab, "title", str(tab, "id")));
      if (!str(tab, "note").empty()) c.html.paragraph(str(tab, "note"), "note");
    }
  }
  if (at(e, "figures").is_array()) {
    for (const json& f : at(e, "figures")) {
      if (str(f, "kind") != "lines") {
        c.html.paragraph(
            "Figure " + str(f, "id") + ": kind '" + str(f, "kind") + "' is not drawn by this version.",
            "note");
        continue;
      }
      const std::string rel = str(f, "csv");
      if (!inside(rel) || !fs::exists(base / rel)) {
        c.html.paragraph(
            "Figure " + str(f, "id") + ": its data " + rel + " is missing from the run directory.", "warn");
        c.notes.push_back(in.rel + ": figure " + str(f, "id") + " has no data file");
        continue;
      }
      const CsvTable t = read_csv_table(base / rel);
      const json& x = at(f, "x");
      const int xc = t.column(str(x, "column"));
      Panel p;
      p.title = str(f, "title", str(f, "id"));
      p.x_label = with_unit_label(str(x, "label", str(x, "column")), str(x, "unit"));
      std::string y_unit;
      std::vector<std::string> labels;
      if (at(f, "y").is_array())
        for (const json& y : at(f, "y")) {
          const int yc = t.column(str(y, "column"));
          if (xc < 0 || yc < 0) continue;
          Curve cu;
          cu.title = with_unit_label(str(y, "label", str(y, "column")), str(y, "unit"));
          for (const auto& row : t.values) {
            cu.x.push_back(row[static_cast<std::size_t>(xc)]);
            cu.y.push_back(row[static_cast<std::size_t>(yc)]);
          }
          if (y_unit.empty()) y_unit = str(y, "unit");
          labels.push_back(str(y, "label", str(y, "column")));
          p.curves.push_back(cu);
        }
      p.y_label =
          labels.size() == 1 ? with_unit_label(labels.front(), y_unit) : with_unit_label("value", y_unit);
      if (at(f, "bounds").is_array()) {
        std::vector<double> values;
        for (const json& b : at(f, "bounds")) values.push_back(number_or_nan(at(b, "value")));
        for (const json& b : at(f, "bounds")) {
          const double v = number_or_nan(at(b, "value"));
          // A bound listed alone is drawn at +-value (the thesis's bias bounds are symmetric); one
          // listed with its negative is drawn as given, once in the legend.
          const bool pair = std::find(values.begin(), values.end(), -v) != values.end();
          if (pair && v < 0) {
            p.lines.push_back({v, "", "#d62728"});
            continue;
          }
          p.lines.push_back(
              {v, str(b, "label") + (v == 0 ? " " : " +-") + num(std::abs(v)) + " " + str(b, "unit"),
               "#d62728"});
          if (!pair && v != 0) p.lines.push_back({-v, "", "#d62728"});
        }
      }
      Figure fig;
      fig.panels.push_back(p);
      fig.panel_width = 900;
      fig.panel_height = 420;
      c.figure(fig, "exp-" + str(f, "id"), str(f, "title", str(f, "id")),
               str(f, "title", str(f, "id")) + " (figure " + str(f, "id") + " of experiment " +
                   str(e, "name") + "; data " + rel + ").");
    }
  }
  if (at(e, "steps").is_array()) {
    std::vector<std::vector<Cell>> rows;
    int k = 0;
    for (const json& s : at(e, "steps")) {
      ++k;
      std::string log_html = "-";
      const std::string log = str(s, "log");
      if (inside(log)) {
        const std::string dest =
            c.copy_text(base / log, "logs/" + anchor(str(e, "name", "exp"), std::to_string(k)) + ".log");
        if (!dest.empty())
          log_html = "<a href=\"" + escape(dest) + "\">" + escape(log) + "</a>";
        else
          log_html = escape(log) + " (missing)";
      }
      std::string outs;
      if (at(s, "outputs").is_array())
        for (const json& o : at(s, "outputs"))
          if (o.is_string()) outs += (outs.empty() ? "" : ", ") + o.get<std::string>();
      rows.push_back({number_cell(std::to_string(k)), text_cell(str(s, "name")),
                      markup_cell("<code>" + escape(str(s, "command")) + "</code>"), markup_cell(log_html),
                      text_cell(outs)});
    }
    c.html.table(
        {"#", "step", "command (run in the experiment's directory)", "log", "outputs"}, rows,
        "Steps: the commands the experiment ran, their logs and what each wrote (rendered below when "
        "the report knows the file's format)");
  }
}

void experiment_set_section(ReportContext& c, const JsonInput& in) {
  c.html.heading(2, "Experiments: " + in.rel, anchor("set", in.rel));
  std::vector<std::vector<Cell>> rows;
  if (at(in.doc, "experiments").is_array())
    for (const json& e : at(in.doc, "experiments")) {
      const std::string dir = str(e, "dir");
      const std::string rel =
          (fs::path(in.rel).parent_path() / dir / "experiment.json").lexically_normal().string();
      rows.push_back(
          {markup_cell("<a href=\"#" + escape(anchor("exp", rel)) + "\">" + escape(str(e, "name")) + "</a>"),
           text_cell(str(e, "thesis_section")), text_cell(str(e, "title")),
           number_cell(with_unit(number_or_nan(at(e, "seconds")), "s"))});
    }
  c.html.table({"experiment", "thesis section", "title", "wall time"}, rows);
}

}  // namespace imucal::host::report
