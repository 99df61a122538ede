#include "sim/scenario_protocol.hpp"

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::sim {

using nlohmann::json;

namespace {

json static_seg(const std::string& pose, double s) {
  return {{"kind", "static"}, {"pose", pose}, {"duration_s", s}};
}
json rate_seg(char axis, double w, double s) {
  return {{"kind", "rate"}, {"axis", std::string("+") + axis}, {"rate_rad_s", w}, {"duration_s", s}};
}
// The simulator's ramp_rate (motion.cpp, Profile::kRamp): w0 + (w1 - w0) (u - sin(2 pi u) / 2 pi).
json with_ramp(json seg, double seconds) {
  seg["ramp"] = {{"profile", "cycloidal"}, {"duration_s", seconds}};
  return seg;
}

}  // namespace

json scenario_protocol(const ImuSpec& spec, const std::string& name, const ScenarioOptions& o) {
  const double k = o.duration_scale;
  json segs = json::array();
  if (name == "six-position") {
    for (const char* p : {"z_up", "z_down", "x_up", "x_down", "y_up", "y_down"})
      segs.push_back(static_seg(p, 120.0 * k));
  } else if (name == "rate-test") {
    const double pattern[] = {-1.0, 1.0, -1.0, 1.0, -1.0}, length[] = {0.5, 1.0, 1.0, 1.0, 0.5};
    for (char a : {'x', 'y', 'z'}) {  // ramps as scenarios.cpp rate_test: 5 s spin-up/down, 10 s reversals
      const std::string up = std::string(1, a) + "_up";
      segs.push_back(static_seg(up, 60.0 * k));
      for (int i = 0; i < 5; ++i)
        segs.push_back(with_ramp(rate_seg(a, pattern[i], length[i] * 90.0 * k), i == 0 ? 5.0 : 10.0));
      segs.push_back(with_ramp(static_seg(up, 60.0 * k), 5.0));
    }
  } else if (name == "step-rates") {
    const std::string up = std::string(1, o.up_axis) + "_up";
    segs.push_back(static_seg(up, 10.0 * k));
    double w_prev = 0.0;  // ramps as scenarios.cpp step_rates: 5 s to the first level, 2 s between, 5 s down
    bool first = true;
    for (double w : step_rate_levels(o)) {
      json seg = w == 0.0 ? static_seg(up, 120.0 * k) : rate_seg(o.up_axis, w, 120.0 * k);
      if (w != w_prev) seg = with_ramp(seg, first ? 5.0 : 2.0);
      segs.push_back(seg);
      w_prev = w;
      first = false;
    }
    segs.push_back(w_prev != 0.0 ? with_ramp(static_seg(up, 10.0 * k), 5.0) : static_seg(up, 10.0 * k));
  } else if (name == "heading-steps") {
    segs.push_back(static_seg("z_up", 120.0 * k));
    for (int i = 0; i < 36; ++i) {
      segs.push_back({{"kind", "heading_step"}, {"angle_deg", 10.0}, {"duration_s", 3.0}});
      segs.push_back(static_seg("z_up", 120.0 * k));
    }
  } else if (name == "static") {
    segs.push_back(static_seg("z_up", (o.duration_s > 0 ? o.duration_s : 3600.0) * k));
  } else if (name == "ferraris") {
    throw InputError(
        "simulate: --protocol-out: the ferraris scenario has no bench protocol (its turns are "
        "transitions, which imucal truth does not label as rotation sections); its recording's label column "
        "is what calibrate --method ferraris reads");
  } else {
    scenario_truth(spec, name, o);  // an unknown name or option: the scenario's own message
    throw InputError("simulate: --protocol-out: the " + name +
                     " scenario has no bench protocol (no static poses or rate holds); use six-position, "
                     "rate-test, step-rates, heading-steps or static");
  }
  return {{"format", "imucal.protocol"},
          {"version", 1},
          {"site",
           {{"latitude_deg", spec.site.latitude_deg},
            {"gravity_m_s2", spec.gravity()},
            {"heading_deg", spec.site.heading_deg}}},
          {"segments", segs}};
}

ExtraOutputs extra_outputs(const ImuSpec& spec, const std::string& scenario, const ScenarioOptions& o,
                           const std::string& protocol_path, bool no_truth) {
  ExtraOutputs x;
  x.protocol_path = protocol_path;
  x.no_truth = no_truth;
  if (!protocol_path.empty()) x.protocol = scenario_protocol(spec, scenario, o);
  return x;
}

Recording without_truth(Recording rec) {
  std::vector<std::string> order;
  for (const std::string& c : rec.column_order) {
    if (c.rfind("true_", 0) == 0) {
      rec.numeric.erase(c);
      rec.text.erase(c);
    } else {
      order.push_back(c);
    }
  }
  rec.column_order = order;
  return rec;
}

}  // namespace imucal::host::sim
