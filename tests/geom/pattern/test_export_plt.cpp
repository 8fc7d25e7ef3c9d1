// HP-GL for cutting plotters: the PU/PD polylines parsed back are the cutting lines to one
// plotter unit (0.025 mm), the seam lines are drawn with pen 2, the notches cut with pen 1.
#include <gtest/gtest.h>

#include <sstream>

#include "pattern_test_support.hpp"
#include "sartor/geom/pattern/plt.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"
#include "test_export_support.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

struct Stroke {
  int pen = 0;
  std::vector<V> points;  // mm
};

/// The strokes of an HP-GL program: each PU starts one, PDs extend it.
std::vector<Stroke> parseHpgl(const std::string& text, std::vector<std::string>& commands) {
  std::vector<Stroke> strokes;
  int pen = 0;
  std::string command;
  std::istringstream in(text);
  while (std::getline(in, command, ';')) {
    while (!command.empty() && (command.front() == '\n' || command.front() == ' ')) command.erase(0, 1);
    if (command.empty()) continue;
    commands.push_back(command.substr(0, 2));
    const std::string op = command.substr(0, 2);
    std::vector<long> values;
    std::string numbers = command.substr(2);
    for (char& c : numbers) {
      if (c == ',') c = ' ';
    }
    std::istringstream v(numbers);
    for (long x; v >> x;) values.push_back(x);
    if (op == "SP") pen = values.empty() ? 0 : static_cast<int>(values[0]);
    if (op == "PU" && values.size() >= 2) strokes.push_back({pen, {V(values[0], values[1]) / kPltUnitsPerMm}});
    if (op == "PD") {
      EXPECT_FALSE(strokes.empty()) << "PD before any PU";
      for (size_t i = 0; i + 1 < values.size(); i += 2) strokes.back().points.push_back(V(values[i], values[i + 1]) / kPltUnitsPerMm);
    }
  }
  return strokes;
}

TEST(ExportPlt, CuttingLinesComeBackToOnePlotterUnit) {
  const GradedPattern graded = test::gradedBodice();
  std::ostringstream out;
  writePlt(graded, out);
  const std::string text = out.str();
  test::writeText(test::exportDir() / "bodice.plt", text);
  std::vector<std::string> commands;
  const std::vector<Stroke> strokes = parseHpgl(text, commands);
  ASSERT_GE(commands.size(), 3u);
  EXPECT_EQ(commands.front(), "IN");
  EXPECT_EQ(commands[1], "SP");
  EXPECT_EQ(text.substr(text.size() - 8), "PU;SP0;\n");

  const SheetLayout layout = layOutSheet(graded, {1600.0, 10.0, false, false});
  // Per piece: the seam line (pen 2), then each notch's cuts, then the cutting line (pen 1).
  size_t at = 0;
  double worstCut = 0.0;
  double worstSeam = 0.0;
  double worstNotch = 0.0;
  size_t notchStrokes = 0;
  for (const SheetItem& item : layout.items) {
    const Piece& piece = graded.patterns[static_cast<size_t>(item.size)].pieces[static_cast<size_t>(item.piece)];
    ASSERT_LT(at, strokes.size());
    const Stroke& seam = strokes[at++];
    EXPECT_EQ(seam.pen, 2);
    std::vector<V> truth = piece.outlinePolyline(0.001);
    for (V& p : truth) p += item.offset;
    for (const V& p : seam.points) worstSeam = std::max(worstSeam, test::distanceToBoundary(p, truth));
    size_t cuts = 0;
    for (const Notch& n : piece.notches) cuts += n.kind == NotchKind::DoubleSlit ? 2 : n.kind == NotchKind::TripleSlit ? 3 : n.kind == NotchKind::T ? 2 : 1;
    for (size_t k = 0; k < cuts; ++k) {
      ASSERT_LT(at, strokes.size());
      const Stroke& notch = strokes[at++];
      EXPECT_EQ(notch.pen, 1);
      EXPECT_LE(notch.points.size(), 3u);
      // A notch's cut reaches the seam line.
      double nearest = std::numeric_limits<double>::infinity();
      for (const V& p : notch.points) nearest = std::min(nearest, test::distanceToBoundary(p, truth));
      worstNotch = std::max(worstNotch, nearest);
      ++notchStrokes;
    }
    ASSERT_LT(at, strokes.size());
    const Stroke& cut = strokes[at++];
    EXPECT_EQ(cut.pen, 1);
    const std::vector<V> line = cuttingLine(piece);
    ASSERT_EQ(cut.points.size(), line.size() + 1) << piece.id() << ": closed back to its start";
    for (size_t i = 0; i < cut.points.size(); ++i) {
      worstCut = std::max(worstCut, (cut.points[i] - (line[i % line.size()] + item.offset)).norm());
    }
  }
  EXPECT_EQ(at, strokes.size());
  std::printf("HP-GL: %zu strokes, %zu notch cuts; cutting lines worst %.4f mm, seam lines %.4f mm off the seam line, notch cuts "
              "reach it within %.4f mm (1 unit = 0.025 mm)\n",
              strokes.size(), notchStrokes, worstCut, worstSeam, worstNotch);
  EXPECT_LE(worstCut, 0.025);
  EXPECT_LE(worstSeam, 0.025 + 0.005);
  EXPECT_LE(worstNotch, 0.025);
}

TEST(ExportPlt, OneSizePatternPlotsAsItsOnlySize) {
  std::ostringstream a;
  std::ostringstream b;
  writePlt(test::bodice(1, 1, "38"), a);
  writePlt(singleSize(test::bodice(1, 1, "38"), "38"), b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_GT(a.str().size(), 1000u);
}

}  // namespace
}  // namespace sartor::geom::pattern
