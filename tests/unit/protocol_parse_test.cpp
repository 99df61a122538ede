// imucal.protocol parsing (protocol/protocol.hpp): a valid file's values and units, and the
// refusals: unknown key, wrong type, missing required key, bad pose / axis / kind, both rate keys.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/errors.hpp"
#include "model/earth.hpp"
#include "protocol/protocol.hpp"

using imucal::host::InputError;
using nlohmann::json;
namespace pr = imucal::host::protocol;

namespace {

json valid() {
  return json::parse(R"({"format": "imucal.protocol", "version": 1,
    "site": {"latitude_deg": 48.0, "heading_deg": 30},
    "segments": [
      {"kind": "static", "pose": "z_up", "duration_s": 60},
      {"kind": "rate", "axis": "-z", "rate_deg_s": 90, "duration_s": 30},
      {"kind": "rate", "axis": [0, 0, 2], "rate_rad_s": 0.5},
      {"kind": "rotation", "axis": "+x", "angle_deg": 90},
      {"kind": "heading_step", "angle_deg": -10},
      {"kind": "static", "pose": "unknown", "heading_deg": 12}]})");
}

std::string error_of(const json& j) {
  try {
    pr::parse_protocol(j, "P.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a valid protocol parses with its units converted") {
  const pr::Protocol p = pr::parse_protocol(valid(), "P.json");
  REQUIRE(p.segments.size() == 6);
  CHECK(p.steady_count() == 4);
  CHECK(p.latitude_deg == 48.0);
  CHECK_FALSE(p.gravity_given);
  CHECK(p.gravity == Approx(imucal::host::normal_gravity(48.0)));
  CHECK(*p.heading_deg == 30.0);
  CHECK(p.segments[0].pose->name() == "z_up");
  CHECK(*p.segments[0].duration_s == 60.0);
  CHECK(p.segments[1].rate == Approx(M_PI / 2));
  CHECK(p.segments[1].axis.isApprox(Eigen::Vector3d(0, 0, -1)));
  CHECK(p.segments[2].axis.isApprox(Eigen::Vector3d(0, 0, 1)));  // normalised
  CHECK(p.segments[2].rate == 0.5);
  CHECK(p.segments[3].angle == Approx(M_PI / 2));
  CHECK(p.segments[4].kind == pr::Kind::kHeadingStep);
  CHECK(p.segments[4].angle == Approx(-M_PI / 18));
  CHECK_FALSE(p.segments[5].pose.has_value());
  CHECK(*p.segments[5].heading_deg == 12.0);
  CHECK(p.segments[1].describe() == "segment 2 (rate -z at 90 deg/s, 30 s)");
}

TEST_CASE("protocol refusals name the key") {
  json j = valid();
  j["extra"] = 1;
  CHECK(error_of(j) == "P.json: 'extra' is not a known key (known: format, segments, site, version)");
  j = valid();
  j["segments"][1]["rate_dps"] = 1;
  CHECK(error_of(j) ==
        "P.json: 'segments[1].rate_dps' is not a known key (known: axis, duration_s, kind, ramp, "
        "rate_deg_s, rate_rad_s)");
  j = valid();
  j["site"]["latitude"] = 1;
  CHECK(error_of(j) == "P.json: 'site.latitude' is not a known key (did you mean 'latitude_deg'?)");
  j = valid();
  j["segments"][1]["rate_deg_s"] = "fast";
  CHECK(error_of(j) == "P.json: 'segments[1].rate_deg_s' must be a number");
  j = valid();
  j["segments"][0]["duration_s"] = -1;
  CHECK(error_of(j) == "P.json: 'segments[0].duration_s' must be > 0");
  j = valid();
  j["site"].erase("latitude_deg");
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'site.latitude_deg' is required"));
  j = valid();
  j["segments"][0].erase("pose");
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'segments[0].pose' is required"));
  j = valid();
  j["segments"][0]["pose"] = "up";
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'segments[0].pose' = 'up' is not a pose"));
  j = valid();
  j["segments"][1]["axis"] = "w";
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'segments[1].axis' = 'w' is not a body axis"));
  j = valid();
  j["segments"][2]["axis"] = json::array({0, 0, 0});
  CHECK(error_of(j) == "P.json: 'segments[2].axis' is the zero vector (expected a direction)");
  j = valid();
  j["segments"][1]["rate_rad_s"] = 1;
  CHECK_THAT(error_of(j), Catch::Contains("give exactly one of rate_deg_s and rate_rad_s"));
  j = valid();
  j["segments"][3]["kind"] = "spin";
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'segments[3].kind' = 'spin' is not a segment kind"));
  j = valid();
  j["segments"][4]["axis"] = "+z";  // a heading step is about Up: no axis
  CHECK(error_of(j) == "P.json: 'segments[4].axis' is not a known key (known: angle_deg, duration_s, kind)");
  j = valid();
  j["version"] = 2;
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'version' = 2 is outside [1, 1]"));
  j = valid();
  j["format"] = "imucal.calibration";
  CHECK_THAT(error_of(j), Catch::StartsWith("P.json: 'format' must be \"imucal.protocol\""));
  j = valid();
  j["segments"] = json::array({{{"kind", "heading_step"}, {"angle_deg", 10}}});
  CHECK_THAT(error_of(j), Catch::Contains("has no static or rate segment"));
  CHECK_THROWS_WITH(pr::read_protocol("no_such_protocol.json"), Catch::Contains("no_such_protocol.json"));
}
