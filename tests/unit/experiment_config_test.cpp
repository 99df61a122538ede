// experiments/thesis configs and the scale variables: every shipped config loads, ${S:x} / ${E:n}
// / ${N:n} expand as documented (docs/experiments.md), unknown keys and names are refused with the
// nearest valid one, window means average runs of constant truth, and the figure kinds (rate,
// angle, signal) give block means, the integrated error and the columns themselves with units.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "experiment/config.hpp"
#include "experiment/csv_columns.hpp"
#include "experiment/figures.hpp"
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
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  CHECK(first == "# rate_hz=50");  // the means' nominal rate: one per 4 samples of 200 Hz
  CHECK(second == "# window_means_samples=4");
  fs::remove_all(d);
}

TEST_CASE("figures: rate and signal block means, angle integral, one unit per signal figure") {
  const fs::path d = fs::temp_directory_path() / ("imucal-exp-fig-" + std::to_string(::getpid()));
  fs::create_directories(d / "apply");
  {
    std::ofstream f(d / "apply/x.csv");
    f << "# rate_hz=10\nt,gz,ay,true_gz,true_ay,true_heading\n";
    for (int i = 0; i < 40; ++i)  // gz = truth + 0.5 rad/s: the error integrates to 0.5 t
      f << i * 0.1 << "," << (i + 0.5) << "," << 2 * i << "," << i << ",9.8," << 0.1 * i << "\n";
  }
  const nlohmann::json specs = nlohmann::json::parse(R"([
    {"id": "r", "quantity": "rate", "channels": ["gz"], "sources": [{"csv": "apply/x.csv", "label": "net"}], "max_points": 10},
    {"id": "a", "quantity": "angle", "channels": ["gz"], "sources": [{"csv": "apply/x.csv", "label": "net"}], "max_points": 100},
    {"id": "s", "quantity": "signal", "channels": ["gz", "true_gz"], "sources": [{"csv": "apply/x.csv", "label": "run"}], "max_points": 10},
    {"id": "h", "quantity": "signal", "channels": ["true_heading"], "sources": [{"csv": "apply/x.csv", "label": "run"}], "max_points": 10}])");
  const auto figs = ex::build_figures(specs, d.string(), "test");
  REQUIRE(figs.size() == 4);
  const auto r = ex::read_columns((d / "series/r.csv").string(), {"t", "err_1_gz"});
  REQUIRE(r.at("t").size() == 10);  // blocks of 4 samples
  for (double e : r.at("err_1_gz")) CHECK(e == Approx(0.5));
  CHECK(figs[0]["y"][0]["unit"] == "rad/s");
  const auto a = ex::read_columns((d / "series/a.csv").string(), {"t", "err_1_gz"});
  REQUIRE(a.at("t").size() == 40);
  for (std::size_t i = 0; i < 40; ++i) CHECK(a.at("err_1_gz")[i] == Approx(0.5 * a.at("t")[i]).margin(1e-12));
  CHECK(figs[1]["y"][0]["unit"] == "rad");
  const auto s = ex::read_columns((d / "series/s.csv").string(), {"t", "sig_1_gz", "sig_1_true_gz"});
  CHECK(s.at("sig_1_gz")[1] == Approx(6.0));       // mean of 4.5 .. 7.5
  CHECK(s.at("sig_1_true_gz")[1] == Approx(5.5));  // mean of 4 .. 7
  CHECK(figs[2]["y"][1]["unit"] == "rad/s");
  CHECK(figs[2]["y"][1]["label"] == "run, true_gz");
  CHECK(figs[3]["y"][0]["unit"] == "rad");
  const auto mixed = nlohmann::json::parse(
      R"([{"id": "m", "quantity": "signal", "channels": ["gz", "ay"], "sources": [{"csv": "apply/x.csv", "label": "run"}]}])");
  CHECK_THROWS_WITH(ex::build_figures(mixed, d.string(), "test"), Catch::Contains("one unit per figure"));
  const auto bad = nlohmann::json::parse(
      R"([{"id": "b", "quantity": "signal", "channels": ["temp"], "sources": [{"csv": "apply/x.csv", "label": "run"}]}])");
  CHECK_THROWS_WITH(ex::build_figures(bad, d.string(), "test"), Catch::Contains("true_heading"));
  fs::remove_all(d);
}
