// ReportContext: figures and copied logs of the report being built (sections.hpp).
#include "report/sections.hpp"

#include <fstream>

#include "io/errors.hpp"

namespace imucal::host::report {

namespace fs = std::filesystem;

std::string anchor(const std::string& kind, const std::string& rel) {
  std::string s = kind + "-";
  for (char c : rel) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return s;
}

std::string ReportContext::unique_stem(const std::string& base) {
  std::string s;
  for (char c : base) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return "fig" + std::to_string(++counter_) + "-" + s.substr(0, 40);
}

void ReportContext::figure(const Figure& fig, const std::string& stem, const std::string& alt,
                           const std::string& caption) {
  bool any = false;
  int cols = 0;
  for (const Panel& p : fig.panels) {
    if (has_data(p)) {
      any = true;
      ++cols;
    }
  }
  if (!any) {
    html.paragraph("No figure for " + alt + ": the file has no finite values to plot.", "warn");
    notes.push_back(alt + ": nothing to plot");
    return;
  }
  const std::string name = unique_stem(stem);
  const std::string bytes = render_figure(job, fig, name, (out / (name + ".png")).string());
  {
    std::ofstream f(out / (name + ".png"), std::ios::binary);
    f << bytes;
    if (!f) throw InputError((out / (name + ".png")).string() + ": cannot write");
  }
  images.push_back(name + ".png");
  const int width = fig.panel_width * std::min(fig.columns, cols);
  html.image(name + ".png", alt, caption, std::min(width, 1280));
}

std::string ReportContext::copy_text(const fs::path& src, const std::string& dest) {
  std::ifstream f(src, std::ios::binary);
  if (!f) return "";
  constexpr std::size_t kMax = 2u << 20;
  std::string text(kMax + 1, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(f.gcount()));
  if (text.size() > kMax) {
    text.resize(kMax);
    text += "\n[imucal report: cut at 2 MB; the whole log is " + src.string() + "]\n";
  }
  const fs::path to = out / dest;
  fs::create_directories(to.parent_path());
  std::ofstream o(to, std::ios::binary);
  o << text;
  if (!o) throw InputError(to.string() + ": cannot write");
  return dest;
}

}  // namespace imucal::host::report
