// sartor-cli pattern end to end: a block drafted from the measurements `measure` gives,
// written in every cutting-room format, graded over a size run of a multisize table (each
// size drafted from the table's values, the closed form of its increments) and exported
// with its grade rules; bad input refused with a message.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/seamly_names.hpp"

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::testFolder;

namespace {

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The standard mannequin's measurements as `measure --format json` prints them.
fs::path measurementsFile() {
  const fs::path body = testFolder() / "pattern_body.ply";
  sartor::geom::writeMesh(body, sartor::geom::buildMannequin(sartor::geom::defaultMannequin(sartor::geom::Sex::Female)));
  const CliRun m = cli("measure " + body.string() + " --format json");
  EXPECT_EQ(m.exitCode, 0) << m.err;
  const fs::path file = testFolder() / "pattern_measurements.json";
  std::ofstream(file) << m.out;
  return file;
}

// A multisize table (Seamly2D .vst, cm) whose base size 50 holds `base` (mm, our keys): each
// girth grows 4 cm a size (2 labels), every other length by 0.5 cm.
fs::path multisizeTable(const nlohmann::json& base) {
  std::ostringstream xml;
  xml.precision(12);
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<vst>\n  <version>0.4.4</version>\n  <read-only>false</read-only>\n  <unit>cm</unit>\n"
         "  <pm_system>998</pm_system>\n  <size base=\"50\"/>\n  <height base=\"168\"/>\n  <body-measurements>\n";
  for (const auto& [key, m] : base.items()) {
    const auto name = sartor::geom::seamlyNameForKey(key);
    if (!name) continue;
    const bool girth = key.find("_girth") != std::string::npos;
    xml << "    <m name=\"" << *name << "\" base=\"" << m["value_mm"].get<double>() / 10.0 << "\" height_increase=\"0\" size_increase=\"" << (girth ? 4.0 : 0.5)
        << "\"/>\n";
  }
  xml << "  </body-measurements>\n</vst>\n";
  const fs::path file = testFolder() / "run.vst";
  std::ofstream(file) << xml.str();
  return file;
}

TEST(CliPattern, ABlockIsDraftedAndWrittenInEveryFormat) {
  const fs::path measurements = measurementsFile();
  const fs::path pattern = testFolder() / "bodice.json";
  const CliRun draft = cli("pattern draft --measurements " + measurements.string() + " --block bodice --ease bust_girth=90 -o " + pattern.string() + " --json");
  ASSERT_EQ(draft.exitCode, 0) << draft.err;
  const auto j = nlohmann::json::parse(draft.out);
  EXPECT_EQ(j["pieces"].size(), 2u);
  // The side seam's two sides are trued to one length.
  for (const auto& s : j["seams"]) {
    if (s["name"] == "side seam") {
      EXPECT_NEAR(s["ease_mm"].get<double>(), 0.0, 1.0) << s.dump();
    }
  }
  const auto p = nlohmann::json::parse(read(pattern));
  EXPECT_EQ(p["metadata"]["ease.bust_girth"], "90");

  const fs::path dxf = testFolder() / "bodice.dxf";
  ASSERT_EQ(cli("pattern export " + pattern.string() + " --format dxf-aama -o " + dxf.string()).exitCode, 0);
  const std::string d = read(dxf);
  EXPECT_EQ(d.substr(0, 12), "  0\r\nSECTION");
  EXPECT_TRUE(std::all_of(d.begin(), d.end(), [](char c) { return static_cast<unsigned char>(c) < 128; }));  // 7-bit ASCII
  const fs::path astm = testFolder() / "bodice_astm.dxf";
  ASSERT_EQ(cli("pattern export " + pattern.string() + " --format dxf-astm -o " + astm.string()).exitCode, 0);
  EXPECT_TRUE(fs::exists(testFolder() / "bodice_astm.rul"));
  const fs::path svg = testFolder() / "bodice.svg", pdf = testFolder() / "bodice.pdf", plt = testFolder() / "bodice.plt";
  ASSERT_EQ(cli("pattern export " + pattern.string() + " --format svg -o " + svg.string()).exitCode, 0);
  EXPECT_NE(read(svg).find("<svg"), std::string::npos);
  const CliRun printed = cli("pattern export " + pattern.string() + " --format pdf --paper a4 --overlap 15mm -o " + pdf.string() + " --json");
  ASSERT_EQ(printed.exitCode, 0) << printed.err;
  EXPECT_GE(nlohmann::json::parse(printed.out)["pages"].get<int>(), 2);  // a bodice does not fit one A4 sheet at 1:1
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
  ASSERT_EQ(cli("pattern export " + pattern.string() + " --format pdf --paper roll -o " + (testFolder() / "roll.pdf").string()).exitCode, 0);
  ASSERT_EQ(cli("pattern export " + pattern.string() + " --format plt -o " + plt.string()).exitCode, 0);
  EXPECT_EQ(read(plt).substr(0, 3), "IN;");
}

TEST(CliPattern, ASizeRunOfAMultisizeTableIsGradedAndExportedWithItsGradeRules) {
  const fs::path measurements = measurementsFile();
  const auto base = nlohmann::json::parse(read(measurements))["measurements"];
  const fs::path table = multisizeTable(base);
  const fs::path skirt = testFolder() / "skirt.json", graded = testFolder() / "skirt_graded.json";
  ASSERT_EQ(cli("pattern draft --measurements " + measurements.string() + " --block skirt -o " + skirt.string()).exitCode, 0);
  const CliRun grade = cli("pattern grade " + skirt.string() + " --sizes " + table.string() + " --range 46:54:2 -o " + graded.string() + " --json");
  ASSERT_EQ(grade.exitCode, 0) << grade.err;
  const auto g = nlohmann::json::parse(read(graded));
  ASSERT_EQ(g["sizes"], (nlohmann::json{"46", "48", "50", "52", "54"}));
  EXPECT_EQ(g["base_size"], "50");
  // Each size drafted from the table's values: the hip 4 cm a size from the base's.
  const double hip = base["hip_girth"]["value_mm"].get<double>();
  for (size_t i = 0; i < g["sizes"].size(); ++i) {
    const double drafted = std::stod(g["patterns"][i]["metadata"]["measurement.hip_girth"].get<std::string>());
    const double truth = hip + (std::stod(g["sizes"][i].get<std::string>()) - 50.0) / 2.0 * 40.0;
    EXPECT_NEAR(drafted, truth, 1e-6) << g["sizes"][i];
  }
  // The sample size's corners do not move.
  for (const auto& rule : g["grade_rules"]) {
    EXPECT_EQ(rule["deltas_mm"][2], (nlohmann::json{0.0, 0.0})) << rule.dump();
  }
  const fs::path dxf = testFolder() / "skirt_graded.dxf";
  ASSERT_EQ(cli("pattern export " + graded.string() + " --format dxf-astm -o " + dxf.string()).exitCode, 0);
  const std::string rul = read(testFolder() / "skirt_graded.rul");
  EXPECT_NE(rul.find("NUMBER OF SIZES: 5"), std::string::npos) << rul.substr(0, 300);
  EXPECT_NE(rul.find("SAMPLE SIZE: 50"), std::string::npos) << rul.substr(0, 300);
}

TEST(CliPattern, AProjectKeepsABlockDraftedFromABodysMeasurementsAndAPatternFile) {
  const fs::path project = testFolder() / "Patterns.sartor";
  fs::remove(project), fs::remove(project.string() + ".bak");
  const fs::path body = testFolder() / "pattern_body2.ply";
  sartor::geom::writeMesh(body, sartor::geom::buildMannequin(sartor::geom::defaultMannequin(sartor::geom::Sex::Female)));
  ASSERT_EQ(cli("project new " + project.string()).exitCode, 0);
  ASSERT_EQ(cli("project add " + project.string() + " --scan " + body.string() + " --name Ann").exitCode, 0);
  const CliRun drafted = cli("project add " + project.string() + " --pattern trousers --from-measurements Ann");
  ASSERT_EQ(drafted.exitCode, 0) << drafted.err;
  const fs::path file = testFolder() / "skirt_for_project.json";
  ASSERT_EQ(cli("pattern draft --measurements " + measurementsFile().string() + " --block skirt -o " + file.string()).exitCode, 0);
  ASSERT_EQ(cli("project add " + project.string() + " --pattern " + file.string()).exitCode, 0);
  const auto info = nlohmann::json::parse(cli("project info " + project.string() + " --json").out);
  std::vector<std::string> operations;
  for (const auto& o : info["objects"]) {
    if (o["kind"] == "pattern") operations.push_back(o["operation"]);
  }
  EXPECT_EQ(operations, (std::vector<std::string>{"draft", "import"}));
  // The body's measurements have their design workflow: the pattern drafted from them done.
  bool designed = false;
  for (const auto& [id, w] : info["workflows"].items()) {
    if (w.contains("design")) designed = designed || (w["design"][1]["step"] == "pattern" && w["design"][1]["state"] == "done");
  }
  EXPECT_TRUE(designed) << info["workflows"].dump();
  EXPECT_EQ(cli("project add " + project.string() + " --pattern trousers").exitCode, 1);  // from which measurements?
}

TEST(CliPattern, BadInputIsRefusedWithAClearMessage) {
  const fs::path few = testFolder() / "few.json";
  std::ofstream(few) << R"({"measurements": {"stature": {"value_mm": 1650}}})";
  const CliRun missing = cli("pattern draft --measurements " + few.string() + " --block trousers -o " + (testFolder() / "t.json").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("waist_girth"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(testFolder() / "t.json"));
  const fs::path measurements = measurementsFile();
  EXPECT_NE(cli("pattern draft --measurements " + measurements.string() + " --block bodice --ease bust=x -o " + (testFolder() / "b.json").string()).exitCode, 0);
  const fs::path broken = testFolder() / "broken.json";
  std::ofstream(broken) << R"({"name": "x", "pieces": [{"id": "a"}]})";
  const CliRun bad = cli("pattern export " + broken.string() + " --format svg -o " + (testFolder() / "x.svg").string());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("broken.json"), std::string::npos) << bad.err;
  const fs::path notVst = testFolder() / "not.vst";
  std::ofstream(notVst) << "<vst>";
  const fs::path skirt = testFolder() / "skirt2.json";
  ASSERT_EQ(cli("pattern draft --measurements " + measurements.string() + " --block skirt -o " + skirt.string()).exitCode, 0);
  const CliRun malformed = cli("pattern grade " + skirt.string() + " --sizes " + notVst.string() + " -o " + (testFolder() / "g.json").string());
  EXPECT_EQ(malformed.exitCode, 1);
  EXPECT_NE(malformed.err.find("not.vst"), std::string::npos) << malformed.err;
}

}  // namespace
