// Bad pieces and patterns are refused with messages that name the piece, the edge and the
// numbers; suspicious seams are reported as warnings.
#include <gtest/gtest.h>

#include <string>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/conics.hpp"
#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

// The message of the InvalidInput that `make` throws, printed; empty if it throws none.
template <class F>
std::string refusal(F make) {
  try {
    make();
  } catch (const InvalidInput& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  return {};
}

void expectMentions(const std::string& message, std::initializer_list<const char*> words) {
  ASSERT_FALSE(message.empty()) << "nothing was refused";
  for (const char* w : words) EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' missing in: " << message;
}

std::vector<Edge> square(double side = 100.0) {
  return straightOutline(std::vector<V>{{0, 0}, {side, 0}, {side, side}, {0, side}});
}

TEST(PatternValidation, OpenOutlineNamesThePieceTheEdgesAndTheGap) {
  std::vector<Edge> edges = square();
  edges[2].segments = {Segment::line({100, 100}, {0, 100.5})};  // ends 0.5 mm above where edge 3 starts
  expectMentions(refusal([&] { Piece("front", edges); }), {"piece 'front'", "open", "edge 2", "edge 3", "0.500 mm"});
}

TEST(PatternValidation, GapBetweenSegmentsOfAnEdgeIsRefused) {
  std::vector<Edge> edges = square();
  edges[1].name = "side seam";
  edges[1].segments = {Segment::line({100, 0}, {100, 50}), Segment::line({100, 50.02}, {100, 100})};
  expectMentions(refusal([&] { Piece("front", edges); }),
                 {"piece 'front'", "edge 1 ('side seam')", "segment 0", "segment 1", "0.020 mm"});
  // Within 0.01 mm they join.
  edges[1].segments = {Segment::line({100, 0}, {100, 50}), Segment::line({100, 50.005}, {100, 100})};
  EXPECT_NO_THROW(Piece("front", edges));
}

TEST(PatternValidation, SelfCrossingOutlineNamesTheEdgesThatCross) {
  // A bow tie: edge 0 and edge 2 cross at (50, 50).
  const std::vector<V> bowTie{{0, 0}, {100, 100}, {100, 0}, {0, 100}};
  expectMentions(refusal([&] { Piece("tie", straightOutline(bowTie)); }),
                 {"piece 'tie'", "crosses itself", "edge 0 crosses edge 2", "(50.000, 50.000)"});
}

TEST(PatternValidation, ClockwiseOutlineIsRefused) {
  const std::vector<V> clockwise{{0, 0}, {0, 100}, {100, 100}, {100, 0}};
  expectMentions(refusal([&] { Piece("back", straightOutline(clockwise)); }),
                 {"piece 'back'", "clockwise", "-10000.000 mm²", "reverseOutline"});
}

TEST(PatternValidation, NegativeAllowanceNamesThePieceAndTheEdge) {
  std::vector<Edge> edges = square();
  edges[1].allowanceMm = -5.0;
  expectMentions(refusal([&] { Piece("front", edges); }), {"piece 'front'", "edge 1", "-5.0", "≥ 0"});
  Piece piece("front", square());
  expectMentions(refusal([&] { piece.setAllowance(3, std::nan("")); }), {"piece 'front'", "edge 3", "nan"});
  expectMentions(refusal([&] { piece.setAllowance(4, 10.0); }), {"piece 'front'", "no edge 4", "4 edges"});
}

TEST(PatternValidation, FoldEdgeMustBeStraightAndHaveNoAllowance) {
  std::vector<Edge> edges = square();
  edges[3].onFold = true;
  edges[3].name = "centre front";
  expectMentions(refusal([&] { Piece("front", edges); }),
                 {"edge 3 ('centre front')", "on the fold", "must be 0", "10.000 mm"});
  edges[3].allowanceMm = 0.0;
  const Piece folded("front", edges);
  EXPECT_TRUE(folded.isCutOnFold());
  // A curved fold: the half disc's arc.
  Edge arc;
  Eigen::MatrixXd p(5, 2);
  p << 50, 0, 50, 50, 0, 50, -50, 50, -50, 0;
  Eigen::VectorXd w(5);
  w << 1, std::sqrt(0.5), 1, std::sqrt(0.5), 1;
  arc.segments.push_back(Segment::curve(nurbs::Curve(2, {0, 0, 0, 0.5, 0.5, 1, 1, 1}, p, w)));
  arc.onFold = true;
  arc.allowanceMm = 0.0;
  Edge diameter;
  diameter.segments.push_back(Segment::line({-50, 0}, {50, 0}));
  expectMentions(refusal([&] {
                   Piece("half", {diameter, arc});
                 }),
                 {"piece 'half'", "edge 1", "not straight", "50.000 mm"});
}

Pattern twoPanels() {
  Pattern pattern;
  pattern.name = "skirt";
  pattern.pieces.push_back(test::rectangle(300, 400, 10, 15, 10, 15));
  pattern.pieces.push_back(Piece("back", straightOutline(std::vector<V>{{0, 0}, {300, 0}, {300, 300}, {0, 300}})));
  pattern.pieces[0].grainline = Grainline{{150, 50}, {150, 350}};
  pattern.pieces[1].grainline = Grainline{{150, 50}, {150, 250}};
  return pattern;
}

TEST(PatternValidation, SeamReportGivesBothLengthsAndTheEase) {
  Pattern pattern = twoPanels();
  const Seam side{"side seam", {"rectangle", 1, false}, {"back", 3, true}};
  const SeamReport r = seamReport(pattern, side);
  EXPECT_DOUBLE_EQ(r.firstLengthMm, 400.0);
  EXPECT_DOUBLE_EQ(r.secondLengthMm, 300.0);
  EXPECT_DOUBLE_EQ(r.easeMm, 100.0);
}

TEST(PatternValidation, SeamOnAMissingPieceOrEdgeIsRefused) {
  Pattern pattern = twoPanels();
  pattern.seams.push_back({"sleeve seam", {"rectangle", 1, false}, {"sleeve", 0, false}});
  expectMentions(refusal([&] { (void)checkPattern(pattern); }),
                 {"seam 'sleeve seam'", "piece 'sleeve'", "rectangle, back"});
  pattern.seams[0] = {"side seam", {"rectangle", 1, false}, {"back", 7, false}};
  expectMentions(refusal([&] { (void)seamReport(pattern, pattern.seams[0]); }),
                 {"seam 'side seam'", "edge 7", "piece 'back'", "4 edges"});
  pattern.seams[0] = {"", {"back", 2, false}, {"back", 2, true}};
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"seam 0", "to itself"});
}

