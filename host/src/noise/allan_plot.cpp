// The Allan plot through the one gnuplot driver (io/gnuplot.hpp); see allan_plot.hpp.
#include "noise/allan_plot.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/gnuplot.hpp"
#include "io/recording.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }

std::string unit_of(const std::string& axis, Deviation d) {
  const SensorKind k = kind_of_axis(axis);
  if (d == Deviation::tdev) return k == SensorKind::gyro ? "rad" : k == SensorKind::accel ? "m/s" : "u*s";
  return k == SensorKind::gyro ? "rad/s" : k == SensorKind::accel ? "m/s^2" : "u";
}

}  // namespace

void write_allan_plot(const std::string& png_path, const AllanRun& run) {
  if (run.axes.empty()) throw InputError("--plot: nothing to plot");
  const GnuplotJob job("--plot");
  const std::size_t panels = run.axes.size();
  const std::size_t cols = panels <= 1 ? 1 : panels <= 4 ? 2 : 3;
  const std::size_t rows = (panels + cols - 1) / cols;
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 560 * cols << "," << 440 * rows << " font 'Sans,10'\n"
     << "set output " << quoted(job.path("plot.png").string()) << "\n"
     << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n"
     << "set grid xtics ytics mxtics mytics lc rgb '#dddddd'\nset key top right font ',8'\n"
     << "set xlabel 'tau [s]'\n";
  if (panels > 1) gp << "set multiplot layout " << rows << "," << cols << "\n";
  for (std::size_t a = 0; a < panels; ++a) {
    const AxisResult& ax = run.axes[a];
    const fs::path data = job.path("axis" + std::to_string(a) + ".dat");
    std::ofstream d(data);
    const DeviationSeries& s = ax.series.front();
    double tmin = INFINITY, tmax = 0.0;
    for (std::size_t i = 0; i < ax.factors.size(); ++i) {
      if (s.points[i].n == 0 || !(s.points[i].value > 0.0)) continue;
      const double tau = run.tau0 * static_cast<double>(ax.factors[i]);
      d << format_number(tau) << ' ' << format_number(s.points[i].value) << '\n';
      tmin = std::min(tmin, tau);
      tmax = std::max(tmax, tau);
    }
    gp << "set title " << quoted(ax.axis + ": " + name(s.deviation)) << "\n"
       << "set ylabel " << quoted(std::string(name(s.deviation)) + " [" + unit_of(ax.axis, s.deviation) + "]")
       << "\n";
    if (tmax == 0.0) {
      // A constant channel (every deviation 0) has nothing on log axes: an empty panel that says so,
      // and the other axes are plotted (gnuplot stops at a data file with no valid points).
      gp << "unset logscale xy\nunset xtics\nunset ytics\nset xrange [0:1]\nset yrange [0:1]\n"
         << "set label 1 " << quoted("no deviation above 0 (a constant channel)")
         << " at graph 0.5,0.5 center\n"
         << "plot 2 notitle\nunset label 1\nset logscale xy\nset xtics\nset ytics\n";
      continue;
    }
    std::ostringstream plot;
    plot << "plot " << quoted(data.string()) << " using 1:2 with points pt 7 ps 0.6 lc rgb '#1f77b4' title "
         << quoted(name(s.deviation));
    if (ax.fit && s.deviation != Deviation::tdev && tmax > 0.0) {
      // The fit and each term, sampled on 120 log-spaced taus (the B term of a band that ends has no
      // closed form for gnuplot): columns tau, total, Q, N, B, K, R (deviations).
      const NoiseTerms& t = ax.fit->terms;
      NoiseTerms only[5];
      only[0].quantization = t.quantization;
      only[1].white = t.white;
      only[2].bias_instability = t.bias_instability;
      only[2].flicker_band_end = t.flicker_band_end;
      only[3].random_walk = t.random_walk;
      only[4].ramp = t.ramp;
      const fs::path model = job.path("model" + std::to_string(a) + ".dat");
      std::ofstream md(model);
      const double lo = tmin / 1.5, hi = tmax * 1.5;
      for (int i = 0; i <= 120; ++i) {
        const double tau = lo * std::pow(hi / lo, i / 120.0);
        md << format_number(tau) << ' ' << format_number(std::sqrt(model_avar(t, tau)));
        for (const NoiseTerms& o : only) md << ' ' << format_number(std::sqrt(model_avar(o, tau)));
        md << '\n';
      }
      md.close();
      const bool term_on[5] = {t.quantization > 0.0, t.white > 0.0, t.bias_instability > 0.0,
                               t.random_walk > 0.0, t.ramp > 0.0};
      const std::string b_label = t.flicker_band_end > 0.0
                                      ? "B (bias instab., floor 0.664 B; band ends at " +
                                            format_number(std::round(t.flicker_band_end)) + " s)"
                                      : std::string("B (bias instab., floor 0.664 B)");
      const std::string label[5] = {"Q (quantisation)", "N (white)", b_label, "K (random walk)", "R (ramp)"};
      const char* colour[5] = {"#9467bd", "#2ca02c", "#ff7f0e", "#d62728", "#8c564b"};
      gp << "set xrange [" << format_number(lo) << ":" << format_number(hi) << "]\n"
         << "set yrange [*:*]\n";
      plot << ", " << quoted(model.string()) << " using 1:2 with lines lw 2 lc rgb '#000000' title 'fit'";
      for (int k = 0; k < 5; ++k) {
        if (!term_on[k]) continue;
        plot << ", " << quoted(model.string()) << " using 1:" << k + 3 << " with lines dt 2 lw 1.5 lc rgb '"
             << colour[k] << "' title " << quoted(label[k]);
      }
      // Keep the dashed asymptotes from stretching the y range: clamp it to the data.
      double ymin = INFINITY, ymax = 0.0;
      for (const DevPoint& p : s.points) {
        if (p.n > 0 && p.value > 0.0) {
          ymin = std::min(ymin, p.value);
          ymax = std::max(ymax, p.value);
        }
      }
      gp << "set yrange [" << format_number(ymin / 3.0) << ":" << format_number(ymax * 3.0) << "]\n";
    } else {
      gp << "set xrange [*:*]\nset yrange [*:*]\n";
    }
    gp << plot.str() << "\n";
  }
  if (panels > 1) gp << "unset multiplot\n";
  gp << "set output\n";
  write_file_atomic(png_path, job.run(gp.str(), "plot.png", png_path));
}

}  // namespace imucal::host::noise
