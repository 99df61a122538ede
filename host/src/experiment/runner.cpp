// The experiment runner (runner.hpp).
#include "experiment/runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "experiment/csv_columns.hpp"
#include "experiment/figures.hpp"
#include "experiment/run_child.hpp"
#include "experiment/substitute.hpp"
#include "experiment/summary.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace imucal::host::experiment {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

std::string two_digits(std::size_t i) {
  char b[24];
  std::snprintf(b, sizeof b, "%02zu", i);
  return b;
}

std::string fmt_scale(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Removes the staging folder unless released (a failure keeps it as DIR.failed for its logs).
struct Staging {
  fs::path dir, failed;
  bool done = false;
  ~Staging() {
    if (done) return;
    std::error_code ec;
    fs::remove_all(failed, ec);
    fs::rename(dir, failed, ec);
    if (ec) fs::remove_all(dir, ec);
  }
};

}  // namespace

RunResult run_experiment(const Config& c, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path out = fs::absolute(o.out_dir).lexically_normal();
  std::error_code ec;
  if (fs::exists(out, ec) && !o.force)
    throw InputError(out.string() +
                     ": exists already: remove it, choose another -o, or give --force to replace it after "
                     "the run succeeds");
  fs::create_directories(out.parent_path(), ec);
  if (ec) throw InputError(out.parent_path().string() + ": cannot create: " + ec.message());
  Staging st;
  st.dir = out.string() + ".tmp." + std::to_string(::getpid());
  st.failed = out.string() + ".failed";
  fs::remove_all(st.dir, ec);
  fs::create_directories(st.dir / "logs", ec);
  if (ec) throw InputError(st.dir.string() + ": cannot create: " + ec.message());
  const std::string exe = self_executable();

  ojson steps = ojson::array();
  for (std::size_t i = 0; i < c.steps.size(); ++i) {
    const Step& s = c.steps[i];
    const std::string log = "logs/" + two_digits(i + 1) + "-" + s.name + ".log";
    const std::string where = c.source + ": step '" + s.name + "'";
    for (const auto& f : s.outputs) fs::create_directories((st.dir / f).parent_path(), ec);
    const auto ts = std::chrono::steady_clock::now();
    std::string command;
    if (!o.quiet) {
      std::printf("[%zu/%zu] %s ... ", i + 1, c.steps.size(), s.name.c_str());
      std::fflush(stdout);
    }
    if (s.kind == Step::Kind::kRun) {
      const std::string args = expand(s.run, o.scale, where);
      command = "imucal " + args;
      const int rc = run_child(exe, split_args(args), st.dir.string(), (st.dir / log).string(), o.nice);
      if (rc != 0) {
        std::string last;
        try {
          const std::string text = read_file((st.dir / log).string());
          std::size_t e = text.find_last_not_of("\n");
          if (e != std::string::npos) {
            const std::size_t b = text.rfind('\n', e);
            last =
                text.substr(b == std::string::npos ? 0 : b + 1, e - (b == std::string::npos ? 0 : b + 1) + 1);
          }
        } catch (const std::exception&) {
        }
        if (!o.quiet) std::printf("failed\n");
        throw InputError("experiment " + c.name + ": step " + std::to_string(i + 1) + " '" + s.name + "' (" +
                         command + ") failed with exit status " + std::to_string(rc) + "; its log: " +
                         (st.failed / log).string() + (last.empty() ? "" : "; last line: " + last));
      }
    } else if (s.kind == Step::Kind::kWrite) {
      const nlohmann::json doc = expand_json(s.json, o.scale, where);
      command = "write " + s.write_path;
      write_file_atomic((st.dir / s.write_path).string(), doc.dump(2) + "\n");
      write_file_atomic((st.dir / log).string(), "wrote " + s.write_path + "\n");
    } else {
      command = "window-means " + s.means_input + " " + s.means_output + " " + fmt_scale(s.means_samples);
      const std::size_t rows =
          write_window_means((st.dir / s.means_input).string(), (st.dir / s.means_output).string(),
                             std::size_t(s.means_samples));
      write_file_atomic((st.dir / log).string(), "window means of " + fmt_scale(s.means_samples) +
                                                     " samples: " + s.means_input + " -> " + s.means_output +
                                                     ", " + std::to_string(rows) + " rows\n");
    }
    for (const auto& f : s.outputs)
      if (!fs::exists(st.dir / f, ec))
        throw InputError("experiment " + c.name + ": step " + std::to_string(i + 1) + " '" + s.name +
                         "' left no " + f +
                         " (the config lists it among its outputs); its log: " + (st.failed / log).string());
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    if (!o.quiet) std::printf("%.1f s\n", secs);
    steps.push_back(ojson{
        {"name", s.name}, {"command", command}, {"log", log}, {"outputs", s.outputs}, {"seconds", secs}});
  }

  ojson tables = build_tables(c.tables, st.dir.string(), c.source);
  ojson figures = build_figures(c.figures, st.dir.string(), c.source);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ojson scale{{"factor", c.scale_factor * o.scale},
              {"note", o.scale == 1.0 ? c.scale_note
                                      : c.scale_note + "; then x " + fmt_scale(o.scale) + " (--scale " +
                                            fmt_scale(o.scale) + ")"}};
  ojson doc{{"format", "imucal.experiment"},
            {"version", 1},
            {"name", c.name},
            {"title", c.title},
            {"thesis_section", c.thesis_section},
            {"thesis_reference", c.thesis_reference},
            {"description", c.description},
            {"scale", scale},
            {"command", o.command},
            {"imucal_version", o.version},
            {"seconds", seconds},
            {"tables", tables},
            {"figures", figures},
            {"steps", steps}};
  write_file_atomic((st.dir / "experiment.json").string(), doc.dump(1) + "\n");

  // Commit: the new folder replaces DIR (an old DIR, with --force, only now).
  const fs::path old = out.string() + ".old." + std::to_string(::getpid());
  const bool had = fs::exists(out, ec);
  if (had) {
    fs::rename(out, old, ec);
    if (ec) throw InputError(out.string() + ": cannot move the old folder aside: " + ec.message());
  }
  fs::rename(st.dir, out, ec);
  if (ec) {
    std::error_code ec2;
    if (had) fs::rename(old, out, ec2);
    throw InputError(out.string() + ": cannot rename " + st.dir.string() + " to it: " + ec.message());
  }
  st.done = true;
  if (had) fs::remove_all(old, ec);
  fs::remove_all(st.failed, ec);
  RunResult res;
  res.seconds = seconds;
  res.tables = tables.size();
  res.figures = figures.size();
  res.steps = steps.size();
  return res;
}

}  // namespace imucal::host::experiment
