// The report's HTML: see html.hpp.
#include "report/html.hpp"

namespace imucal::host::report {

std::string escape(const std::string& t) {
  std::string o;
  o.reserve(t.size());
  for (char c : t) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

Cell text_cell(const std::string& t) { return {t, false, false}; }
Cell number_cell(const std::string& t) { return {t, false, true}; }
Cell markup_cell(const std::string& html) { return {html, true, false}; }

void Html::heading(int level, const std::string& text, const std::string& id) {
  const std::string h = "h" + std::to_string(level);
  body_ += "<" + h + (id.empty() ? "" : " id=\"" + escape(id) + "\"") + ">" + escape(text) + "</" + h + ">\n";
  if (level == 2 && !id.empty()) toc_.emplace_back(id, text);
}

void Html::paragraph(const std::string& text, const std::string& css_class) {
  body_ += "<p" + (css_class.empty() ? "" : " class=\"" + escape(css_class) + "\"") + ">" + escape(text) +
           "</p>\n";
}

void Html::code(const std::string& text) { body_ += "<pre><code>" + escape(text) + "</code></pre>\n"; }

void Html::list(const std::vector<std::string>& items) {
  if (items.empty()) return;
  body_ += "<ul>\n";
  for (const std::string& i : items) body_ += "<li>" + escape(i) + "</li>\n";
  body_ += "</ul>\n";
}

void Html::facts(const std::vector<std::pair<std::string, std::string>>& rows) {
  body_ += "<table class=\"facts\">\n";
  for (const auto& [k, v] : rows) body_ += "<tr><th>" + escape(k) + "</th><td>" + escape(v) + "</td></tr>\n";
  body_ += "</table>\n";
}

void Html::table(const std::vector<std::string>& header, const std::vector<std::vector<Cell>>& rows,
                 const std::string& caption) {
  body_ += "<table>\n";
  if (!caption.empty()) body_ += "<caption>" + escape(caption) + "</caption>\n";
  body_ += "<thead><tr>";
  for (const std::string& h : header) body_ += "<th>" + escape(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const Cell& c : row) {
      body_ += c.number ? "<td class=\"n\">" : "<td>";
      body_ += c.markup ? c.text : escape(c.text);
      body_ += "</td>";
    }
    body_ += "</tr>\n";
  }
  body_ += "</tbody></table>\n";
}

void Html::image(const std::string& file, const std::string& alt, const std::string& caption, int width_px) {
  body_ += "<figure><img src=\"" + escape(file) + "\" alt=\"" + escape(alt) + "\" width=\"" +
           std::to_string(width_px) + "\"><figcaption>" + escape(caption) + "</figcaption></figure>\n";
}

std::string Html::page(const std::string& title) const {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"generator\" content=\"imucal report\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      escape(title) +
      "</title>\n<style>\n"
      "body{font-family:sans-serif;margin:1.5em auto;max-width:1320px;padding:0 "
      "1em;color:#222;line-height:1.4}\n"
      "h1{font-size:1.6em;border-bottom:2px solid #345}h2{font-size:1.35em;margin-top:2em;"
      "border-bottom:1px solid #bbb}h3{font-size:1.1em;margin-top:1.4em}\n"
      "table{border-collapse:collapse;margin:.6em 0;font-size:.9em}th,td{border:1px solid #ccc;"
      "padding:.2em .5em;vertical-align:top}th{background:#eef2f6;text-align:left}td.n{text-align:right;"
      "font-variant-numeric:tabular-nums;white-space:nowrap}\n"
      "table.facts th{width:14em}caption{text-align:left;font-weight:bold;padding:.3em 0}\n"
      "figure{margin:1em 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}"
      "figcaption{font-size:.85em;color:#555;max-width:1100px}\n"
      "td code{white-space:pre-wrap;word-break:break-all;font-size:.85em}\n"
      "pre{background:#f5f5f5;padding:.5em;overflow-x:auto;font-size:.85em}p.note{color:#555;font-size:.9em}"
      "\n"
      "p.warn{background:#fff4e0;border-left:4px solid #e90;padding:.3em .6em}nav ul{columns:2}\n"
      "</style>\n</head>\n<body>\n<h1>" +
      escape(title) + "</h1>\n";
  if (toc_.size() > 1) {
    s += "<nav><ul>\n";
    for (const auto& [id, text] : toc_)
      s += "<li><a href=\"#" + escape(id) + "\">" + escape(text) + "</a></li>\n";
    s += "</ul></nav>\n";
  }
  return s + body_ + "</body>\n</html>\n";
}

}  // namespace imucal::host::report
