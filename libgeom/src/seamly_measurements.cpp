#include "sartor/geom/seamly_measurements.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <map>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/seamly_names.hpp"
#include "seamly_xml.hpp"

namespace sartor::geom {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
namespace fs = std::filesystem;

std::string_view toString(SeamlyUnit unit) {
  switch (unit) {
    case SeamlyUnit::Mm: return "mm";
    case SeamlyUnit::Cm: return "cm";
    case SeamlyUnit::Inch: return "inch";
  }
  return "?";
}

double millimetresPer(SeamlyUnit unit) {
  switch (unit) {
    case SeamlyUnit::Mm: return 1.0;
    case SeamlyUnit::Cm: return 10.0;
    case SeamlyUnit::Inch: return 25.4;
  }
  return 1.0;
}

namespace {

// The newest format versions whose layout we know; later ones are read with a warning.
constexpr seamly::Version kNewestVit{0, 4, 0};
constexpr seamly::Version kNewestVst{0, 4, 4};
constexpr seamly::Version kOldestReadable{0, 3, 0};
// What writeVit writes: the newest individual format that Seamly2D opens (Valentina opens
// it too and upgrades it).
constexpr std::string_view kWrittenVitVersion = "0.3.3";
// Valentina's "no pattern-making system" code.
constexpr std::string_view kNoPatternMakingSystem = "998";

void readHeader(const seamly::Reader& in, const XMLElement& root, seamly::Version newest,
                MeasurementFile& file) {
  const XMLElement& versionElement = in.child(root, "version");
  const std::string versionText = seamly::text(versionElement);
  const auto version = seamly::parseVersion(versionText);
  if (!version) in.fail(versionElement, "format version '" + versionText + "' is not of the form 0.3.3");
  if (*version < kOldestReadable) {
    in.fail(versionElement, "format version " + versionText +
                                " is older than 0.3.0; open and save the file in SeamlyMe first");
  }
  if (newest < *version) {
    file.warnings.push_back(in.name() + ": format version " + versionText +
                            " is newer than those known here; read as its body measurements");
  }
  const XMLElement& unitElement = in.child(root, "unit");
  const std::string unitText = seamly::text(unitElement);
  const auto unit = seamly::parseUnit(unitText);
  if (!unit) in.fail(unitElement, "unknown unit '" + unitText + "' (expected mm, cm or inch)");
  file.unit = *unit;
  if (const XMLElement* notes = root.FirstChildElement("notes")) file.notes = seamly::text(*notes);
}

}  // namespace

MeasurementFile readVit(const fs::path& path) {
  XMLDocument doc;
  const seamly::Reader in(path, doc);
  const XMLElement& root = *doc.RootElement();
  const std::string_view rootName = root.Name();
  if (rootName == "vst") in.fail(root, "<vst> is a multisize table; read it with readVst");
  if (rootName != "vit" && rootName != "smis") {
    in.fail(root, "the root element is <" + std::string(rootName) + ">, not <vit>");
  }
  MeasurementFile file;
  readHeader(in, root, kNewestVit, file);
  const double mmPerUnit = millimetresPer(file.unit);
  seamly::Collector out(in, file);
  const XMLElement& body = in.child(root, "body-measurements");
  for (const XMLElement* m = body.FirstChildElement("m"); m; m = m->NextSiblingElement("m")) {
    const std::string name = in.attribute(*m, "name", "a measurement");
    const double value = in.number(*m, "value", name);
    out.add(*m, name, value * mmPerUnit);
  }
  out.finish();
  return file;
}

MeasurementFile readVst(const fs::path& path, std::optional<double> size,
                        std::optional<double> height) {
  if ((size && !std::isfinite(*size)) || (height && !std::isfinite(*height))) {
    throw InvalidInput("the size and height of a multisize table must be finite numbers");
  }
  XMLDocument doc;
  const seamly::Reader in(path, doc);
  const XMLElement& root = *doc.RootElement();
  const std::string_view rootName = root.Name();
  if (rootName == "vit" || rootName == "smis") {
    in.fail(root, "<" + std::string(rootName) + "> holds individual measurements; read it with readVit");
  }
  if (rootName != "vst") in.fail(root, "the root element is <" + std::string(rootName) + ">, not <vst>");
  MeasurementFile file;
  readHeader(in, root, kNewestVst, file);
  if (const XMLElement* dimensions = root.FirstChildElement("dimensions")) {
    in.fail(*dimensions, "<dimensions>: multisize tables of Valentina 0.5 and later are not "
                         "read, only those of a base size and height");
  }
  const XMLElement& sizeElement = in.child(root, "size");
  const XMLElement& heightElement = in.child(root, "height");
  const double baseSize = in.number(sizeElement, "base", "the size");
  const double baseHeight = in.number(heightElement, "base", "the height");
  file.size = size.value_or(baseSize);
  file.height = height.value_or(baseHeight);
  if (file.unit == SeamlyUnit::Inch && (*file.size != baseSize || *file.height != baseHeight)) {
    in.fail(root, "the format defines no size or height steps for a table in inches; only its "
                  "base size and height can be read");
  }
  // The format's steps: 2 cm a size, 6 cm a height, in the table's unit.
  const double mmPerUnit = millimetresPer(file.unit);
  const double sizeSteps = (*file.size - baseSize) / (20.0 / mmPerUnit);
  const double heightSteps = (*file.height - baseHeight) / (60.0 / mmPerUnit);

  seamly::Collector out(in, file);
  const XMLElement& body = in.child(root, "body-measurements");
  for (const XMLElement* m = body.FirstChildElement("m"); m; m = m->NextSiblingElement("m")) {
    const std::string name = in.attribute(*m, "name", "a measurement");
    const double base = in.number(*m, "base", name);
    const double perSize = in.number(*m, "size_increase", name);
    const double perHeight = in.number(*m, "height_increase", name);
    out.add(*m, name, (base + sizeSteps * perSize + heightSteps * perHeight) * mmPerUnit);
  }
  out.finish();
  return file;
}

namespace {

struct Entry {
  std::string name;
  double valueMm;
  std::string fullName;
  std::string description;
};

// Ours first, in report order (unknown keys after them, by name), then the extras.
std::vector<Entry> entriesToWrite(const MeasurementSet& set, const VitWriteOptions& options) {
  std::vector<std::string> keys;
  for (const MeasurementDefinition& d : bodyMeasurementKeys()) {
    if (set.values.count(std::string(d.key)) != 0) keys.emplace_back(d.key);
  }
  for (const auto& [key, m] : set.values) {
    if (!findMeasurement(key)) keys.push_back(key);
  }
  std::vector<Entry> entries;
  for (const std::string& key : keys) {
    const double value = set.values.at(key).valueMm;
    if (!std::isfinite(value)) throw InvalidInput("measurement '" + key + "' is not a finite number");
    if (const auto name = seamlyNameForKey(key)) {
      entries.push_back({std::string(*name), value, {}, {}});
    } else {
      const MeasurementDefinition* d = findMeasurement(key);
      std::string description = d ? std::string(d->definition) : std::string();
      if (d && !d->clause.empty()) description += " (ISO 8559-1, " + std::string(d->clause) + ")";
      entries.push_back({std::string(kSeamlyCustomPrefix) + key, value, d ? std::string(d->name) : key, description});
    }
  }
  for (const SeamlyMeasurement& m : options.extra) {
    if (!std::isfinite(m.valueMm)) throw InvalidInput("measurement '" + m.name + "' is not a finite number");
    entries.push_back({m.name, m.valueMm, m.fullName, m.description});
  }
  std::map<std::string, int> seen;
  for (const Entry& e : entries) {
    if (!seamly::isValidName(e.name)) {
      throw InvalidInput("'" + e.name + "' is not a measurement name a .vit allows (no spaces, "
                         "no math symbols, not starting with a digit)");
    }
    if (++seen[e.name] == 2) throw InvalidInput("measurement '" + e.name + "' would be written twice");
  }
  return entries;
}

XMLElement* addText(XMLDocument& doc, XMLElement& parent, const char* name, std::string_view text) {
  XMLElement* e = doc.NewElement(name);
  if (!text.empty()) e->SetText(std::string(text).c_str());
  parent.InsertEndChild(e);
  return e;
}

}  // namespace

void writeVit(const fs::path& path, const MeasurementSet& set, const VitWriteOptions& options) {
  const std::vector<Entry> entries = entriesToWrite(set, options);
  const double mmPerUnit = millimetresPer(options.unit);

  XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("vit");
  doc.InsertEndChild(root);
  root->InsertEndChild(doc.NewComment("Measurements created with Sartor."));
  addText(doc, *root, "version", kWrittenVitVersion);
  addText(doc, *root, "read-only", "false");
  if (!options.notes.empty()) addText(doc, *root, "notes", options.notes);
  addText(doc, *root, "unit", toString(options.unit));
  addText(doc, *root, "pm_system", kNoPatternMakingSystem);
  XMLElement* personal = doc.NewElement("personal");
  root->InsertEndChild(personal);
  addText(doc, *personal, "family-name", "");
  addText(doc, *personal, "given-name", "");
  addText(doc, *personal, "birth-date", "1800-01-01");  // required by the format; a placeholder
  addText(doc, *personal, "gender", "unknown");
  addText(doc, *personal, "email", "");
  XMLElement* body = doc.NewElement("body-measurements");
  root->InsertEndChild(body);
  for (const Entry& e : entries) {
    XMLElement* m = doc.NewElement("m");
    m->SetAttribute("name", e.name.c_str());
    m->SetAttribute("value", seamly::formatNumber(e.valueMm, mmPerUnit).c_str());
    if (!e.fullName.empty()) m->SetAttribute("full_name", e.fullName.c_str());
    if (!e.description.empty()) m->SetAttribute("description", e.description.c_str());
    body->InsertEndChild(m);
  }

  writeFileAtomically(path, [&](const fs::path& temporary) {
    if (doc.SaveFile(temporary.string().c_str()) != tinyxml2::XML_SUCCESS) {
      throw FileError("cannot write '" + path.string() + "': " + doc.ErrorStr());
    }
  });
}

}  // namespace sartor::geom
