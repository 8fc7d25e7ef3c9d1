// The grade rule table of a graded pattern as an ASTM D6673 / AAMA RUL text file.
#include "sartor/geom/pattern/rul.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom::pattern {
namespace {

/// A word of the header: ASCII, no spaces (a size list is separated by them).
std::string word(std::string_view text) {
  std::string out;
  for (const char32_t cp : detail::decodeUtf8(text)) {
    if (cp > 0x20 && cp < 0x7F) {
      out.push_back(static_cast<char>(cp));
    } else {
      out.push_back(cp == U' ' ? '_' : '?');
    }
  }
  return out;
}

std::string line(std::string_view text) {
  std::string out;
  for (const char32_t cp : detail::decodeUtf8(text)) out.push_back(cp >= 0x20 && cp < 0x7F ? static_cast<char>(cp) : '?');
  return out;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

void writeRul(const GradedPattern& graded, std::ostream& out) {
  const std::vector<GradeRule> rules = gradeRules(graded);
  const char* eol = "\r\n";
  out << "GRADE RULE TABLE: " << line(graded.base().name) << eol;
  out << "NUMBER OF SIZES: " << graded.sizes.size() << eol;
  out << "SIZE LIST:";
  for (const std::string& size : graded.sizes) out << ' ' << word(size);
  out << eol;
  out << "SAMPLE SIZE: " << word(graded.baseSize) << eol;
  out << "UNITS: METRIC" << eol;
  for (size_t r = 0; r < rules.size(); ++r) {
    out << "RULE: DELTA " << r + 1 << eol;
    for (const Eigen::Vector2d& d : rules[r].deltas) {
      char text[64];
      std::snprintf(text, sizeof text, "%.3f,%.3f", std::abs(d.x()) < 5e-4 ? 0.0 : d.x(), std::abs(d.y()) < 5e-4 ? 0.0 : d.y());
      out << text << eol;
    }
  }
  out << "END" << eol;
  out.flush();
  if (!out) throw FileError("RUL: writing the grade rules of '" + graded.base().name + "' failed");
}

RuleTable readRul(std::istream& in) {
  RuleTable table;
  std::string raw;
  size_t lineNumber = 0;
  std::optional<size_t> declaredSizes;
  size_t declaredLine = 0;
  double scale = 1.0;
  int rule = 0;
  size_t ruleLine = 0;
  auto closeRule = [&](size_t at) {
    if (rule != 0 && table.rules[rule].size() != table.sizes.size()) {
      throw InvalidInput("RUL line " + std::to_string(ruleLine) + ": rule " + std::to_string(rule) + " has " +
                         std::to_string(table.rules[rule].size()) + " deltas for " + std::to_string(table.sizes.size()) +
                         " sizes (up to line " + std::to_string(at) + ")");
    }
    rule = 0;
  };
  while (std::getline(in, raw)) {
    ++lineNumber;
    const std::string text = trimmed(raw);
    if (text.empty()) continue;
    const std::string head = upper(text);
    const size_t colon = text.find(':');
    const std::string value = colon == std::string::npos ? std::string() : trimmed(std::string_view(text).substr(colon + 1));
    if (head.rfind("GRADE RULE TABLE:", 0) == 0) {
      table.name = value;
    } else if (head.rfind("NUMBER OF SIZES:", 0) == 0) {
      size_t n = 0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec != std::errc() || end != value.data() + value.size()) {
        throw InvalidInput("RUL line " + std::to_string(lineNumber) + ": the number of sizes '" + value + "' is not a whole number");
      }
      declaredSizes = n;
      declaredLine = lineNumber;
    } else if (head.rfind("SIZE LIST:", 0) == 0) {
      std::istringstream words(value);
      for (std::string w; words >> w;) table.sizes.push_back(w);
    } else if (head.rfind("SAMPLE SIZE:", 0) == 0) {
      table.sampleSize = value;
    } else if (head.rfind("UNITS:", 0) == 0) {
      scale = upper(value) == "ENGLISH" ? 25.4 : 1.0;
    } else if (head.rfind("RULE:", 0) == 0) {
      closeRule(lineNumber);
      if (declaredSizes && *declaredSizes != table.sizes.size()) {
        throw InvalidInput("RUL line " + std::to_string(declaredLine) + ": " + std::to_string(*declaredSizes) +
                           " sizes declared, but the size list names " + std::to_string(table.sizes.size()));
      }
      std::istringstream words(value);
      std::string kind;
      words >> kind >> rule;
      if (!words || rule <= 0) {
        throw InvalidInput("RUL line " + std::to_string(lineNumber) + ": expected 'RULE: DELTA n' with a rule number ≥ 1; found '" +
                           text + "'");
      }
      ruleLine = lineNumber;
      table.rules[rule].clear();
    } else if (head == "END") {
      closeRule(lineNumber);
    } else if (rule != 0) {
      // Deltas "dx,dy", one or more to a line.
      std::string rest = text;
      for (char& c : rest) {
        if (c == ',') c = ' ';
      }
      std::istringstream numbers(rest);
      std::vector<double> values;
      for (std::string w; numbers >> w;) {
        char* stop = nullptr;
        const double v = std::strtod(w.c_str(), &stop);
        if (stop != w.c_str() + w.size()) {
          throw InvalidInput("RUL line " + std::to_string(lineNumber) + ": '" + w + "' in rule " + std::to_string(rule) +
                             " is not a number");
        }
        values.push_back(v);
      }
      if (values.size() % 2 != 0) {
        throw InvalidInput("RUL line " + std::to_string(lineNumber) + ": rule " + std::to_string(rule) +
                           ": expected pairs 'dx,dy'; found " + std::to_string(values.size()) + " numbers");
      }
      for (size_t k = 0; k < values.size(); k += 2) table.rules[rule].push_back(scale * Eigen::Vector2d(values[k], values[k + 1]));
    }
  }
  closeRule(lineNumber);
  return table;
}

}  // namespace sartor::geom::pattern
