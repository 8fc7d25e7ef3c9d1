// Seamly2D / Valentina measurement files: .vit read and written, .vst read at a size and height.
// The files here are written by hand for these tests, after the published format.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "sartor/geom/error.hpp"
#include "sartor/geom/seamly_measurements.hpp"
#include "sartor/geom/seamly_names.hpp"

using namespace sartor::geom;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "seamly_measurements";
  fs::create_directories(dir);
  return dir / name;
}

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

std::string vit(const std::string& unit, const std::string& measurements) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<vit>\n"
         "  <version>0.3.3</version>\n"
         "  <read-only>false</read-only>\n"
         "  <notes>hand-written for a test</notes>\n"
         "  <unit>" + unit + "</unit>\n"
         "  <pm_system>998</pm_system>\n"
         "  <personal><family-name/><given-name/><birth-date>1990-05-01</birth-date>"
         "<gender>female</gender><email/></personal>\n"
         "  <body-measurements>\n" + measurements +
         "  </body-measurements>\n"
         "</vit>\n";
}

// Size 50 and height 176 (cm) as the base; a size step is 2 cm, a height step 6 cm.
const std::string kVst =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<vst>\n"
    "  <version>0.4.4</version>\n"
    "  <read-only>false</read-only>\n"
    "  <unit>cm</unit>\n"
    "  <pm_system>998</pm_system>\n"
    "  <size base=\"50\"/>\n"
    "  <height base=\"176\"/>\n"
    "  <body-measurements>\n"
    "    <m name=\"height\" base=\"176\" height_increase=\"6\" size_increase=\"0\"/>\n"
    "    <m name=\"bust_circ\" base=\"100\" height_increase=\"0\" size_increase=\"4\"/>\n"
    "    <m name=\"waist_circ\" base=\"80\" height_increase=\"1.5\" size_increase=\"4\"/>\n"
    "    <m name=\"hip_arc_f\" base=\"48\" height_increase=\"0\" size_increase=\"1\"/>\n"
    "  </body-measurements>\n"
    "</vst>\n";

void expectFileError(const fs::path& path, const std::vector<std::string>& words) {
  try {
    (void)readVit(path);
    FAIL() << "no error for " << path;
  } catch (const sartor::FileError& e) {
    const std::string message = e.what();
    std::printf("%s\n", message.c_str());
    for (const std::string& w : words) {
      EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' not in: " << message;
    }
  }
}

MeasurementSet everyKey() {
  MeasurementSet set;
  double value = 101.125;
  for (const MeasurementDefinition& d : bodyMeasurementKeys()) {
    set.values[std::string(d.key)] = Measurement{value, d.method, {}, {}};
    value = value * 1.37 + 0.1;  // values with many digits
  }
  return set;
}

}  // namespace

TEST(SeamlyNames, TableIsOneToOneOverOurKeys) {
  std::set<std::string_view> keys, names;
  for (const SeamlyName& row : seamlyNames()) {
    EXPECT_NE(findMeasurement(row.key), nullptr) << row.key;
    EXPECT_TRUE(keys.insert(row.key).second) << row.key;
    EXPECT_TRUE(names.insert(row.seamlyName).second) << row.seamlyName;
    EXPECT_EQ(keyForSeamlyName(row.seamlyName), row.key);
    EXPECT_EQ(seamlyNameForKey(row.key), row.seamlyName);
  }
  EXPECT_EQ(keyForSeamlyName("bust_circ"), "bust_girth");
  EXPECT_EQ(seamlyNameForKey("stature"), "height");
  EXPECT_FALSE(keyForSeamlyName("hip_arc_f"));
}

