// The report as a document, before it is Markdown or HTML: sections of facts, notes, tables and
// figures, and the two renderers (the same bytes each time).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grove::app {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Section {
  std::string title;
  std::vector<std::pair<std::string, std::string>> facts;              // label, value
  std::vector<std::pair<std::string, Table>> tables;                   // caption, table
  std::vector<std::string> notes;                                      // what drives the numbers, a sentence per stage
  std::vector<std::pair<std::filesystem::path, std::string>> figures;  // relative to the report, with its caption
  std::string view_html;                                               // a run's 3-D view (report_viewer.h)
  std::string after;                                                   // closing paragraph (plain text)
  bool result_folder = true;                                           // a run or sweep (else a page's own section)
};

std::string Markdown(const std::vector<Section>& sections, const std::string& title);
std::string HtmlPage(const std::vector<Section>& sections, const std::string& title);
std::string HtmlText(const std::string& text);  // & < > " escaped

}  // namespace grove::app
