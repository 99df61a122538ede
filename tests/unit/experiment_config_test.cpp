// experiments/thesis configs and the scale variables: every shipped config loads, ${S:x} / ${E:n}
// / ${N:n} expand as documented (docs/experiments.md), unknown keys and names are refused with the
// nearest valid one, and window means average runs of constant truth.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "experiment/config.hpp"
#include "experiment/csv_columns.hpp"
#include "experiment/substitute.hpp"
#include "io/errors.hpp"

namespace ex = imucal::host::experiment;
namespace fs = std::filesystem;

static const std::string kDir = std::string(IMUCAL_SOURCE_DIR) + "/experiments/thesis";

TEST_CASE("every shipped experiment config loads, in thesis order") {
  const auto all = ex::load_all(kDir);
  std::vector<std::string> names;
  for (const auto& c : all) {
    names.push_back(c.name);
    CHECK(!c.title.empty());
    CHECK(!c.description.empty());
    CHECK(c.scale_factor > 0);
    CHECK(!c.scale_note.empty());
  }
  const std::vector<std::string> want = {"spst",       "static-lstm", "dynamic-lstm", "fnn-lm",
                                         "step-rates", "strapdown",   "heading-steps"};
  CHECK(names == want);
}

TEST_CASE("scale variables expand to durations and counts") {
  CHECK(ex::expand("--duration-scale ${S:0.5}", 0.5, "w") == "--duration-scale 0.25");
  CHECK(ex::expand("${E:15} epochs, ${N:6000}", 0.2, "w") == "3 epochs, 1200");
  CHECK(ex::expand("${E:2}", 0.01, "w") == "1");  // never below 1
  CHECK(ex::expand("no variables", 3, "w") == "no variables");
  const auto j = ex::expand_json(
      nlohmann::json::parse(R"({"a": "${E:50}", "b": "x ${S:2}", "c": ["${S:1.5}"]})"), 2, "w");
  CHECK(j.at("a").is_number_integer());
  CHECK(j.at("a").get<int>() == 100);
  CHECK(j.at("b") == "x 4");
  CHECK(j.at("c").at(0).get<double>() == Approx(3.0));
  CHECK_THROWS_WITH(ex::expand("${X:1}", 1, "cfg.json"),
                    Catch::Contains("cfg.json") && Catch::Contains("not a scale variable"));
  CHECK_THROWS_WITH(ex::expand("${S:-1}", 1, "cfg.json"), Catch::Contains("number > 0"));
  CHECK_THROWS_WITH(ex::expand("${S:1", 1, "cfg.json"), Catch::Contains("without '}'"));
}

TEST_CASE("configs refuse unknown keys and names with the nearest valid one") {
  const fs::path d = fs::temp_directory_path() / ("imucal-exp-cfg-" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "bad.json")
      << R"({"format": "imucal.experiment-config", "version": 1, "name": "bad", "title": "t",
    "thesis_section": "5.2", "description": "d", "steps": [{"name": "s", "runn": "simulate"}]})";
  CHECK_THROWS_WITH(ex::load_config((d / "bad.json").string()),
                    Catch::Contains("steps[0].runn") && Catch::Contains("did you mean 'run'"));
  std::ofstream(d / "other.json")
      << R"({"format": "imucal.experiment-config", "version": 1, "name": "wrong", "title": "t",
    "thesis_section": "5.2", "description": "d", "steps": [{"name": "s", "run": "simulate"}]})";
  CHECK_THROWS_WITH(ex::load_config((d / "other.json").string()), Catch::Contains("make them agree"));
  CHECK_THROWS_WITH(ex::load_named(kDir, "spts"), Catch::Contains("unknown experiment 'spts'") &&
                                                      Catch::Contains("did you mean 'spst'") &&
                                                      Catch::Contains("--list"));
  fs::remove_all(d);
}

TEST_CASE("window means average runs of constant truth and drop the rest") {
  const fs::path d = fs::temp_directory_path() / ("imucal-exp-wm-" + std::to_string(::getpid()));
  fs::create_directories(d);
  {
    std::ofstream f(d / "in.csv");
    f << "# rate_hz=200\nt,gx,label,true_gx\n";
    for (int i = 0; i < 10; ++i)
      f << i * 0.005 << "," << 1.0 + 0.1 * (i % 2) << ",a," << 1.0 << "\n";  // 10 rows at 1 rad/s
    for (int i = 0; i < 3; ++i) f << 0.05 + i * 0.005 << ",2,b,nan\n";       // masked truth
    for (int i = 0; i < 5; ++i) f << 0.065 + i * 0.005 << ",3,c,3\n";        // 5 rows: one window
  }
  CHECK(ex::write_window_means((d / "in.csv").string(), (d / "out.csv").string(), 4) == 3);
  const auto c = ex::read_columns((d / "out.csv").string(), {"gx", "true_gx"});
  REQUIRE(c.at("gx").size() == 3);
  CHECK(c.at("gx")[0] == Approx(1.05));
  CHECK(c.at("gx")[1] == Approx(1.05));
  CHECK(c.at("gx")[2] == Approx(3.0));
  CHECK(c.at("true_gx")[2] == Approx(3.0));
  std::ifstream in(d / "out.csv");
  std::string first;
  std::getline(in, first);
  CHECK(first == "# rate_hz=200");
  fs::remove_all(d);
}