TEST(SeamlyMeasurements, VitRoundTripsEveryKeyInEachUnit) {
  const MeasurementSet set = everyKey();
  for (const SeamlyUnit unit : {SeamlyUnit::Mm, SeamlyUnit::Cm, SeamlyUnit::Inch}) {
    const fs::path path = scratch("round_trip_" + std::string(toString(unit)) + ".vit");
    writeVit(path, set, {unit, "a round trip", {}});
    const MeasurementFile back = readVit(path);
    EXPECT_EQ(back.unit, unit);
    EXPECT_EQ(back.notes, "a round trip");
    EXPECT_TRUE(back.warnings.empty()) << back.warnings.front();
    EXPECT_TRUE(back.unmapped.empty());
    ASSERT_EQ(back.set.values.size(), set.values.size());
    for (const auto& [key, m] : set.values) {
      ASSERT_EQ(back.set.values.count(key), 1u) << key;
      EXPECT_NEAR(back.set.values.at(key).valueMm, m.valueMm, 1e-9) << key << " in " << toString(unit);
      EXPECT_EQ(back.set.values.at(key).method, m.method) << key;
    }
  }
}

TEST(SeamlyMeasurements, VitWritesSeamlyNamesAndCustomForTheRest) {
  MeasurementSet set;
  set.values["stature"] = {1700.0, MeasurementMethod::Height, {"vertex"}, {}};
  set.values["inside_leg_length"] = {781.3, MeasurementMethod::Height, {}, {}};
  const fs::path path = scratch("names.vit");
  writeVit(path, set, {SeamlyUnit::Cm, "", {}});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<vit>"), std::string::npos);
  EXPECT_NE(text.find("<version>0.3.3</version>"), std::string::npos);
  EXPECT_NE(text.find("<unit>cm</unit>"), std::string::npos);
  EXPECT_NE(text.find("name=\"height\" value=\"170\""), std::string::npos) << text;
  EXPECT_NE(text.find("name=\"@inside_leg_length\" value=\"78.13\""), std::string::npos) << text;
}

TEST(SeamlyMeasurements, VitUnitsAreConvertedToMillimetres) {
  const std::string ms =
      "    <m name=\"height\" value=\"170.5\"/>\n"
      "    <m name=\"bust_circ\" value=\" 92.25 \" full_name=\"\" description=\"\"/>\n";
  const MeasurementFile cm = readVit(writeText("cm.vit", vit("cm", ms)));
  EXPECT_EQ(cm.unit, SeamlyUnit::Cm);
  EXPECT_EQ(cm.notes, "hand-written for a test");
  EXPECT_DOUBLE_EQ(*cm.set.valueMm("stature"), 1705.0);
  EXPECT_DOUBLE_EQ(*cm.set.valueMm("bust_girth"), 922.5);
  EXPECT_EQ(cm.set.values.at("bust_girth").method, MeasurementMethod::Girth);

  const MeasurementFile mm = readVit(writeText("mm.vit", vit("mm", ms)));
  EXPECT_DOUBLE_EQ(*mm.set.valueMm("stature"), 170.5);
  EXPECT_DOUBLE_EQ(*mm.set.valueMm("bust_girth"), 92.25);

  const MeasurementFile inch = readVit(writeText("inch.vit", vit("inch", ms)));
  EXPECT_DOUBLE_EQ(*inch.set.valueMm("stature"), 170.5 * 25.4);
}

TEST(SeamlyMeasurements, UnknownNamesAreKeptWithAWarningAndWrittenBack) {
  const std::string ms =
      "    <m name=\"waist_circ\" value=\"70\"/>\n"
      "    <m name=\"hip_arc_f\" value=\"48\"/>\n"
      "    <m name=\"@sleeve_ease\" value=\"3.5\" full_name=\"Sleeve ease\" description=\"ease\"/>\n";
  const MeasurementFile file = readVit(writeText("unknown.vit", vit("cm", ms)));
  EXPECT_DOUBLE_EQ(*file.set.valueMm("waist_girth"), 700.0);
  ASSERT_EQ(file.unmapped.size(), 2u);
  EXPECT_EQ(file.unmapped[0].name, "hip_arc_f");
  EXPECT_DOUBLE_EQ(file.unmapped[0].valueMm, 480.0);
  EXPECT_EQ(file.unmapped[1].name, "@sleeve_ease");
  EXPECT_EQ(file.unmapped[1].fullName, "Sleeve ease");
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("hip_arc_f"), std::string::npos) << file.warnings[0];
  EXPECT_NE(file.warnings[0].find("@sleeve_ease"), std::string::npos) << file.warnings[0];

  const fs::path again = scratch("unknown_again.vit");
  writeVit(again, file.set, {SeamlyUnit::Mm, "", file.unmapped});
  const MeasurementFile back = readVit(again);
  ASSERT_EQ(back.unmapped.size(), 2u);
  EXPECT_DOUBLE_EQ(back.unmapped[1].valueMm, 35.0);
  EXPECT_EQ(back.unmapped[1].description, "ease");
}

