// A size run: a block drafted in every size of a multisize table as one graded pattern — each
// size from the table's own values (its closed form: base + steps × increment), grade rules
// zero at the sample size and each corner's move otherwise, the JSON round trip exact and
// published by its schema, and the graded nest drawn with every size of a piece at one place.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/pattern/grading.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern {
namespace {

namespace fs = std::filesystem;

fs::path folder() {
  const fs::path f = fs::temp_directory_path() / ("sartor_grading_" + std::to_string(::getpid()));
  fs::create_directories(f);
  return f;
}

// Size 40 of a cm table holds the skirt's measurements; girths grow 4 cm a size (2 labels),
// heights 1 cm.
fs::path skirtTable() {
  const fs::path file = folder() / "skirt.vst";
  std::ofstream(file) << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<vst>\n  <version>0.4.4</version>\n  <read-only>false</read-only>\n  <unit>cm</unit>\n"
                         "  <pm_system>998</pm_system>\n  <size base=\"40\"/>\n  <height base=\"168\"/>\n  <body-measurements>\n"
                         "    <m name=\"waist_circ\" base=\"76\" height_increase=\"0\" size_increase=\"4\"/>\n"
                         "    <m name=\"hip_circ\" base=\"100\" height_increase=\"0\" size_increase=\"4\"/>\n"
                         "    <m name=\"height_waist_side\" base=\"102\" height_increase=\"0\" size_increase=\"1\"/>\n"
                         "    <m name=\"height_hip\" base=\"83\" height_increase=\"0\" size_increase=\"1\"/>\n"
                         "    <m name=\"height_knee\" base=\"45\" height_increase=\"0\" size_increase=\"0.5\"/>\n"
                         "  </body-measurements>\n</vst>\n";
  return file;
}

TEST(Grading, EachSizeIsDraftedFromTheTablesValuesAndTheRulesAreEachCornersMove) {
  const std::vector<SizeMeasurements> run = sizeRunFromVst(skirtTable(), 36, 46, 2);
  ASSERT_EQ(run.size(), 6u);
  EXPECT_EQ(run.front().size, "36");
  EXPECT_EQ(run.back().size, "46");
  for (const SizeMeasurements& s : run) {
    const double steps = (std::stod(s.size) - 40.0) / 2.0;
    EXPECT_NEAR(*s.measurements.valueMm("hip_girth"), 1000.0 + steps * 40.0, 1e-9) << s.size;
    EXPECT_NEAR(*s.measurements.valueMm("waist_girth"), 760.0 + steps * 40.0, 1e-9) << s.size;
  }
  const GradedPattern graded = gradeBlock(Block::Skirt, run, "40");
  ASSERT_EQ(graded.sizes.size(), 6u);
  EXPECT_EQ(graded.baseIndex(), 2);
  // Each size's pattern records the hip it was drafted from.
  for (size_t i = 0; i < graded.sizes.size(); ++i) {
    EXPECT_EQ(std::stod(graded.patterns[i].metadata.at("measurement.hip_girth")), *run[i].measurements.valueMm("hip_girth"));
    EXPECT_EQ(graded.patterns[i].metadata.at("size"), graded.sizes[i]);
  }
  // The grade rules: zero at the sample size, each corner's move otherwise; a bigger size
  // reaches further out at the side seam (the half hip grows by 10 mm a size on each piece).
  const std::vector<GradeRule> rules = gradeRules(graded);
  size_t corners = 0;
  for (const Piece& p : graded.base().pieces) corners += static_cast<size_t>(p.nEdges());
  ASSERT_EQ(rules.size(), corners);
  double widest = 0.0;
  for (const GradeRule& r : rules) {
    EXPECT_EQ(r.deltas[2], Eigen::Vector2d::Zero()) << r.piece << " " << r.point;
    const Piece* sized = nullptr;
    for (const Piece& p : graded.patterns.back().pieces) sized = p.id() == r.piece ? &p : sized;
    const Piece* sample = graded.base().findPiece(r.piece);
    ASSERT_TRUE(sized && sample);
    EXPECT_LT((r.deltas.back() - (sized->edge(r.point).start() - sample->edge(r.point).start())).norm(), 1e-12);
    widest = std::max(widest, std::abs(r.deltas.back().x()));
  }
  std::printf("size 46 against 40: a corner moves up to %.1f mm across (the quarter hip, each half piece's, grows %.1f mm)\n", widest, 3 * 40.0 / 4.0);
  EXPECT_GT(widest, 3 * 40.0 / 4.0 - 1.0);
}

TEST(Grading, TheGradedPatternJsonRoundTripsAndFollowsItsSchema) {
  const GradedPattern graded = gradeBlock(Block::Skirt, sizeRunFromVst(skirtTable(), 38, 42, 2), "40");
  const nlohmann::json j = gradedPatternJson(graded);
  const GradedPattern back = gradedPatternFromJson(j);
  EXPECT_EQ(gradedPatternJson(back), j);
  EXPECT_EQ(back.sizes, graded.sizes);
  // Its block and options, as a drafted pattern records them.
  EXPECT_EQ(draftedBlockOf(back.base()), Block::Skirt);
  EXPECT_EQ(draftingOptionsOf(back.base()).easeMm.at("hip_girth"), defaultEaseMm(Block::Skirt).at("hip_girth"));
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) GTEST_SKIP() << "python3 with jsonschema is not installed: the schema is not checked";
  const fs::path file = folder() / "graded.json";
  std::ofstream(file) << j.dump();
  const std::string check = "python3 -c 'import json,sys,jsonschema; d=json.load(open(sys.argv[1])); jsonschema.validate(d, json.load(open(sys.argv[2]))); "
                            "[jsonschema.validate(p, json.load(open(sys.argv[3]))) for p in d[\"patterns\"]]' " +
                            file.string() + " " + (defaultResourcesDir() / "graded_pattern.schema.json").string() + " " +
                            (defaultResourcesDir() / "pattern.schema.json").string();
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

TEST(Grading, TheNestDrawsEverySizeOfAPieceAtOnePlace) {
  const GradedPattern graded = gradeBlock(Block::Skirt, sizeRunFromVst(skirtTable(), 36, 44, 2), "40");
  SheetLayoutOptions options;
  options.nested = true;
  const SheetLayout nest = layOutSheet(graded, options);
  ASSERT_EQ(nest.items.size(), graded.sizes.size() * graded.base().pieces.size());
  // Each piece's sizes stacked at one place: their fold lines' starts (the centre line they
  // grow from) on one point of the sheet.
  std::map<std::string, std::vector<Eigen::Vector2d>> anchors;
  for (const SheetItem& item : nest.items) {
    const Piece& piece = graded.patterns[static_cast<size_t>(item.size)].pieces[static_cast<size_t>(item.piece)];
    anchors[piece.id()].push_back(item.offset + nestAnchor(piece));
  }
  ASSERT_EQ(anchors.size(), graded.base().pieces.size());
  for (const auto& [id, points] : anchors) {
    ASSERT_EQ(points.size(), graded.sizes.size()) << id;
    for (const auto& p : points) EXPECT_LT((p - points.front()).norm(), 1e-9) << id;
  }
  // Apart, every size has its own place.
  options.nested = false;
  std::set<std::pair<double, double>> apart;
  for (const SheetItem& item : layOutSheet(graded, options).items) apart.insert({item.offset.x(), item.offset.y()});
  EXPECT_EQ(apart.size(), nest.items.size());
}

TEST(Grading, TheProjectsOwnSizeTableGivesItsSizesInItsOrder) {
  const fs::path file = folder() / "sizes.json";
  nlohmann::json sizes = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) {
    sizes.push_back({{"size", std::string(k == 0 ? "S" : k == 1 ? "M" : "L")},
                     {"measurements", {{"waist_girth", 700.0 + 50 * k}, {"hip_girth", 950.0 + 50 * k}, {"waist_height", 1020.0}, {"hip_height", 830.0}, {"knee_height", 450.0}}}});
  }
  std::ofstream(file) << nlohmann::json{{"format", "sartor-size-table"}, {"base_size", "M"}, {"sizes", sizes}}.dump();
  std::string base;
  const std::vector<SizeMeasurements> run = sizeRunFromJson(file, &base);
  ASSERT_EQ(run.size(), 3u);
  EXPECT_EQ(base, "M");
  EXPECT_EQ(run[2].size, "L");
  EXPECT_EQ(*run[2].measurements.valueMm("hip_girth"), 1050.0);
  const GradedPattern graded = gradeBlock(Block::Skirt, run, base);
  EXPECT_EQ(graded.baseIndex(), 1);
  // Not a size table, an unknown key: named.
  std::ofstream(folder() / "bad.json") << R"({"format": "sartor-size-table", "sizes": [{"size": "S", "measurements": {"bust": 900}}]})";
  try {
    (void)sizeRunFromJson(folder() / "bad.json");
    FAIL() << "an unknown key was taken";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'bust'"), std::string::npos) << e.what();
  }
}

TEST(Grading, WhatCannotBeGradedIsAClearError) {
  EXPECT_THROW((void)sizeRunFromVst(skirtTable(), 44, 36, 2), InvalidInput);
  EXPECT_THROW((void)sizeRunFromVst(skirtTable(), 36, 44, 0), InvalidInput);
  const std::vector<SizeMeasurements> run = sizeRunFromVst(skirtTable(), 38, 42, 2);
  EXPECT_THROW((void)gradeBlock(Block::Skirt, run, "50"), InvalidInput);  // no such sample size
  try {
    (void)gradeBlock(Block::Trousers, run, "40");  // the table has no crotch height
    FAIL() << "trousers drafted without a crotch height";
  } catch (const InvalidInput& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("size 38"), std::string::npos);
  }
  EXPECT_THROW((void)gradedPatternFromJson(nlohmann::json{{"format", "something else"}}), InvalidInput);
}

}  // namespace
}  // namespace sartor::geom::pattern
