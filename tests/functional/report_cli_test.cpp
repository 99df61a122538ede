// `imucal report` end to end on a run directory of ordinary outputs (report_run_dir.hpp): one
// section per kind, every image a PNG beside the page, no remote resource, text escaped, units in
// the tables; the refusals (nothing to render, an -o that is not a report) and the replacement of
// an earlier report. Also the two outputs the plots need: evaluate --series (its window means give
// exactly the JSON's rms_window) and calibrate's per-pose residuals (their sample-weighted RMS is
// quality.*.residual_rms), and allan --plot through the shared gnuplot driver.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "report_run_dir.hpp"

namespace fs = std::filesystem;

namespace {

bool is_png(const std::string& path) { return cli::slurp(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) out.push_back(c);
  return out;
}

}  // namespace

TEST_CASE("report renders calibration, noise, training and evaluation", "[report]") {
  cli::TempDir dir;
  const std::string run = report_test::make_run_dir(dir, true);

  // evaluate --series: the RMS of its window-mean errors is the JSON's rms_window, per row and axis.
  const nlohmann::json ev = nlohmann::json::parse(cli::slurp(run + "/eval.json"));
  std::ifstream series(run + "/series.csv");
  std::string line;
  std::getline(series, line);
  CHECK(line.rfind("# imucal evaluate --series", 0) == 0);
  std::getline(series, line);
  CHECK(line == "test,row,t_s,gx,gy,gz,ax,ay,az,true_gx,true_gy,true_gz,true_ax,true_ay,true_az");
  std::map<std::string, std::vector<double>> sq;  // row -> sum of squared window errors, gx and ax
  std::map<std::string, int> windows;
  while (std::getline(series, line)) {
    const std::vector<std::string> c = split(line);
    REQUIRE(c.size() == 15);
    auto& s = sq[c[1]];
    s.resize(2);
    const double eg = std::stod(c[3]) - std::stod(c[9]), ea = std::stod(c[6]) - std::stod(c[12]);
    s[0] += eg * eg;
    s[1] += ea * ea;
    ++windows[c[1]];
  }
  const nlohmann::json& rows = ev["tests"][0]["rows"];
  REQUIRE(rows.size() == sq.size());
  for (const nlohmann::json& r : rows) {
    const std::string name = r["name"];
    INFO(name);
    REQUIRE(windows[name] == ev["tests"][0]["windows"].get<int>());
    const double gx = std::sqrt(sq[name][0] / windows[name]) * 180.0 / M_PI * 3600.0;
    const double ax = std::sqrt(sq[name][1] / windows[name]) / 9.80665e-6;
    CHECK(gx == Approx(r["gyro"]["x"]["rms_window_deg_h"].get<double>()).epsilon(1e-6));
    CHECK(ax == Approx(r["accel"]["x"]["rms_window_ug"].get<double>()).epsilon(1e-6));
  }

  // calibrate's per-pose residuals: their sample-weighted RMS is quality.*.residual_rms.
  const nlohmann::json cal =
      nlohmann::json::parse(cli::slurp(run + "/demo/xsens-mti-g-710-default.cal.json"));
  for (const char* s : {"gyro", "accel"}) {
    for (int i = 0; i < 3; ++i) {
      double num = 0, den = 0;
      for (const nlohmann::json& p : cal["quality"]["poses"]) {
        const nlohmann::json& r = p[std::string(s) + "_residual"][i];
        if (r.is_null()) continue;
        num += p["samples"].get<double>() * r.get<double>() * r.get<double>();
        den += p["samples"].get<double>();
      }
      INFO(s << " " << i);
      CHECK(std::sqrt(num / den) == Approx(cal["quality"][s]["residual_rms"][i].get<double>()).epsilon(1e-9));
    }
  }
  for (const nlohmann::json& p : cal["quality"]["poses"]) {
    if (p["label"].get<std::string>().rfind("rot_", 0) == 0)
      CHECK(!p.contains("gravity_residual_m_s2"));
    else
      CHECK(std::abs(p["gravity_residual_m_s2"].get<double>()) < 1e-3);  // m/s^2: a good fit
  }

  // A folder whose name is markup: shown escaped, never as markup.
  fs::create_directories(run + "/a<b>&\"c");
  fs::copy_file(run + "/demo/xsens-mti-g-710-default.cal.json", run + "/a<b>&\"c/x.cal.json");

  const std::string out = dir / "rep";
  cli::Result r = cli::run("report -i '" + run + "' -o '" + out + "/'", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("2 calibration, 1 noise, 1 training, 1 evaluation (1 over time), 0 experiment") !=
        std::string::npos);
  const std::string html = cli::slurp(out + "/index.html");
  CHECK(html.find("<meta name=\"generator\" content=\"imucal report\">") != std::string::npos);
  CHECK(html.find("a&lt;b&gt;&amp;&quot;c/x.cal.json") != std::string::npos);
  CHECK(html.find("a<b>") == std::string::npos);
  // Self-contained: no remote URL anywhere, every image a PNG file beside the page.
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  const std::regex img("<img src=\"([^\"]+)\"");
  int images = 0;
  for (std::sregex_iterator it(html.begin(), html.end(), img), end; it != end; ++it) {
    const std::string src = (*it)[1];
    INFO(src);
    CHECK(src.find('/') == std::string::npos);
    CHECK(is_png(out + "/" + src));
    ++images;
  }
  // 2 calibrations (residuals), Allan, training, accel and gyro (vs and minus reference).
  CHECK(images == 2 + 1 + 1 + 4);
  // Units in what the page shows.
  for (const char* s :
       {"gyro bias x", "deg/h", "ug", "ppm", "mrad", "1-sigma", "Overlapping Allan deviation",
        "bias bounds +-0.049 m/s", "+-0.0034 rad/s", "gyro x [deg/h]", "/ oracle [1]", "Pose geometry",
        "Every one of the twelve poses was observed", "train_rmse_&lt;output&gt;"}) {
    INFO(s);
    CHECK(html.find(s) != std::string::npos);
  }
  // Again over the earlier report: replaced, nothing left beside it.
  r = cli::run("report -i '" + run + "' -o '" + out + "'", dir);
  CHECK(r.status == 0);
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    CHECK(name.find("rep.") == std::string::npos);
  }

  // allan --plot still draws through the shared driver.
  r = cli::run("allan -i '" + (dir / "static.csv") + "' -o '" + (dir / "a2.json") + "' --plot '" +
                   (dir / "a2.png") + "'",
               dir);
  CHECK(r.status == 0);
  CHECK(is_png(dir / "a2.png"));
}

