// The report's sections, one per kind of input (inputs.hpp), each writing its HTML and figures
// through a ReportContext. Every figure has units on its axes and a legend; every table cell with
// a number has its unit in the column's header or beside it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/gnuplot.hpp"
#include "report/figure.hpp"
#include "report/html.hpp"
#include "report/inputs.hpp"

namespace imucal::host::report {

struct ReportContext {
  ReportContext(const Inputs& inputs, Html& page, const GnuplotJob& gnuplot, std::filesystem::path dir)
      : in(inputs), html(page), job(gnuplot), out(std::move(dir)) {}
  const Inputs& in;
  Html& html;
  const GnuplotJob& job;
  std::filesystem::path out;        // the directory being built (index.html, images)
  std::vector<std::string> images;  // file names written into out
  std::vector<std::string> notes;   // what could not be drawn, for the summary

  // Renders `fig` as OUT/<stem>.png and places it on the page; a figure without data becomes a
  // note on the page instead.
  void figure(const Figure& fig, const std::string& stem, const std::string& alt, const std::string& caption);
  // Copies a text file (a step's log) into OUT/<dest> (at most 2 MB, the rest cut with a line
  // saying so); returns dest, or "" when the source is missing.
  std::string copy_text(const std::filesystem::path& src, const std::string& dest);
  std::string unique_stem(const std::string& base);

 private:
  int counter_ = 0;
};

void calibration_section(ReportContext& c, const JsonInput& cal);
void allan_section(ReportContext& c, const JsonInput& allan);
void training_section(ReportContext& c, const JsonInput* model, const CsvInput* log);
void evaluation_section(ReportContext& c, const std::vector<const JsonInput*>& evals,
                        const std::vector<const CsvInput*>& series);
void experiment_section(ReportContext& c, const JsonInput& exp);
void experiment_set_section(ReportContext& c, const JsonInput& set);

// An HTML id from a relative path ("cal/lsq.cal.json" -> "cal-lsq-cal-json").
std::string anchor(const std::string& kind, const std::string& rel);

}  // namespace imucal::host::report
