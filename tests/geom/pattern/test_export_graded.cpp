// A graded pattern: its structure check names the size and piece that differ, and its grade
// rules are the corners' moves from the base size.
#include <gtest/gtest.h>

#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/graded_pattern.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"
#include "test_export_support.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

void expectRefused(const GradedPattern& graded, const std::vector<std::string>& words) {
  try {
    checkGraded(graded);
    ADD_FAILURE() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    std::printf("refused: %s\n", e.what());
    for (const std::string& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(GradedPattern, GradeRulesAreTheCornersMovesFromTheBaseSize) {
  const GradedPattern graded = test::gradedBodice();
  EXPECT_NO_THROW(checkGraded(graded));
  EXPECT_EQ(graded.base().pieces[0].edge(1).start(), V(250.1, 0));
  const std::vector<GradeRule> rules = gradeRules(graded);
  ASSERT_EQ(rules.size(), 6u + 4u);
  EXPECT_EQ(rules[0].piece, "front");
  EXPECT_EQ(rules[7].piece, "back");
  EXPECT_EQ(rules[7].point, 1);
  double worst = 0.0;
  for (const GradeRule& rule : rules) {
    const V c = graded.base().findPiece(rule.piece)->edge(rule.point).start();
    ASSERT_EQ(rule.deltas.size(), 3u);
    EXPECT_EQ(rule.deltas[1], V::Zero());
    for (int k = -1; k <= 1; ++k) worst = std::max(worst, (rule.deltas[static_cast<size_t>(k + 1)] - V(0.04 * k * c.x(), 0.03 * k * c.y())).norm());
  }
  std::printf("grade rules: %zu corners x 3 sizes, worst error against the scaling %.2e mm\n", rules.size(), worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(GradedPattern, SingleSizeIsAGradedPatternOfOneSize) {
  const GradedPattern one = singleSize(test::bodice(1, 1, "M"), "M");
  EXPECT_NO_THROW(checkGraded(one));
  EXPECT_EQ(one.base().pieces.size(), 2u);
  for (const GradeRule& rule : gradeRules(one)) EXPECT_EQ(rule.deltas, std::vector<V>{V::Zero()});
}

TEST(GradedPattern, StructureThatDiffersIsRefusedNamingSizeAndPiece) {
  {
    GradedPattern g = test::gradedBodice();
    g.patterns[2].pieces.pop_back();
    expectRefused(g, {"size '40'", "1 pieces"});
  }
  {
    GradedPattern g = test::gradedBodice();
    g.patterns[0].pieces[1] = Piece("sleeve", straightOutline(std::vector<V>{{0, 0}, {1, 0}, {1, 1}}));
    expectRefused(g, {"size '36'", "piece 'back'", "missing"});
  }
  {
    GradedPattern g = test::gradedBodice();
    g.patterns[2].pieces[1] = Piece("back", straightOutline(std::vector<V>{{0, 0}, {260, 0}, {260, 500}}));
    expectRefused(g, {"size '40'", "piece 'back'", "3 edges", "has 4"});
  }
  {
    GradedPattern g = test::gradedBodice();
    g.patterns[0].seams[0].second.edge = 1;
    expectRefused(g, {"size '36'", "seam 0", "side seam"});
  }
  {
    GradedPattern g = test::gradedBodice();
    g.baseSize = "42";
    expectRefused(g, {"base size '42'"});
  }
  {
    GradedPattern g = test::gradedBodice();
    g.sizes[2] = "36";
    expectRefused(g, {"'36'", "twice"});
  }
}

TEST(SheetLayout, PiecesDoNotOverlapAndStayOnTheSheet) {
  const GradedPattern graded = test::gradedBodice();
  SheetLayoutOptions options;
  options.widthMm = 900.0;
  options.testSquare = true;
  const SheetLayout layout = layOutSheet(graded, options);
  ASSERT_EQ(layout.items.size(), 6u);
  ASSERT_TRUE(layout.testSquare.has_value());
  EXPECT_NEAR(layout.testSquare->sizes().x(), 100.0, 1e-12);
  std::vector<Eigen::AlignedBox2d> boxes{*layout.testSquare};
  for (const SheetItem& item : layout.items) boxes.push_back(item.box);
  const Eigen::AlignedBox2d sheet(V::Zero(), V(layout.widthMm, layout.heightMm));
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(sheet.contains(boxes[i])) << i;
    for (size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(boxes[i].intersects(boxes[j])) << i << " and " << j;
  }
  // Each piece's cutting line lies inside its box once placed.
  for (const SheetItem& item : layout.items) {
    const Piece& piece = graded.patterns[static_cast<size_t>(item.size)].pieces[static_cast<size_t>(item.piece)];
    for (const V& p : piece.outlinePolyline()) EXPECT_TRUE(item.box.contains(p + item.offset));
  }
  std::printf("layout: %zu pieces and the test square on %.0f x %.0f mm\n", layout.items.size(), layout.widthMm, layout.heightMm);
}

}  // namespace
}  // namespace sartor::geom::pattern