TEST(SeamlyMeasurements, TwoNamesForOneKeyKeepTheFirst) {
  const std::string ms = "    <m name=\"height\" value=\"170\"/>\n    <m name=\"@stature\" value=\"171\"/>\n";
  const MeasurementFile file = readVit(writeText("twice_key.vit", vit("cm", ms)));
  EXPECT_DOUBLE_EQ(*file.set.valueMm("stature"), 1700.0);
  ASSERT_EQ(file.unmapped.size(), 1u);
  EXPECT_EQ(file.unmapped[0].name, "@stature");
}

TEST(SeamlyMeasurements, VstAtItsBaseAndAtAnotherSizeAndHeight) {
  const fs::path path = writeText("table.vst", kVst);
  const MeasurementFile base = readVst(path);
  EXPECT_EQ(base.unit, SeamlyUnit::Cm);
  EXPECT_DOUBLE_EQ(*base.size, 50.0);
  EXPECT_DOUBLE_EQ(*base.height, 176.0);
  EXPECT_DOUBLE_EQ(*base.set.valueMm("stature"), 1760.0);
  EXPECT_DOUBLE_EQ(*base.set.valueMm("bust_girth"), 1000.0);
  EXPECT_DOUBLE_EQ(*base.set.valueMm("waist_girth"), 800.0);
  ASSERT_EQ(base.unmapped.size(), 1u);
  EXPECT_DOUBLE_EQ(base.unmapped[0].valueMm, 480.0);
  EXPECT_EQ(base.warnings.size(), 1u);

  // Size 54 is two size steps up, height 182 one height step up.
  const MeasurementFile other = readVst(path, 54.0, 182.0);
  EXPECT_DOUBLE_EQ(*other.set.valueMm("stature"), 1820.0);            // 176 + 6
  EXPECT_DOUBLE_EQ(*other.set.valueMm("bust_girth"), 1080.0);         // 100 + 2 × 4
  EXPECT_DOUBLE_EQ(*other.set.valueMm("waist_girth"), 895.0);         // 80 + 2 × 4 + 1.5
  EXPECT_DOUBLE_EQ(other.unmapped[0].valueMm, 500.0);                 // 48 + 2 × 1

  // Only the height: size stays at the base; 164 is two height steps down.
  const MeasurementFile shorter = readVst(path, std::nullopt, 164.0);
  EXPECT_DOUBLE_EQ(*shorter.set.valueMm("stature"), 1640.0);
  EXPECT_DOUBLE_EQ(*shorter.set.valueMm("waist_girth"), 770.0);       // 80 − 2 × 1.5
}

TEST(SeamlyMeasurements, VstInMillimetresUsesMillimetreSteps) {
  std::string text = kVst;
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("<unit>cm</unit>", "<unit>mm</unit>");
  replace("<size base=\"50\"/>", "<size base=\"500\"/>");
  replace("<height base=\"176\"/>", "<height base=\"1760\"/>");
  replace("name=\"bust_circ\" base=\"100\" height_increase=\"0\" size_increase=\"4\"",
          "name=\"bust_circ\" base=\"1000\" height_increase=\"0\" size_increase=\"40\"");
  const MeasurementFile file = readVst(writeText("table_mm.vst", text), 540.0, 1760.0);
  EXPECT_DOUBLE_EQ(*file.set.valueMm("bust_girth"), 1080.0);
}

