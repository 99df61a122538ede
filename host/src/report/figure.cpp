// Report figures through gnuplot: see figure.hpp.
#include "report/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/errors.hpp"

namespace imucal::host::report {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#bcbd22"};

std::string g9(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// The data file of a curve: "x y" or "x y lo hi", a blank line where a point is unusable.
std::string curve_data(const Curve& c, const Panel& p, std::size_t* points) {
  std::string s;
  bool gap = false;
  *points = 0;
  const bool bars = c.style == Curve::Style::kErrorBars;
  for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
    bool ok = usable(c.x[i], p.log_x) && usable(c.y[i], p.log_y);
    if (bars)
      ok = ok && i < c.lo.size() && i < c.hi.size() && usable(c.lo[i], p.log_y) && usable(c.hi[i], p.log_y);
    if (!ok) {
      if (!gap && !s.empty()) s += "\n";
      gap = true;
      continue;
    }
    gap = false;
    s += g9(c.x[i]) + " " + g9(c.y[i]);
    if (bars) s += " " + g9(c.lo[i]) + " " + g9(c.hi[i]);
    s += "\n";
    ++*points;
  }
  return s;
}

// max / min of the panel's positive y values (1 when there are none).
double span(const Panel& p) {
  double lo = INFINITY, hi = 0.0;
  for (const Curve& c : p.curves)
    for (double y : c.y)
      if (std::isfinite(y) && y > 0.0) lo = std::min(lo, y), hi = std::max(hi, y);
  return hi > 0.0 ? hi / lo : 1.0;
}

}  // namespace

bool has_data(const Panel& p) {
  for (const Curve& c : p.curves) {
    std::size_t n = 0;
    curve_data(c, p, &n);
    if (n > 0) return true;
  }
  return false;
}

std::string render_figure(const GnuplotJob& job, const Figure& fig, const std::string& name,
                          const std::string& target) {
  std::vector<const Panel*> panels;
  for (const Panel& p : fig.panels)
    if (has_data(p)) panels.push_back(&p);
  if (panels.empty()) throw InputError(target + ": no data to plot");
  const int cols = std::max(1, std::min<int>(fig.columns, static_cast<int>(panels.size())));
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  const std::string png = name + ".png";
  std::ostringstream gp;
  gp << "set encoding utf8\n"
     << "set terminal pngcairo noenhanced size " << fig.panel_width * cols << "," << fig.panel_height * rows
     << " font 'Sans,10'\n"
     << "set output " << gnuplot_quoted(job.path(png).string()) << "\n"
     << "set grid lc rgb '#dddddd'\nset key below horizontal font ',9' samplen 2\n"
     << "set tics nomirror\nset border 3\n";
  if (panels.size() > 1) gp << "set multiplot layout " << rows << "," << cols << "\n";
  int file = 0;
  for (const Panel* p : panels) {
    gp << "reset\nset encoding utf8\nset grid lc rgb '#dddddd'\n"
       << "set key below horizontal font ',9' samplen 2\nset tics nomirror\nset border 3\n"
       << "set title " << gnuplot_quoted(p->title) << " font ',11'\n"
       << "set xlabel " << gnuplot_quoted(p->x_label) << "\nset ylabel " << gnuplot_quoted(p->y_label)
       << "\n";
    if (p->log_x) gp << "set logscale x\nset format x '%g'\n";
    if (p->log_y && span(*p) >= 20.0) gp << "set logscale y\nset format y '%g'\n";
    if (!p->x_categories.empty()) {
      gp << "set xtics rotate by -40 (";
      for (std::size_t i = 0; i < p->x_categories.size(); ++i)
        gp << (i ? ", " : "") << gnuplot_quoted(p->x_categories[i]) << " " << i;
      gp << ")\nset xrange [-0.6:" << g9(static_cast<double>(p->x_categories.size()) - 0.4) << "]\n";
    }
    for (std::size_t k = 0; k < p->notes.size(); ++k) {
      gp << "set label " << k + 1 << " " << gnuplot_quoted(p->notes[k]) << " at graph "
         << (p->notes_right ? "0.98" : "0.02") << ", graph " << g9(0.95 - 0.065 * static_cast<double>(k))
         << (p->notes_right ? " right" : " left") << " front font ',9' textcolor rgb '#333333'\n";
    }
    std::ostringstream plot;
    int colour = 0;
    for (const Curve& c : p->curves) {
      std::size_t n = 0;
      const std::string data = curve_data(c, *p, &n);
      if (n == 0) continue;
      const std::string f = job.write(name + "-" + std::to_string(file++) + ".dat", data).string();
      const std::string col = c.colour.empty() ? kPalette[colour++ % 10] : c.colour;
      plot << (plot.tellp() > 0 ? ", " : "plot ") << gnuplot_quoted(f);
      switch (c.style) {
        case Curve::Style::kLines: plot << " using 1:2 with lines lw 1.5"; break;
        case Curve::Style::kDashed: plot << " using 1:2 with lines dt 2 lw 1.5"; break;
        case Curve::Style::kPoints: plot << " using 1:2 with points pt 7 ps 0.7"; break;
        case Curve::Style::kLinesPoints: plot << " using 1:2 with linespoints pt 7 ps 0.6 lw 1.2"; break;
        case Curve::Style::kErrorBars: plot << " using 1:2:3:4 with yerrorbars pt 7 ps 0.5 lw 1"; break;
      }
      plot << " lc rgb '" << col << "' title " << gnuplot_quoted(c.title);
    }
    for (const HorizontalLine& l : p->lines) {
      if (!usable(l.value, p->log_y)) continue;
      plot << ", " << g9(l.value) << " with lines dt 3 lw 2 lc rgb '" << l.colour << "' "
           << (l.title.empty() ? std::string("notitle") : "title " + gnuplot_quoted(l.title));
    }
    gp << plot.str() << "\n";
  }
  if (panels.size() > 1) gp << "unset multiplot\n";
  gp << "set output\n";
  return job.run(gp.str(), png, target);
}

}  // namespace imucal::host::report
