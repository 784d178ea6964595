// The YAML text of every file the user writes, loaded as the YAML standard has it: what
// yaml-cpp alone would take silently (a key given twice, a second document, bytes that are not
// printable UTF-8, nesting or aliases without bound) is refused with its line and column.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>

#include "core/config.h"
#include "core/file_io.h"

namespace grove::core {

namespace {

constexpr int kMaxYamlDepth = 64;         // a scenario nests a handful of levels
constexpr long kMaxYamlValues = 1000000;  // each use of an alias counts its values again
constexpr const char* kTooDeep = "nested more than 64 levels deep (a scenario needs a handful)";

// Byte `at` of `text` as a 1-based line and column.
Problem At(const std::string& file, std::string_view text, size_t at, std::string message) {
  const std::string_view before = text.substr(0, at);
  const size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
  const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  return Problem{file, line, static_cast<int>(at - line_start) + 1, "", std::move(message)};
}

// YAML text is printable Unicode (YAML 1.2, 5.1): no NUL or other control byte but tab and the
// line breaks, and UTF-8 here. yaml-cpp takes such bytes silently or misreads them.
void CheckYamlBytes(const std::string& text, const std::string& file) {
  static const char kHex[] = "0123456789abcdef";
  for (size_t i = 0; i < text.size();) {
    const auto u = static_cast<unsigned char>(text[i]);
    const std::string hex = std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
    if (u == 0) throw InputError(At(file, text, i, "a NUL byte (\\x00): YAML text may not hold one"));
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f) {
      throw InputError(At(file, text, i, "a control byte (" + hex + "): YAML text may not hold one"));
    }
    const size_t n = Utf8SequenceAt(text, i);
    if (n == 0) throw InputError(At(file, text, i, "byte " + hex + " is not UTF-8: save the file as UTF-8"));
    i += n;
  }
}

// The line where a second document starts, 0 if there is none: a `---` after content, or content
// after a `...`. (A marker at a line's start cannot be inside a scalar: YAML forbids it there.)
int SecondDocumentLine(const std::string& text) {
  LineCursor lines(text);
  std::string_view line;
  bool content = false, ended = false;
  const auto marker = [](std::string_view l, std::string_view m) {
    return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t');
  };
  while (lines.Next(&line)) {
    if (marker(line, "---") && content) return lines.number();
    if (marker(line, "...")) {
      ended = content;
      continue;
    }
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#' || line[first] == '%' || marker(line, "---")) continue;
    if (ended) return lines.number();
    content = true;
  }
  return 0;
}

// What yaml-cpp lets through that YAML forbids or that would lose data: a key given twice in a
// mapping (the reader would see only the first), nesting past kMaxYamlDepth, and aliases that
// expand past kMaxYamlValues.
// `at`: the nearest key's place (an alias's own node stands where its anchor is).
void CheckYamlNode(const YAML::Node& node, const std::string& file, const std::string& path, const YAML::Mark& at, int depth,
                   long* budget) {
  if (--*budget < 0) {
    throw InputError(Problem{file, at.line + 1, at.column + 1, path,
                             "the document expands to more than 1000000 values (each use of an alias counts again)"});
  }
  if (depth > kMaxYamlDepth) throw InputError(Problem{file, at.line + 1, at.column + 1, path, kTooDeep});
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckYamlNode(item, file, path, at, depth + 1, budget);
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> lines;  // each key's first line
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string child = path.empty() ? key : path + "." + key;
    const YAML::Mark key_at = kv.first.Mark();
    if (kv.first.IsScalar() && !lines.emplace(key, key_at.line + 1).second) {
      throw InputError(Problem{file, key_at.line + 1, key_at.column + 1, child,
                               "given twice in one mapping (first on line " + std::to_string(lines[key]) +
                                   "); YAML allows a key once, and only the first would be read"});
    }
    CheckYamlNode(kv.second, file, child, key_at, depth + 1, budget);
  }
}

}  // namespace

YAML::Node LoadYaml(const std::string& text, const std::string& file) {
  CheckYamlBytes(text, file);
  // yaml-cpp reads the first document (its LoadAll can loop for ever on a stray ',').
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(Problem{file, e.mark.line + 1, e.mark.column + 1, "", kTooDeep});
  } catch (const YAML::Exception& e) {
    throw InputError(Problem{file, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg});
  }
  if (const int line = SecondDocumentLine(text); line > 0) {
    throw InputError(Problem{file, line, 1, "",
                             "a second YAML document (after '---' or '...'): a file holds one, and the rest would be ignored"});
  }
  long budget = kMaxYamlValues;
  CheckYamlNode(root, file, "", root.Mark(), 0, &budget);
  return root;
}

std::string YamlQuoted(std::string_view text) {
  YAML::Emitter out;
  out << YAML::SingleQuoted << std::string(text);
  return out.c_str();
}

}  // namespace grove::core
