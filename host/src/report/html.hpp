// The report's HTML, built as text: every piece of data goes through escape() (& < > " '), so a
// file name or a label can never become markup. One page, inline CSS, no script, no remote
// resource (fonts, styles, images all local: the page views offline).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace imucal::host::report {

std::string escape(const std::string& text);

// A table cell: text (escaped when the page is written) or trusted markup made by this module.
struct Cell {
  std::string text;
  bool markup = false;
  bool number = false;  // right-aligned
};
Cell text_cell(const std::string& t);
Cell number_cell(const std::string& t);
Cell markup_cell(const std::string& html);

class Html {
 public:
  void heading(int level, const std::string& text, const std::string& id = "");
  void paragraph(const std::string& text, const std::string& css_class = "");
  void markup(const std::string& html) { body_ += html; }
  void code(const std::string& text);
  void list(const std::vector<std::string>& items);
  // key / value rows (both escaped).
  void facts(const std::vector<std::pair<std::string, std::string>>& rows);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<Cell>>& rows,
             const std::string& caption = "");
  // <figure><img src=FILE alt=ALT><figcaption>CAPTION</figcaption></figure>, FILE relative to the page.
  void image(const std::string& file, const std::string& alt, const std::string& caption, int width_px);
  // The whole page: <!DOCTYPE html>, title, inline CSS, a table of contents of the level-2 headings.
  std::string page(const std::string& title) const;

 private:
  std::string body_;
  std::vector<std::pair<std::string, std::string>> toc_;  // (id, text) of level-2 headings
};

}  // namespace imucal::host::report
