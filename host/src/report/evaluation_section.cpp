// The evaluation section: the side-by-side table of `imucal evaluate --json` (imucal.evaluation,
// interfaces.md 6.2: per row the RMS of the window means per axis, deg/h and ug, and the ratio to
// the oracle's), and from `evaluate --series` (eval/window_series.hpp) per test recording the
// predicted (each row's corrected window means) against the reference (true) over time, and
// predicted minus reference with the bias bounds of the thesis's Figs. 5.11(b) and 5.13(b):
// +-0.049 m/s^2 (5000 ug, the accelerometer bias of Table 5.1) and +-0.0034 rad/s (700 deg/h).
#include <cmath>
#include <map>

#include "report/numbers.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

using nlohmann::json;

constexpr double kAccelBound = 0.049;  // m/s^2, thesis Fig. 5.11(b)
constexpr double kGyroBound = 0.0034;  // rad/s, thesis Fig. 5.13(b)

void table_of(ReportContext& c, const JsonInput& ev) {
  const json& tests = at(ev.doc, "tests");
  if (!tests.is_array()) return;
  for (const json& test : tests) {
    const json& rows = at(test, "rows");
    const json* oracle = nullptr;
    for (const json& r : rows)
      if (at(r, "name") == "oracle") oracle = &r;
    std::vector<std::vector<Cell>> out;
    for (const json& r : rows) {
      std::vector<Cell> row{text_cell(at(r, "name").is_string() ? at(r, "name").get<std::string>() : "?")};
      for (const char* s : {"gyro", "accel"}) {
        const std::string u = std::string(s) == "gyro" ? "deg_h" : "ug";
        for (const char* a : {"x", "y", "z", "all"})
          row.push_back(number_cell(num(at(at(at(r, s), a), "rms_window_" + u), 4)));
        row.push_back(number_cell(num(at(at(at(r, s), "all"), "rms_" + u), 4)));
        if (oracle) {
          const double o = number_or_nan(at(at(at(*oracle, s), "all"), "rms_window_" + u));
          row.push_back(number_cell(num(number_or_nan(at(at(at(r, s), "all"), "rms_window_" + u)) / o, 4)));
        }
      }
      out.push_back(row);
    }
    std::vector<std::string> header{"correction"};
    for (const char* s : {"gyro", "accel"}) {
      const std::string u = std::string(s) == "gyro" ? "deg/h" : "ug";
      for (const char* a : {"x", "y", "z", "all"})
        header.push_back(std::string(s) + " " + a + " [" + u + "]");
      header.push_back(std::string(s) + " per sample [" + u + "]");
      if (oracle) header.push_back(std::string(s) + " / oracle [1]");
    }
    c.html.table(
        header, out,
        (at(test, "file").is_string() ? at(test, "file").get<std::string>() : "?") + ": " +
            num(at(test, "samples")) + " samples, " + num(at(test, "windows")) + " windows of " +
            with_unit(at(ev.doc, "window_s"), "s") +
            "; RMS of the error's window means per axis, RMS per sample (all axes), and the window RMS "
            "over the oracle's (1 = as good as knowing the simulator's errors)");
  }
}

struct TestSeries {
  std::vector<std::string> rows;  // in file order
  std::map<std::string, std::vector<const std::vector<double>*>> by_row;
};

