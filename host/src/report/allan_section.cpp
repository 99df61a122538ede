// The noise section (imucal.allan JSON, interfaces.md 6.3): per axis the overlapping Allan
// deviation with its 68.3 % confidence bars (noise_fit.<axis>.curve.oadev_lo/hi), the fitted
// five-term model
//   sigma^2(tau) = 3 Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3 + R^2 tau^2/2
// (noise.<axis>.<term>.value, SI) and the IEEE 952 slope readings as points, the values printed
// on the plot in customary units (deg/sqrt(h), deg/h, ug/sqrt(Hz), ug, ...); the deviation is drawn
// in deg/h (gyro axes) and ug (accel axes). Tables: the fitted terms and the slope readings with
// their intervals, the fit's range and warnings, the static check.
#include <algorithm>
#include <cmath>

#include "report/numbers.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

using nlohmann::json;

// "yes" / "no (a bound)" with the local slope and its 1-sigma (slope_readings.hpp).
std::string slope_verdict(const json& r) {
  std::string v = at(r, "on_slope") == true ? "yes" : "no (a bound)";
  if (at(r, "slope").is_number()) {
    v += ": slope " + num(at(r, "slope"), 2);
    if (at(r, "slope_sigma").is_number()) v += " +- " + num(at(r, "slope_sigma"), 2);
  }
  return v;
}

std::vector<double> numbers(const json& a) {
  std::vector<double> v;
  if (a.is_array())
    for (const json& x : a) v.push_back(number_or_nan(x));
  return v;
}

const char* const kTerms[5] = {"quantization", "white", "bias_instability", "random_walk", "ramp"};
const char* const kTermNames[5] = {"Q quantisation", "N white (ARW / VRW)", "B bias instability",
                                   "K rate random walk", "R rate ramp"};

std::string customary_text(const json& term) {
  if (at(term, "customary").is_number() && at(term, "customary_unit").is_string())
    return with_unit(at(term, "customary"), at(term, "customary_unit"));
  if (at(term, "unit").is_string()) return with_unit(at(term, "value"), at(term, "unit"));
  return num(at(term, "value"));
}

}  // namespace

