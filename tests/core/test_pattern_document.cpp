// Patterns in the project: drafted from a measurement set and kept linked to it (an
// override makes the pattern stale and recompute drafts it again, with the edits made by
// hand made again), saved and loaded as they were, published by the schemas.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sample_project.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/recompute.hpp"
#include "sartor/core/workflow.hpp"
#include "sartor/core/zip_archive.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/piece_edit.hpp"

namespace fs = std::filesystem;
using namespace sartor;
using namespace sartor::core;

namespace {

class PatternDocument : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = test::freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    test::buildSampleProject(project_, stack_, folder_);
    measurements_ = project_.ofKind(ObjectKind::MeasurementSet).back()->id;
  }
  [[nodiscard]] const geom::pattern::Pattern& pattern() const { return patternOf(project_.at(pattern_)); }
  [[nodiscard]] double used(const std::string& key) const { return std::stod(pattern().metadata.at("measurement." + key)); }

  fs::path folder_;
  Project project_;
  UndoStack stack_{project_};
  std::string measurements_, pattern_;
};

TEST_F(PatternDocument, ADraftedPatternFollowsItsMeasurementsAndKeepsWhatWasMovedByHand) {
  stack_.push(draftPattern(project_, measurements_, geom::pattern::Block::Bodice));
  pattern_ = project_.objects().back().id;
  EXPECT_EQ(project_.at(pattern_).kind(), ObjectKind::Pattern);
  EXPECT_EQ(project_.at(pattern_).provenance.sources, std::vector<std::string>{measurements_});
  const double bust = *project_.at(measurements_).as<Measurements>()->valueMm("bust_girth");
  EXPECT_DOUBLE_EQ(used("bust_girth"), bust);
  // A corner moved by hand.
  const Eigen::Vector2d corner = pattern().findPiece("front")->edge(2).start() + Eigen::Vector2d(4.0, 3.0);  // 4 mm out, 3 up
  stack_.push(movePatternCorner(project_, pattern_, "front", 2, corner));
  EXPECT_EQ(pattern().findPiece("front")->edge(2).start(), corner);
  // And a curve reshaped by hand: its first inner control point moved.
  int curve = -1;
  for (int e = 0; e < pattern().findPiece("front")->nEdges() && curve < 0; ++e) {
    const auto& s = pattern().findPiece("front")->edge(e).segments.front();
    if (!s.isLine() && s.nurbs()->controlPoints().rows() >= 3) curve = e;
  }
  ASSERT_GE(curve, 0);
  const Eigen::Vector2d control =
      pattern().findPiece("front")->edge(curve).segments.front().nurbs()->controlPoints().row(1).head<2>().transpose() + Eigen::Vector2d(0.0, -2.0);
  stack_.push(moveControlPoint(project_, pattern_, "front", curve, 0, 1, control));
  const auto controlNow = [&] { return Eigen::Vector2d(pattern().findPiece("front")->edge(curve).segments.front().nurbs()->controlPoints().row(1).head<2>().transpose()); };
  EXPECT_EQ(controlNow(), control);
  // The bust entered by hand: the pattern goes stale, and recompute drafts it from the new
  // value, the corner and the control point moved again by as much from where the new draft
  // puts them (the truth: the block drafted afresh from the new values).
  stack_.push(overrideMeasurement(project_, measurements_, "bust_girth", bust + 40.0));
  EXPECT_TRUE(project_.at(pattern_).stale);
  RecomputeReport report;
  stack_.push(recompute(project_, &report));
  EXPECT_EQ(report.recomputed, std::vector<std::string>{pattern_});
  EXPECT_FALSE(project_.at(pattern_).stale);
  std::printf("bust %.1f mm entered by hand: the bodice drafted from %.1f mm\n", bust + 40.0, used("bust_girth"));
  EXPECT_DOUBLE_EQ(used("bust_girth"), bust + 40.0);
  const geom::pattern::Pattern fresh = geom::pattern::draftBlock(geom::pattern::Block::Bodice, project_.at(measurements_).as<Measurements>()->withOverrides());
  const Eigen::Vector2d freshCorner = fresh.findPiece("front")->edge(2).start();
  // (The corner's move moves the control point next to it, where the curve starts or ends there.)
  const geom::pattern::Piece freshMoved = geom::pattern::withCornerMoved(*fresh.findPiece("front"), 2, freshCorner + Eigen::Vector2d(4.0, 3.0));
  const Eigen::Vector2d freshControl = freshMoved.edge(curve).segments.front().nurbs()->controlPoints().row(1).head<2>().transpose();
  EXPECT_LT((pattern().findPiece("front")->edge(2).start() - (freshCorner + Eigen::Vector2d(4.0, 3.0))).norm(), 1e-9);
  EXPECT_LT((controlNow() - (freshControl + Eigen::Vector2d(0.0, -2.0))).norm(), 1e-9);
  (void)geom::pattern::checkPattern(pattern());
  // Undone, the pattern of the computed bust comes back.
  stack_.undo(), stack_.undo();
  EXPECT_DOUBLE_EQ(used("bust_girth"), bust);
}