TEST(PatternValidation, SeamOfVeryDifferentLengthsIsAWarningWithBothNumbers) {
  Pattern pattern = twoPanels();
  pattern.seams.push_back({"side seam", {"rectangle", 1, false}, {"back", 3, true}});
  const std::vector<std::string> warnings = checkPattern(pattern);
  ASSERT_EQ(warnings.size(), 1u);
  std::printf("warning: %s\n", warnings[0].c_str());
  expectMentions(warnings[0], {"side seam", "400.0 mm", "300.0 mm", "100.0 mm"});
  // 3 % of ease, as in a sleeve cap, is no warning.
  pattern.pieces[1] = Piece("back", straightOutline(std::vector<V>{{0, 0}, {300, 0}, {300, 388}, {0, 388}}));
  pattern.pieces[1].grainline = Grainline{{150, 50}, {150, 250}};
  EXPECT_TRUE(checkPattern(pattern).empty());
}

TEST(PatternValidation, MarkingsMustFitThePiece) {
  Pattern pattern = twoPanels();
  pattern.pieces[1].notches.push_back({3, 310.0, NotchKind::Slit});
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"piece 'back'", "notch 0", "310", "300.0 mm long"});
  pattern.pieces[1].notches[0] = {4, 10.0, NotchKind::T};
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"piece 'back'", "notch 0", "edge 4"});
  pattern.pieces[1].notches[0] = {3, 150.0, NotchKind::T};
  pattern.pieces[1].quantity = 3;
  pattern.pieces[1].mirrored = true;
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"piece 'back'", "mirrored pairs", "3 times"});
  pattern.pieces[1].quantity = 2;
  pattern.pieces[1].drillHoles.push_back({{150, 150}, 0.0});
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"piece 'back'", "drill hole 0", "diameter"});
  pattern.pieces[1].drillHoles[0].diameterMm = 4.0;
  pattern.pieces.push_back(test::rectangle(10, 10, 1, 1, 1, 1));
  expectMentions(refusal([&] { (void)checkPattern(pattern); }), {"two pieces", "'rectangle'"});
  pattern.pieces.pop_back();
  pattern.pieces[1].grainline.reset();
  const std::vector<std::string> warnings = checkPattern(pattern);
  ASSERT_EQ(warnings.size(), 1u);
  expectMentions(warnings[0], {"piece 'back'", "no grainline"});
}

}  // namespace
}  // namespace sartor::geom::pattern