void allan_section(ReportContext& c, const JsonInput& in) {
  const json& d = in.doc;
  c.html.heading(2, "Noise (Allan deviation): " + in.rel, anchor("allan", in.rel));
  const json& axes = at(d, "axes");
  std::vector<std::pair<std::string, std::string>> facts = {
      {"file", in.rel},
      {"source", at(d, "source").is_string() ? at(d, "source").get<std::string>() : "?"},
      {"data type", at(d, "data_type").is_string() ? at(d, "data_type").get<std::string>() : "?"},
      {"sample interval tau0",
       with_unit(at(d, "tau0"), "s") + " (" + with_unit(at(d, "rate_hz"), "Hz") + ")"}};
  const json& sc = at(d, "static_check");
  if (sc.is_object()) {
    std::string s = at(sc, "static") == true ? "static" : "NOT static";
    if (at(sc, "findings").is_array())
      for (const json& f : at(sc, "findings"))
        if (f.is_string()) s += "; " + f.get<std::string>();
    facts.push_back({"static check", s});
  }
  c.html.facts(facts);
  if (!axes.is_object() || axes.empty()) {
    c.html.paragraph(in.rel + " has no axes.", "warn");
    return;
  }
  Figure fig;
  fig.columns = axes.size() <= 1 ? 1 : 3;
  fig.panel_width = 440;
  fig.panel_height = 400;
  std::vector<std::vector<Cell>> term_rows, slope_rows, fit_rows;
  // Gyro axes first, then accel, then any other (the JSON object's keys come sorted).
  std::vector<std::string> order;
  for (const char* a : {"gx", "gy", "gz", "ax", "ay", "az"})
    if (axes.contains(a)) order.push_back(a);
  for (auto it = axes.begin(); it != axes.end(); ++it)
    if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());
  for (const std::string& axis : order) {
    const json& ax = axes.at(axis);
    const std::string unit = at(ax, "unit").is_string() ? at(ax, "unit").get<std::string>() : "u";
    const Customary cu = customary_of(unit);
    Panel p;
    p.title = axis + ": overlapping Allan deviation";
    p.x_label = "tau [s]";
    p.y_label = "OADEV [" + cu.unit + "]";
    p.log_x = p.log_y = true;
    p.notes_right = true;
    const json& fit = at(at(d, "noise_fit"), axis);
    const json& curve = at(fit, "curve");
    std::vector<double> tau, dev, lo, hi;
    if (curve.is_object()) {
      tau = numbers(at(curve, "tau"));
      dev = numbers(at(curve, "oadev"));
      lo = numbers(at(curve, "oadev_lo"));
      hi = numbers(at(curve, "oadev_hi"));
    } else {
      tau = numbers(at(ax, "tau"));
      dev = numbers(at(ax, "oadev"));
    }
    for (std::vector<double>* v : {&dev, &lo, &hi})
      for (double& x : *v) x *= cu.factor;
    Curve data;
    data.title = lo.empty() ? "OADEV" : "OADEV, 68.3 % confidence bars";
    data.x = tau;
    data.y = dev;
    data.lo = lo;
    data.hi = hi;
    data.style = lo.empty() ? Curve::Style::kPoints : Curve::Style::kErrorBars;
    data.colour = "#1f77b4";
    p.curves.push_back(data);
    const json& noise = at(at(d, "noise"), axis);
    if (noise.is_object() && !tau.empty()) {
      double v[5];
      for (int k = 0; k < 5; ++k) v[k] = number_or_nan(at(at(noise, kTerms[k]), "value"));
      Curve model;
      model.title = "five-term fit";
      model.colour = "#000000";
      double t0 = INFINITY, t1 = 0;
      for (double t : tau)
        if (t > 0) t0 = std::min(t0, t), t1 = std::max(t1, t);
      for (int i = 0; i <= 120 && t1 > 0; ++i) {
        const double t = t0 * std::pow(t1 / t0, i / 120.0);
        double s2 = 0;
        const double terms[5] = {3 * v[0] * v[0] / (t * t), v[1] * v[1] / t,
                                 2 * std::log(2.0) / M_PI * v[2] * v[2], v[3] * v[3] * t / 3,
                                 v[4] * v[4] * t * t / 2};
        for (double x : terms)
          if (std::isfinite(x)) s2 += x;
        model.x.push_back(t);
        model.y.push_back(cu.factor * std::sqrt(s2));
      }
      p.curves.push_back(model);
      for (int k = 0; k < 5; ++k) {
        const json& term = at(noise, kTerms[k]);
        if (!term.is_object()) continue;
        term_rows.push_back(
            {text_cell(axis), text_cell(kTermNames[k]), number_cell(num(at(term, "customary"))),
             text_cell(at(term, "customary_unit").is_string() ? at(term, "customary_unit").get<std::string>()
                                                              : ""),
             number_cell(num(at(term, "value"))),
             text_cell(at(term, "unit").is_string() ? at(term, "unit").get<std::string>() : "")});
        if (k >= 1 && k <= 3 && number_or_nan(at(term, "value")) > 0)
          p.notes.push_back(std::string(kTermNames[k]).substr(0, 1) + " = " + customary_text(term) +
                            " (fit)");
      }
    }
    const json& sr = at(at(d, "slope_readings"), axis);
    if (sr.is_object()) {
      Curve pts;
      pts.title = "IEEE 952 slope readings";
      pts.style = Curve::Style::kPoints;
      pts.colour = "#d62728";
      for (const char* k : {"white", "bias_instability", "random_walk"}) {
        const json& r = at(sr, k);
        if (!r.is_object()) continue;
        const double t = number_or_nan(at(r, "tau"));
        // The deviation at the reading's tau, where it was read (the curve's point).
        double y = NAN;
        for (std::size_t i = 0; i < tau.size(); ++i)
          if (std::abs(tau[i] - t) <= 1e-9 * std::max(1.0, t)) y = dev[i];
        pts.x.push_back(t);
        pts.y.push_back(y);
        const std::string cu_unit =
            at(r, "customary_unit").is_string() ? at(r, "customary_unit").get<std::string>() : "";
        slope_rows.push_back({text_cell(axis), text_cell(k), number_cell(num(at(r, "customary"))),
                              number_cell(num(at(r, "customary_lo")) + " .. " + num(at(r, "customary_hi"))),
                              text_cell(cu_unit), number_cell(with_unit(at(r, "tau"), "s")),
                              text_cell(slope_verdict(r)),
                              text_cell(at(r, "line").is_string() ? at(r, "line").get<std::string>() : "")});
        p.notes.push_back(std::string(k == std::string("white")         ? "N"
                                      : k == std::string("random_walk") ? "K"
                                                                        : "B") +
                          " = " + num(at(r, "customary")) + " [" + num(at(r, "customary_lo"), 3) + ", " +
                          num(at(r, "customary_hi"), 3) + "] " + cu_unit + " (slope)");
      }
      p.curves.push_back(pts);
    }
    if (fit.is_object()) {
      std::string pinned;
      if (at(fit, "pinned_at_zero").is_array())
        for (const json& t : at(fit, "pinned_at_zero"))
          pinned += (pinned.empty() ? "" : ", ") + t.get<std::string>();
      std::string warn;
      if (at(fit, "warnings").is_array())
        for (const json& w : at(fit, "warnings")) warn += (warn.empty() ? "" : "; ") + w.get<std::string>();
      fit_rows.push_back(
          {text_cell(axis), number_cell(num(at(fit, "points"))),
           number_cell(with_unit(at(fit, "tau_min"), "s") + " .. " + with_unit(at(fit, "tau_max"), "s")),
           number_cell(num(at(fit, "rms_rel_residual"))), text_cell(pinned.empty() ? "-" : pinned),
           text_cell(warn.empty() ? "-" : warn)});
    } else if (at(at(d, "noise_fit_failed"), axis).is_string()) {
      fit_rows.push_back({text_cell(axis), text_cell("-"), text_cell("-"), text_cell("-"), text_cell("-"),
                          text_cell("no fit: " + at(at(d, "noise_fit_failed"), axis).get<std::string>())});
    }
    fig.panels.push_back(p);
  }
  c.figure(
      fig, "allan", "Allan deviation per axis of " + in.rel,
      "Overlapping Allan deviation of each axis (gyro in deg/h, accel in ug, against the cluster time tau "
      "in s) with its 68.3 % chi-squared confidence bars (Howe's edf), the five-term IEEE 952 fit (black) "
      "and the slope readings (red: N on the -1/2 line at tau = 1 s, B at the flat minimum / 0.664, K on "
      "the +1/2 line at 3 s), their values printed top left in customary units. Source: " +
          in.rel + ".");
  if (!term_rows.empty())
    c.html.table({"axis", "term", "value", "unit", "SI value", "SI unit"}, term_rows,
                 "Fitted noise terms (weighted non-negative least squares on the Allan variance; 0 = pinned "
                 "at zero by the fit)");
  if (!slope_rows.empty())
    c.html.table({"axis", "reading", "value", "68.3 % interval", "unit", "at tau",
                  "on its slope (local slope +- 1-sigma)", "line"},
                 slope_rows, "IEEE 952 slope readings");
  if (!fit_rows.empty())
    c.html.table({"axis", "points [count]", "fitted tau range", "RMS relative residual [1]", "pinned at 0",
                  "warnings"},
                 fit_rows, "The fit");
}

}  // namespace imucal::host::report
