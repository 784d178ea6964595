#include "app/report_document.h"

#include <sstream>

#include "core/version.h"

namespace grove::app {
namespace {

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string HtmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Markdown(const std::vector<Section>& sections, const std::string& title) {
  std::ostringstream md;
  md << "# " << title << "\n\nMade by `grove report` (grove " << core::kVersion << ") from the run and sweep folders alone.\n";
  for (const Section& s : sections) {
    md << "\n## " << s.title << "\n\n";
    for (const auto& [label, value] : s.facts) md << "- " << label << ": `" << value << "`\n";
    if (!s.notes.empty()) md << "\n*What drives these numbers*\n\n";
    for (const std::string& note : s.notes) md << "- " << note << "\n";
    for (const auto& [caption, t] : s.tables) {
      md << "\n**" << caption << "**\n\n|";
      for (const std::string& h : t.header) md << " " << MarkdownCell(h) << " |";
      md << "\n|";
      for (size_t c = 0; c < t.header.size(); ++c) md << (c == 0 ? " --- |" : " ---: |");
      md << "\n";
      for (const auto& row : t.rows) {
        md << "|";
        for (const std::string& cell : row) md << " " << MarkdownCell(cell) << " |";
        md << "\n";
      }
    }
    if (s.tables.empty() && s.result_folder) md << "\nNo headline metrics in this folder.\n";
    for (const auto& [f, caption] : s.figures)
      md << "\n![" << f.stem().string() << "](" << f.string() << ")\n\n*" << caption << "*\n";
    if (!s.after.empty()) md << "\n" << s.after << "\n";
  }
  return md.str();
}

std::string HtmlPage(const std::vector<Section>& sections, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << HtmlText(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em}"
    << "table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #ccc;padding:.2em .5em}"
    << "td{text-align:right}td:first-child{text-align:left}figure{display:inline-block;vertical-align:top;margin:.5em;max-width:"
       "34em}"
    << "figcaption{font-size:.85em;color:#333}td.text{text-align:left;max-width:28em}"
    << "img{max-width:34em}code{background:#f4f4f4}</style>\n</head>\n<body>\n"
    << "<h1>" << HtmlText(title) << "</h1>\n<p>Made by <code>grove report</code> (grove " << core::kVersion
    << ") from the run and sweep folders alone.</p>\n";
  for (const Section& s : sections) {
    h << "<h2>" << HtmlText(s.title) << "</h2>\n<ul>\n";
    for (const auto& [label, value] : s.facts)
      h << "<li>" << HtmlText(label) << ": <code>" << HtmlText(value) << "</code></li>\n";
    h << "</ul>\n";
    if (!s.notes.empty()) h << "<p><em>What drives these numbers</em></p>\n<ul class=\"notes\">\n";
    for (const std::string& note : s.notes) h << "<li>" << HtmlText(note) << "</li>\n";
    if (!s.notes.empty()) h << "</ul>\n";
    for (const auto& [caption, t] : s.tables) {
      h << "<table>\n<caption>" << HtmlText(caption) << "</caption>\n<tr>";
      for (const std::string& c : t.header) h << "<th>" << HtmlText(c) << "</th>";
      h << "</tr>\n";
      for (const auto& row : t.rows) {
        h << "<tr>";
        for (const std::string& cell : row) h << "<td>" << HtmlText(cell) << "</td>";
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
    if (s.tables.empty() && s.result_folder) h << "<p>No headline metrics in this folder.</p>\n";
    for (const auto& [f, caption] : s.figures) {
      h << "<figure><img src=\"" << HtmlText(f.string()) << "\" alt=\"" << HtmlText(f.stem().string()) << "\"><figcaption>"
        << HtmlText(caption) << "</figcaption></figure>\n";
    }
    if (!s.after.empty()) h << "<p>" << HtmlText(s.after) << "</p>\n";
    h << s.view_html;
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace grove::app
