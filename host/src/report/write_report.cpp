// The report as a whole: see write_report.hpp.
#include "report/write_report.hpp"

#include <unistd.h>

#include <fstream>
#include <map>

#include "io/errors.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

namespace fs = std::filesystem;

bool is_report_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_empty(dir, ec)) return true;
  std::ifstream f(dir / "index.html");
  std::string head(2048, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  return head.find("<meta name=\"generator\" content=\"imucal report\">") != std::string::npos;
}

std::string nothing_found(const fs::path& dir, const Inputs& in) {
  std::string s =
      dir.string() + ": nothing imucal report can render: it looks (up to " + std::to_string(kMaxDepth) +
      " folders deep) for JSON files whose \"format\" is imucal.calibration (calibrate -o), "
      "imucal.allan (allan -o OUT.json), imucal.evaluation (evaluate --json), imucal.model (train -o), "
      "imucal.experiment or imucal.experiment-set (experiment -o), training logs (MODEL.train.csv) "
      "and evaluate --series CSVs; it found " +
      std::to_string(in.files_seen) + " .json/.csv file(s), none of them one of these";
  if (!in.skipped.empty()) s += " (skipped: " + in.skipped.front() + ")";
  return s + ": pass the folder those commands wrote into";
}

}  // namespace

ReportSummary write_report(const fs::path& in_dir, const fs::path& out_arg, const std::string& title) {
  fs::path out = out_arg;
  if (out.filename().empty()) out = out.parent_path();  // "OUT/"
  if (out.empty()) throw InputError("report: -o needs a directory name");
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw InputError(out.string() + ": exists and is not a directory: -o names the report's folder");
    if (!is_report_dir(out))
      throw InputError(
          out.string() +
          ": exists and is not an imucal report (no index.html written by imucal report): choose a new "
          "-o folder, or empty this one");
  }
  const Inputs in = find_inputs(in_dir, fs::exists(out, ec) ? out : fs::path());
  if (in.empty()) throw InputError(nothing_found(in_dir, in));

  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = parent / (out.filename().string() + ".tmp." + pid);
  fs::remove_all(tmp, ec);
  if (!fs::create_directories(tmp, ec))
    throw InputError(tmp.string() + ": cannot create the report's temporary folder: " + ec.message());
  ReportSummary sum;
  try {
    const GnuplotJob job("report");
    Html html;
    ReportContext c(in, html, job, tmp);
    html.paragraph(
        "Made by imucal report from " + in_dir.string() + " (" + std::to_string(in.files_seen) +
            " .json/.csv files looked at). Units: SI in the files; the tables and plots give rates in "
            "deg/h (or rad/s where the thesis does), specific force in ug (or m/s^2), scale factors in "
            "ppm and non-orthogonality in mrad.",
        "note");
    for (const JsonInput& s : in.experiment_sets) experiment_set_section(c, s);
    for (const JsonInput& e : in.experiments) experiment_section(c, e);
    for (const JsonInput& cal : in.calibrations) calibration_section(c, cal);
    for (const JsonInput& a : in.allans) allan_section(c, a);
    // A model and its log: MODEL.json with MODEL.train.csv beside it.
    std::map<std::string, const CsvInput*> logs;
    for (const CsvInput& l : in.training_logs) logs[l.path.lexically_normal().string()] = &l;
    for (const JsonInput& m : in.models) {
      fs::path lp = m.path;
      lp.replace_extension(".train.csv");
      const auto it = logs.find(lp.lexically_normal().string());
      const CsvInput* log = it == logs.end() ? nullptr : it->second;
      if (log) logs.erase(it);
      training_section(c, &m, log);
    }
    for (const auto& [path, log] : logs) training_section(c, nullptr, log);
    std::vector<const JsonInput*> evals;
    for (const JsonInput& e : in.evaluations) evals.push_back(&e);
    std::vector<const CsvInput*> series;
    for (const CsvInput& s : in.series) series.push_back(&s);
    evaluation_section(c, evals, series);
    {
      std::ofstream f(tmp / "index.html", std::ios::binary);
      f << html.page(title);
      f.close();
      if (!f) throw InputError((tmp / "index.html").string() + ": cannot write");
    }
    sum.calibrations = in.calibrations.size();
    sum.allans = in.allans.size();
    sum.trainings = in.models.size() + logs.size();
    sum.evaluations = in.evaluations.size();
    sum.series = in.series.size();
    sum.experiments = in.experiments.size();
    sum.images = c.images.size();
    sum.notes = c.notes;
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  // Into place: the old report (if any) moved aside first, removed once the new one is there.
  const fs::path old = parent / (out.filename().string() + ".old." + pid);
  const bool had = fs::exists(out, ec);
  if (had) {
    fs::rename(out, old, ec);
    if (ec) {
      fs::remove_all(tmp, ec);
      throw InputError(out.string() + ": cannot replace the earlier report: " + ec.message());
    }
  }
  fs::rename(tmp, out, ec);
  if (ec) {
    const std::string why = ec.message();
    if (had) fs::rename(old, out, ec);
    fs::remove_all(tmp, ec);
    throw InputError(out.string() + ": cannot move the report into place: " + why);
  }
  if (had) fs::remove_all(old, ec);
  return sum;
}

}  // namespace imucal::host::report
