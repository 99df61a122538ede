// A report figure: one or more panels of curves, drawn by gnuplot (io/gnuplot.hpp) into a PNG.
// Every panel has a title, axis labels with their units and a legend (below the plot); text notes
// (e.g. fitted values in customary units) are printed inside the panel, top left. Non-finite
// points break a line (and are left out); on a log axis so are values <= 0.
#pragma once

#include <string>
#include <vector>

#include "io/gnuplot.hpp"

namespace imucal::host::report {

struct Curve {
  enum class Style { kLines, kPoints, kLinesPoints, kErrorBars, kDashed };
  std::string title;           // legend entry
  std::vector<double> x, y;    // same length
  std::vector<double> lo, hi;  // kErrorBars: the bar's ends (absolute values)
  Style style = Style::kLines;
  std::string colour;  // "#rrggbb"; "" = the palette's next
};

struct HorizontalLine {
  double value = 0.0;
  std::string title;  // legend entry ("" = none)
  std::string colour = "#d62728";
};

struct Panel {
  std::string title, x_label, y_label;  // labels carry units: "time [s]"
  bool log_x = false, log_y = false;    // log_y is dropped when the data span less than a factor 20
  std::vector<Curve> curves;
  std::vector<HorizontalLine> lines;
  std::vector<std::string> notes;  // printed inside, top left (notes_right: top right)
  bool notes_right = false;
  std::vector<std::string> x_categories;  // non-empty: x = 0..n-1 named by these (rotated tics)
};

struct Figure {
  std::vector<Panel> panels;
  int columns = 1;
  int panel_width = 640, panel_height = 400;  // px
};

bool has_data(const Panel& p);

// The PNG bytes. `name` names the job's files ("cal1" -> cal1.png); `target` names the image in
// errors. Throws InputError when gnuplot fails or no panel has data.
std::string render_figure(const GnuplotJob& job, const Figure& fig, const std::string& name,
                          const std::string& target);

}  // namespace imucal::host::report
