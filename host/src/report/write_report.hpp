// `imucal report -i DIR -o OUT`: every file of DIR the report knows (inputs.hpp) rendered into one
// self-contained page, OUT/index.html, with its PNG figures (figure.hpp, drawn by gnuplot) and the
// experiments' logs beside it: no script, no remote font, style or image, so it views offline.
// Sections in this order: experiment sets, experiments, calibrations, noise (Allan), training,
// evaluations (tables, then the --series plots over time).
// Atomic: the report is built in OUT.tmp.<pid>/ beside OUT and renamed to OUT when complete; an
// existing OUT is replaced only when it is empty or an earlier imucal report (its index.html
// carries <meta name="generator" content="imucal report">), and only after the new one is done.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace imucal::host::report {

struct ReportSummary {
  std::size_t calibrations = 0, allans = 0, trainings = 0, evaluations = 0, series = 0, experiments = 0;
  std::size_t images = 0;
  std::vector<std::string> notes;  // what could not be drawn
};

// Throws InputError when DIR holds nothing the report can render (naming what it looked for),
// when OUT exists and is not a report, or when gnuplot fails.
ReportSummary write_report(const std::filesystem::path& in_dir, const std::filesystem::path& out_dir,
                           const std::string& title);

}  // namespace imucal::host::report