TEST_CASE("report refuses a folder with nothing to render and an -o that is not a report", "[report]") {
  cli::TempDir dir;
  fs::create_directories(dir / "empty/sub");
  cli::write_text(dir / "empty/sub/notes.json", R"({"format": "something.else"})");
  cli::write_text(dir / "empty/data.csv", "a,b\n1,2\n");
  cli::Result r = cli::run("report -i '" + (dir / "empty") + "' -o '" + (dir / "out") + "'", dir);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK(r.err.find("nothing imucal report can render") != std::string::npos);
  for (const char* s : {"imucal.calibration", "imucal.allan", "imucal.evaluation", "imucal.model",
                        "imucal.experiment", "MODEL.train.csv", "--series", "found 2 .json/.csv file(s)"}) {
    INFO(s);
    CHECK(r.err.find(s) != std::string::npos);
  }
  CHECK(!cli::exists(dir / "out"));

  // An existing folder that is not a report is never replaced.
  fs::create_directories(dir / "mine");
  cli::write_text(dir / "mine/keep.txt", "mine");
  fs::create_directories(dir / "in");
  cli::write_text(dir / "in/cal.json",
                  cli::slurp(IMUCAL_SOURCE_DIR "/models/xsens-mti-g-710-default.cal.json"));
  r = cli::run("report -i '" + (dir / "in") + "' -o '" + (dir / "mine") + "'", dir);
  CHECK(r.status == 1);
  CHECK(r.err.find("is not an imucal report") != std::string::npos);
  CHECK(cli::slurp(dir / "mine/keep.txt") == "mine");
  CHECK(!cli::exists(dir / "mine/index.html"));
}