TEST(SeamlyMeasurements, BadInputNamesWhatIsWrong) {
  expectFileError(scratch("does_not_exist.vit"), {"does_not_exist.vit", "no such file"});
  // tinyxml2 names the line of the element left open.
  expectFileError(writeText("malformed.vit", "<vit>\n  <version>0.3.3</version>\n  <unit>cm</unit>\n"
                                             "  <body-measurements>\n  </vit>\n"),
                  {"malformed.vit", "line 4", "malformed XML", "body-measurements"});
  expectFileError(writeText("unquoted.vit", "<vit>\n  <version>0.3.3</version>\n  <m name=height/>\n</vit>\n"),
                  {"unquoted.vit", "line 3", "malformed XML"});
  expectFileError(writeText("not_a_number.vit", vit("cm", "    <m name=\"height\" value=\"170\"/>\n"
                                                          "    <m name=\"bust_circ\" value=\"abc\"/>\n")),
                  {"not_a_number.vit", "bust_circ", "'abc'", "not a number", "line 11"});
  expectFileError(writeText("formula.vit", vit("cm", "    <m name=\"bust_circ\" value=\"height/2\"/>\n")),
                  {"bust_circ", "formulas"});
  expectFileError(writeText("unit.vit", vit("furlong", "")), {"unit.vit", "unknown unit 'furlong'"});
  expectFileError(writeText("twice.vit", vit("cm", "    <m name=\"height\" value=\"170\"/>\n"
                                                   "    <m name=\"height\" value=\"171\"/>\n")),
                  {"'height'", "twice"});
  expectFileError(writeText("no_value.vit", vit("cm", "    <m name=\"height\"/>\n")), {"'height'", "no value"});
  expectFileError(writeText("old.vit", "<vit><version>0.2.0</version></vit>"), {"0.2.0", "older"});
  expectFileError(writeText("table_as_vit.vst", kVst), {"multisize"});
  EXPECT_THROW((void)readVst(writeText("vit_as_table.vit", vit("cm", ""))), sartor::FileError);

  std::string badIncrement = kVst;
  badIncrement.replace(badIncrement.find("size_increase=\"4\""), 17, "size_increase=\"x\"");
  try {
    (void)readVst(writeText("bad_increment.vst", badIncrement));
    FAIL() << "no error for a non-numeric increment";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("bust_circ"), std::string::npos) << e.what();
  }
  std::string inches = kVst;
  inches.replace(inches.find("<unit>cm</unit>"), 15, "<unit>inch</unit>");
  EXPECT_NO_THROW((void)readVst(writeText("inch.vst", inches)));
  EXPECT_THROW((void)readVst(writeText("inch.vst", inches), 52.0), sartor::FileError);
}

TEST(SeamlyMeasurements, WriteRefusesWhatTheFormatCannotHold) {
  MeasurementSet set;
  set.values["stature"] = {std::nan(""), MeasurementMethod::Height, {}, {}};
  EXPECT_THROW(writeVit(scratch("nan.vit"), set), sartor::InvalidInput);
  EXPECT_FALSE(fs::exists(scratch("nan.vit")));
  set.values["stature"].valueMm = 1700.0;
  EXPECT_THROW(writeVit(scratch("bad_name.vit"), set, {SeamlyUnit::Mm, "", {{"two words", 1.0, "", ""}}}),
               sartor::InvalidInput);
  EXPECT_THROW(writeVit(scratch("dup_name.vit"), set, {SeamlyUnit::Mm, "", {{"height", 1.0, "", ""}}}),
               sartor::InvalidInput);
  EXPECT_THROW(writeVit("/nonexistent-folder/x.vit", set), sartor::FileError);
}
