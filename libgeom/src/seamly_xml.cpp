#include "seamly_xml.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "sartor/geom/error.hpp"
#include "sartor/geom/seamly_names.hpp"

namespace sartor::geom::seamly {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<Version> parseVersion(std::string_view text) {
  Version v{};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) {
      if (p == end || *p != '.') return std::nullopt;
      ++p;
    }
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || v[i] < 0) return std::nullopt;
    p = next;
  }
  if (p != end) return std::nullopt;
  return v;
}

std::optional<SeamlyUnit> parseUnit(std::string_view text) {
  if (text == "mm") return SeamlyUnit::Mm;
  if (text == "cm") return SeamlyUnit::Cm;
  if (text == "inch") return SeamlyUnit::Inch;
  return std::nullopt;
}

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::string formatNumber(double valueMm, double mmPerUnit) {
  const double value = valueMm / mmPerUnit;
  std::array<char, 32> buffer{};
  char* const first = buffer.data();
  char* const last = buffer.data() + buffer.size();
  for (int decimals = 0; decimals <= 16; ++decimals) {
    const auto [end, ec] = std::to_chars(first, last, value, std::chars_format::fixed, decimals);
    if (ec != std::errc()) break;
    double back = 0.0;
    std::from_chars(first, end, back);
    if (std::abs(back * mmPerUnit - valueMm) <= 1e-10) return std::string(first, end);
  }
  const auto [end, ec] = std::to_chars(first, last, value);  // the shortest that reads back
  return std::string(first, ec == std::errc() ? end : first);
}

bool isValidName(std::string_view name) {
  if (name.empty() || (name.front() >= '0' && name.front() <= '9') || name.front() == '\'') {
    return false;
  }
  constexpr std::string_view kForbidden = " \t\r\n*/\\&|!<>^-()+=?:;\"";
  if (name.find_first_of(kForbidden) != std::string_view::npos) return false;
  // The en dash and the minus sign, which the format forbids as well.
  return name.find("\u2013") == std::string_view::npos && name.find("\u2212") == std::string_view::npos;
}

std::string text(const XMLElement& element) {
  const char* t = element.GetText();
  return t ? std::string(trim(t)) : std::string();
}

Reader::Reader(const fs::path& path, tinyxml2::XMLDocument& doc) : path_(path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError("cannot open " + name() + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw FileError("cannot open " + name() + ": not a file");
  const tinyxml2::XMLError error = doc.LoadFile(path.string().c_str());
  if (error == tinyxml2::XML_ERROR_FILE_NOT_FOUND || error == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      error == tinyxml2::XML_ERROR_FILE_READ_ERROR) {
    throw FileError("cannot read " + name());
  }
  if (error == tinyxml2::XML_ERROR_EMPTY_DOCUMENT) throw FileError(name() + " is empty");
  if (error != tinyxml2::XML_SUCCESS) {
    // ErrorStr() is "Error=... ErrorID=... Line number=4: XMLElement name=m": keep its detail.
    const std::string detail = doc.ErrorStr();
    const std::size_t at = detail.find(": ", detail.find("Line number="));
    throw FileError(name() + " line " + std::to_string(doc.ErrorLineNum()) + ": malformed XML (" +
                    doc.ErrorName() + (at == std::string::npos ? "" : ", " + detail.substr(at + 2)) + ")");
  }
  if (!doc.RootElement()) throw FileError(name() + " has no root element");
}

std::string Reader::name() const { return "'" + path_.string() + "'"; }

void Reader::fail(const XMLElement& at, const std::string& what) const {
  throw FileError(name() + " line " + std::to_string(at.GetLineNum()) + ": " + what);
}

const XMLElement& Reader::child(const XMLElement& parent, const char* childName) const {
  const XMLElement* c = parent.FirstChildElement(childName);
  if (!c) fail(parent, "<" + std::string(parent.Name()) + "> has no <" + childName + ">");
  return *c;
}

std::string Reader::attribute(const XMLElement& e, const char* attributeName,
                              const std::string& owner) const {
  const char* value = e.Attribute(attributeName);
  if (!value) fail(e, owner + " has no " + attributeName);
  return value;
}

double Reader::number(const XMLElement& e, const char* attributeName,
                      const std::string& measurement) const {
  const std::string owner = measurement.rfind("the ", 0) == 0 ? measurement : "measurement '" + measurement + "'";
  const std::string value = attribute(e, attributeName, owner);
  const auto n = parseNumber(value);
  if (!n) {
    fail(e, owner + " has " + attributeName + " '" + value + "', which is not a number" +
                (std::string_view(attributeName) == "value" ? " (formulas are not evaluated)" : ""));
  }
  return *n;
}

void Collector::add(const XMLElement& at, const std::string& name, double valueMm) {
  const auto [seen, first] = lineOfName_.emplace(name, at.GetLineNum());
  if (!first) {
    in_.fail(at, "measurement '" + name + "' is given twice (first on line " +
                     std::to_string(seen->second) + ")");
  }
  std::optional<std::string> key;
  if (const auto k = keyForSeamlyName(name)) {
    key = std::string(*k);
  } else if (name.rfind(kSeamlyCustomPrefix, 0) == 0 &&
             findMeasurement(std::string_view(name).substr(kSeamlyCustomPrefix.size()))) {
    key = name.substr(kSeamlyCustomPrefix.size());
  }
  if (key) {
    const auto [other, isNew] = nameOfKey_.emplace(*key, name);
    if (isNew) {
      file_.set.values[*key] = Measurement{valueMm, findMeasurement(*key)->method, {}, {}};
      return;
    }
    file_.warnings.push_back(in_.name() + ": '" + name + "' and '" + other->second + "' both give " +
                             *key + "; '" + other->second + "' is used, '" + name + "' kept unmapped");
  }
  const char* fullName = at.Attribute("full_name");
  const char* description = at.Attribute("description");
  file_.unmapped.push_back({name, valueMm, fullName ? fullName : "", description ? description : ""});
}

void Collector::finish() {
  if (file_.unmapped.empty()) return;
  std::string names;
  for (const SeamlyMeasurement& m : file_.unmapped) names += (names.empty() ? "" : ", ") + m.name;
  file_.warnings.push_back(in_.name() + ": " + std::to_string(file_.unmapped.size()) +
                           " measurement(s) with no Sartor key, kept unmapped: " + names);
}

}  // namespace sartor::geom::seamly
