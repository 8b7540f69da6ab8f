// The case file as text: the checks before yaml-cpp sees it, and the parse into one YAML map.
#include "common/cases/case_loader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <vector>

namespace psm::cases::loader {

/// Case files are small text files: refuse what YAML does not allow (C0 control characters
/// other than tab, newline and carriage return, NUL included) before yaml-cpp sees it; yaml-cpp
/// 0.7 hangs on some such input (found by the fuzz target, scripts/fuzz.sh).
void check_text(const std::string& text, const std::string& file) {
  constexpr std::size_t kMaxBytes = 1 << 20;
  if (text.size() > kMaxBytes)
    throw CaseError(file, "", "",
                    "the file is " + std::to_string(text.size()) +
                        " bytes; a case file has at most 1 MiB");
  // Valid UTF-8 only (YAML is Unicode; yaml-cpp 0.7 hangs on some invalid sequences).
  for (std::size_t i = 0, line_no = 1, col = 1; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int n = c < 0x80           ? 0
                  : (c >> 5) == 0x6  ? 1
                  : (c >> 4) == 0xe  ? 2
                  : (c >> 3) == 0x1e ? 3
                                     : -1;
    bool ok = n >= 0 && i + n < text.size() + (n == 0 ? 1 : 0);
    for (int k = 1; ok && k <= n; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok && n == 1) ok = c >= 0xc2; // no overlong two-byte forms
    if (!ok)
      throw CaseError(file, "", "",
                      "line " + std::to_string(line_no) + ", column " + std::to_string(col) +
                          ": not valid UTF-8 (a case file is UTF-8 text)");
    if (c == '\n')
      ++line_no, col = 1;
    else
      ++col;
    i += 1 + n;
  }
  int line = 1, column = 1;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw CaseError(file, "", "",
                      "line " + std::to_string(line) + ", column " + std::to_string(column) +
                          ": control character " + hex + " is not allowed in a case file");
    }
    if (c == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  // yaml-cpp 0.7 also hangs on a document whose first node, after any tag (!...) or anchor
  // (&...), starts with ',' (found by the fuzz target); YAML does not allow a plain scalar to
  // start with it, so say so here. Documents start at the top and after each "---".
  // ... and on a line starting with ',' after an empty block entry ("-\n,"): a case file never
  // needs a line that starts with ',', so none may.
  std::istringstream lines(text);
  int line_no = 0;
  for (std::string l; std::getline(lines, l);) {
    ++line_no;
    const std::size_t first = l.find_first_not_of(" \t\r");
    if (first != std::string::npos && l[first] == ',')
      throw CaseError(file, "", "",
                      "line " + std::to_string(line_no) + ", column " + std::to_string(first + 1) +
                          ": a line may not start with ',' (write lists as [a, b] on one line)");
  }
  std::vector<std::size_t> starts = {0};
  for (std::size_t p = text.find("\n---"); p != std::string::npos; p = text.find("\n---", p + 1))
    starts.push_back(p + 4);
  if (text.rfind("---", 0) == 0) starts[0] = 3;
  for (std::size_t p : starts) {
    const auto skip_blank = [&]() {
      while (p < text.size()) {
        if (text[p] == ' ' || text[p] == '\t' || text[p] == '\r' || text[p] == '\n')
          ++p;
        else if (text[p] == '#')
          p = std::min(text.find('\n', p), text.size());
        else
          break;
      }
    };
    skip_blank();
    while (p < text.size() && (text[p] == '!' || text[p] == '&')) { // node properties
      while (p < text.size() && !std::isspace(static_cast<unsigned char>(text[p])) &&
             text[p] != ',')
        ++p;
      skip_blank();
    }
    if (p < text.size() && text[p] == ',') {
      const std::size_t line_start = text.rfind('\n', p == 0 ? 0 : p - 1);
      const std::size_t col = line_start == std::string::npos ? p + 1 : p - line_start;
      const long n_line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(p), '\n');
      throw CaseError(file, "", "",
                      "line " + std::to_string(n_line) + ", column " + std::to_string(col) +
                          ": a YAML document cannot start with ','");
    }
  }
}

YAML::Node parse_text(const std::string& text, const std::string& file) {
  check_text(text, file);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw CaseError(file, "", "",
                    "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (documents.size() > 1)
    throw CaseError(file, "", "",
                    "expected one YAML document, found " + std::to_string(documents.size()));
  if (documents.empty() || !documents[0].IsMap()) {
    const YAML::Node& top = documents.empty() ? YAML::Node() : documents[0];
    const std::string got = documents.empty() || top.IsNull() ? "the file is empty"
                            : top.IsSequence()                ? "got a list"
                                                              : "got a scalar";
    throw CaseError(file, "", "",
                    "the top level must be a map of keys (case, geometry, particles, ...), " + got);
  }
  return documents[0];
}

} // namespace psm::cases::loader