void series_figures(ReportContext& c, const CsvInput& s) {
  const CsvTable t = read_csv_table(s.path);
  const int test_col = t.column("test"), row_col = t.column("row"), t_col = t.column("t_s");
  if (test_col < 0 || row_col < 0 || t_col < 0) {
    c.html.paragraph(s.rel + ": not an evaluate --series CSV (no test, row, t_s columns)", "warn");
    return;
  }
  std::vector<std::string> tests;
  std::map<std::string, TestSeries> by_test;
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    const std::string& test = t.text[k][static_cast<std::size_t>(test_col)];
    const std::string& row = t.text[k][static_cast<std::size_t>(row_col)];
    if (!by_test.count(test)) tests.push_back(test);
    TestSeries& ts = by_test[test];
    if (!ts.by_row.count(row)) ts.rows.push_back(row);
    ts.by_row[row].push_back(&t.values[k]);
  }
  const char* names[6] = {"gx", "gy", "gz", "ax", "ay", "az"};
  for (const std::string& test : tests) {
    const TestSeries& ts = by_test[test];
    c.html.heading(3, "Over time: " + test + " (" + s.rel + ")");
    for (int sensor = 1; sensor >= 0; --sensor) {  // accel first, as the thesis (Fig. 5.11, then 5.13)
      const bool gyro = sensor == 0;
      const std::string unit = gyro ? "rad/s" : "m/s²";
      const double bound = gyro ? kGyroBound : kAccelBound;
      Figure vs, diff;
      vs.columns = diff.columns = 3;
      vs.panel_width = diff.panel_width = 440;
      vs.panel_height = diff.panel_height = 360;
      for (int a = 0; a < 3; ++a) {
        const int i = 3 * sensor + a;
        const int y_col = t.column(names[i]), r_col = t.column(std::string("true_") + names[i]);
        if (y_col < 0 || r_col < 0) continue;
        Panel p, d;
        p.title = std::string(names[i]) + ": predicted and reference";
        d.title = std::string(names[i]) + ": predicted - reference";
        p.x_label = d.x_label = "time [s]";
        p.y_label = std::string(names[i]) + " [" + unit + "]";
        d.y_label = "predicted - reference [" + unit + "]";
        Curve reference;  // drawn last, dashed black, so the rows under it stay visible
        for (const std::string& row : ts.rows) {
          Curve cy, ce, cr;
          cy.title = ce.title = row;
          cr.title = "reference (true)";
          cr.colour = "#000000";
          cr.style = Curve::Style::kDashed;
          for (const std::vector<double>* v : ts.by_row.at(row)) {
            const double x = (*v)[static_cast<std::size_t>(t_col)];
            const double y = (*v)[static_cast<std::size_t>(y_col)], r = (*v)[static_cast<std::size_t>(r_col)];
            cy.x.push_back(x);
            cy.y.push_back(y);
            ce.x.push_back(x);
            ce.y.push_back(y - r);
            cr.x.push_back(x);
            cr.y.push_back(r);
          }
          if (reference.x.empty()) reference = cr;
          p.curves.push_back(cy);
          d.curves.push_back(ce);
        }
        p.curves.push_back(reference);
        d.lines.push_back({bound, "thesis bias bound +-" + num(bound) + " " + unit, "#d62728"});
        d.lines.push_back({-bound, "", "#d62728"});
        vs.panels.push_back(p);
        diff.panels.push_back(d);
      }
      const std::string what = gyro ? "gyroscope" : "accelerometer";
      const std::string fig = gyro ? "5.13" : "5.11";
      c.figure(vs, std::string("eval-") + (gyro ? "gyro" : "accel"),
               what + " predicted and reference, " + test,
               "The " + what + " of " + test +
                   ": each correction's output (predicted) and the reference (the "
                   "recording's truth columns), both averaged over the evaluation window, in " +
                   unit + " against time in s (as thesis Fig. " + fig + "(a)). Source: " + s.rel + ".");
      c.figure(diff, std::string("eval-") + (gyro ? "gyro" : "accel") + "-err",
               what + " predicted minus reference, " + test,
               "Predicted minus reference of each correction (window means, " + unit +
                   ") with the thesis's bias "
                   "bounds +-" +
                   num(bound) + " " + unit + (gyro ? " (700 deg/h)" : " (5000 ug)") + " of Fig. " + fig +
                   "(b): a correction that removed the bias stays well inside them, near 0.");
    }
  }
}

}  // namespace

void evaluation_section(ReportContext& c, const std::vector<const JsonInput*>& evals,
                        const std::vector<const CsvInput*>& series) {
  for (const JsonInput* e : evals) {
    c.html.heading(2, "Evaluation: " + e->rel, anchor("eval", e->rel));
    table_of(c, *e);
  }
  for (const CsvInput* s : series) {
    c.html.heading(2, "Evaluation over time: " + s->rel, anchor("series", s->rel));
    series_figures(c, *s);
  }
}

}  // namespace imucal::host::report