TEST_F(PatternDocument, TheDesignWorkflowFollowsTheDocument) {
  const auto states = [&] {
    std::vector<StepState> s;
    for (const WorkflowStep& step : designWorkflow(project_, measurements_).steps) s.push_back(step.state);
    return s;
  };
  EXPECT_EQ(states(), (std::vector<StepState>{StepState::Done, StepState::NotStarted}));
  EXPECT_EQ(designWorkflow(project_, measurements_).next()->name, "pattern");
  stack_.push(draftPattern(project_, measurements_, geom::pattern::Block::Trousers));
  EXPECT_EQ(states(), (std::vector<StepState>{StepState::Done, StepState::Done}));
  stack_.push(overrideMeasurement(project_, measurements_, "hip_girth", 1100.0));
  EXPECT_EQ(states(), (std::vector<StepState>{StepState::Done, StepState::Stale}));
  EXPECT_THROW((void)designWorkflow(project_, project_.objects().front().id), InvalidInput);
}

TEST_F(PatternDocument, SavedAndLoadedItIsTheSameAndFollowsThePublishedSchemas) {
  stack_.push(draftPattern(project_, measurements_, geom::pattern::Block::Sleeve));
  pattern_ = project_.objects().back().id;
  const fs::path file = folder_ / "P.sartor";
  saveProject(project_, file);
  const Project loaded = loadProject(file);
  EXPECT_TRUE(loaded.at(pattern_) == project_.at(pattern_));
  EXPECT_EQ(geom::pattern::patternJson(patternOf(loaded.at(pattern_))), geom::pattern::patternJson(pattern()));
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) GTEST_SKIP() << "python3 with jsonschema is not installed: the schemas are not checked";
  const ZipReader archive(file);
  const auto write = [&](const fs::path& to, const std::string& bytes) { std::ofstream(to, std::ios::binary) << bytes; };
  write(folder_ / "project.json", archive.read("project.json"));
  write(folder_ / "pattern.json", archive.read("objects/" + pattern_ + "/pattern.json"));
  const auto valid = [&](const fs::path& document, const char* schema) {
    const std::string check = "python3 -c 'import json,sys,jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))' " +
                              document.string() + " " + (geom::defaultResourcesDir() / schema).string();
    return std::system(check.c_str()) == 0;
  };
  EXPECT_TRUE(valid(folder_ / "project.json", "project.schema.json"));
  EXPECT_TRUE(valid(folder_ / "pattern.json", "pattern.schema.json"));
  // A pattern's JSON file imported is the same pattern.
  stack_.push(importPattern(project_, folder_ / "pattern.json"));
  EXPECT_EQ(geom::pattern::patternJson(patternOf(project_.objects().back())), geom::pattern::patternJson(pattern()));
}

TEST_F(PatternDocument, WhatCannotBeDoneIsRefusedAndChangesNothing) {
  // A set that lacks what the block needs: every key named.
  Measurements few;
  few.computed.values["stature"] = {1650.0, geom::MeasurementMethod::Height, {}, {}};
  ProjectObject set;
  set.id = "measurements-few", set.name = "few", set.data = few;
  stack_.push(addObjects(project_, {set}, "add"));
  try {
    (void)draftPattern(project_, "measurements-few", geom::pattern::Block::Skirt);
    FAIL() << "a skirt was drafted without a waist or a hip";
  } catch (const InvalidInput& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("waist_girth"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("hip_girth"), std::string::npos);
  }
  stack_.push(draftPattern(project_, measurements_, geom::pattern::Block::Skirt));
  pattern_ = project_.objects().back().id;
  const Project before = project_;
  // A corner moved across the piece: the outline would cross itself.
  const geom::pattern::Piece& front = *pattern().findPiece("front");
  EXPECT_THROW((void)movePatternCorner(project_, pattern_, "front", 0, front.edge(2).start() + Eigen::Vector2d(0.0, 50.0)), InvalidInput);
  EXPECT_THROW((void)moveNotch(project_, pattern_, "front", 99, 10.0), InvalidInput);
  EXPECT_THROW((void)movePatternCorner(project_, pattern_, "no such piece", 0, {0, 0}), InvalidInput);
  geom::pattern::DraftingOptions negative;
  negative.easeMm["hip_girth"] = -5.0;
  EXPECT_THROW((void)setDraftingOptions(project_, pattern_, negative), InvalidInput);
  EXPECT_TRUE(project_ == before);
}

}  // namespace
