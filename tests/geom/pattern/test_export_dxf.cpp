// DXF-AAMA and DXF-ASTM: a round trip to 0.01 mm, the file an independent reader (Python's
// ezdxf, through dxf_check.py) accepts with the expected layers and counts, the RUL grade
// rules, pieces as other CAD writes them, and clear refusals of malformed files.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/dxf.hpp"
#include "sartor/geom/pattern/rul.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"
#include "test_export_support.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;
using test::bodice;
using test::gradedBodice;

std::string dxfText(const GradedPattern& graded, DxfFlavour flavour) {
  std::ostringstream out;
  writeDxf(graded, out, flavour);
  return out.str();
}

GradedPattern readText(const std::string& text) {
  std::istringstream in(text);
  return readDxf(in);
}

/// The worst distance from the points of `a` to the closed polyline `b`.
double worstDistance(const std::vector<V>& a, const std::vector<V>& b) {
  double worst = 0.0;
  for (const V& p : a) worst = std::max(worst, test::distanceToBoundary(p, b));
  return worst;
}

struct Errors {
  double corner = 0, outline = 0, notch = 0, grain = 0, allowance = 0, marking = 0;
};

/// Compares a piece read back with the one written; returns the worst errors (mm).
Errors compare(const Piece& written, const Piece& read, bool astm) {
  Errors e;
  const std::string what = "piece '" + written.id() + "'";
  EXPECT_EQ(read.id(), written.id());
  EXPECT_EQ(read.name, written.name) << what;
  EXPECT_EQ(read.quantity, written.quantity) << what;
  EXPECT_EQ(read.mirrored, written.mirrored) << what;
  EXPECT_EQ(read.nEdges(), written.nEdges()) << what;
  if (read.nEdges() != written.nEdges()) return e;
  for (int i = 0; i < written.nEdges(); ++i) {
    e.corner = std::max(e.corner, (read.edge(i).start() - written.edge(i).start()).norm());
    e.allowance = std::max(e.allowance, std::abs(read.edge(i).allowanceMm - written.edge(i).allowanceMm));
    EXPECT_EQ(read.edge(i).onFold, written.edge(i).onFold) << what << " edge " << i;
  }
  // Both ways: the read polyline lies on the true seam line, and the true one on it.
  const std::vector<V> truth = written.outlinePolyline(0.0005);
  const std::vector<V> back = read.outlinePolyline();
  e.outline = std::max(worstDistance(back, truth), worstDistance(truth, back));
  EXPECT_EQ(read.notches.size(), written.notches.size()) << what;
  for (size_t k = 0; k < std::min(read.notches.size(), written.notches.size()); ++k) {
    // Read notches come sorted by edge and position.
    const Notch& w = written.notches[k];
    auto match = read.notches.end();
    for (auto r = read.notches.begin(); r != read.notches.end(); ++r) {
      if (r->edge == w.edge && (match == read.notches.end() || std::abs(r->positionMm - w.positionMm) < std::abs(match->positionMm - w.positionMm))) {
        match = r;
      }
    }
    if (match == read.notches.end()) {
      ADD_FAILURE() << what << ": no notch on edge " << w.edge;
      continue;
    }
    NotchKind expected = w.kind;
    if (w.kind == NotchKind::V || (w.kind == NotchKind::T && !astm)) expected = NotchKind::Slit;
    EXPECT_EQ(match->kind, expected) << what << " notch on edge " << w.edge;
    e.notch = std::max(e.notch, (read.pointOnEdge(match->edge, match->positionMm) - written.pointOnEdge(w.edge, w.positionMm)).norm());
  }
  EXPECT_EQ(read.grainline.has_value(), written.grainline.has_value()) << what;
  if (read.grainline && written.grainline) {
    e.grain = std::max((read.grainline->start - written.grainline->start).norm(), (read.grainline->end - written.grainline->end).norm());
  }
  EXPECT_EQ(read.drillHoles.size(), written.drillHoles.size()) << what;
  for (size_t k = 0; k < std::min(read.drillHoles.size(), written.drillHoles.size()); ++k) {
    e.marking = std::max(e.marking, (read.drillHoles[k].position - written.drillHoles[k].position).norm());
    EXPECT_NEAR(read.drillHoles[k].diameterMm, written.drillHoles[k].diameterMm, 1e-6) << what;
  }
  // Internal lines, then darts as internal lines of their two legs.
  EXPECT_EQ(read.internalLines.size(), written.internalLines.size() + written.darts.size()) << what;
  if (read.internalLines.size() == written.internalLines.size() + written.darts.size()) {
    for (size_t k = 0; k < written.internalLines.size(); ++k) {
      const auto& ws = written.internalLines[k].segments;
      const auto& rs = read.internalLines[k].segments;
      EXPECT_EQ(rs.size(), ws.size()) << what;
      for (size_t j = 0; j < std::min(rs.size(), ws.size()); ++j) {
        e.marking = std::max({e.marking, (rs[j].start() - ws[j].start()).norm(), (rs[j].end() - ws[j].end()).norm()});
      }
    }
    for (size_t k = 0; k < written.darts.size(); ++k) {
      const auto& rs = read.internalLines[written.internalLines.size() + k].segments;
      EXPECT_EQ(rs.size(), 2u) << what;
      if (rs.size() != 2) continue;
      e.marking = std::max({e.marking, (rs[0].start() - written.darts[k].firstLeg).norm(), (rs[0].end() - written.darts[k].apex).norm(),
                            (rs[1].end() - written.darts[k].secondLeg).norm()});
    }
  }
  EXPECT_EQ(read.labels.size(), written.labels.size()) << what;
  for (size_t k = 0; k < std::min(read.labels.size(), written.labels.size()); ++k) {
    EXPECT_EQ(read.labels[k].text, written.labels[k].text) << what;
    EXPECT_NEAR(read.labels[k].rotationDeg, written.labels[k].rotationDeg, 1e-9) << what;
    e.marking = std::max(e.marking, (read.labels[k].position - written.labels[k].position).norm());
  }
  return e;
}

void expectSame(const GradedPattern& written, const GradedPattern& read, bool astm, const std::string& what) {
  Errors worst;
  for (size_t s = 0; s < read.sizes.size(); ++s) {
    const size_t ws = static_cast<size_t>(std::find(written.sizes.begin(), written.sizes.end(), read.sizes[s]) - written.sizes.begin());
    ASSERT_LT(ws, written.sizes.size()) << what << ": size " << read.sizes[s];
    for (const Piece& r : read.patterns[s].pieces) {
      const Piece* w = written.patterns[ws].findPiece(r.id());
      ASSERT_NE(w, nullptr) << r.id();
      const Errors e = compare(*w, r, astm);
      worst.corner = std::max(worst.corner, e.corner);
      worst.outline = std::max(worst.outline, e.outline);
      worst.notch = std::max(worst.notch, e.notch);
      worst.grain = std::max(worst.grain, e.grain);
      worst.allowance = std::max(worst.allowance, e.allowance);
      worst.marking = std::max(worst.marking, e.marking);
    }
  }
  std::printf("%s: worst errors (mm): corners %.2e, seam line both ways %.2e, notches %.2e, grain %.2e, allowances %.2e, "
              "markings %.2e\n",
              what.c_str(), worst.corner, worst.outline, worst.notch, worst.grain, worst.allowance, worst.marking);
  EXPECT_LT(worst.corner, 0.01);
  EXPECT_LT(worst.outline, 0.01);
  EXPECT_LT(worst.notch, 0.01);
  EXPECT_LT(worst.grain, 0.01);
  EXPECT_LT(worst.allowance, 0.01);
  EXPECT_LT(worst.marking, 0.01);
}

TEST(ExportDxf, AamaRoundTripGivesTheSamePiecesToAHundredthOfAMillimetre) {
  const GradedPattern graded = gradedBodice();
  const std::string text = dxfText(graded, DxfFlavour::Aama);
  const GradedPattern read = readText(text);
  // AAMA carries the base size; the other sizes are in the RUL file.
  ASSERT_EQ(read.sizes, std::vector<std::string>{"38"});
  EXPECT_EQ(read.baseSize, "38");
  EXPECT_EQ(read.base().name, "bodice block");
  ASSERT_EQ(read.base().pieces.size(), 2u);
  expectSame(graded, read, false, "AAMA round trip");
  EXPECT_NO_THROW((void)checkPattern(read.base()));  // no seams come back; the pieces are consistent
}

TEST(ExportDxf, AstmGradedNestRoundTripKeepsEverySize) {
  const GradedPattern graded = gradedBodice();
  const GradedPattern read = readText(dxfText(graded, DxfFlavour::Astm));
  ASSERT_EQ(read.sizes, graded.sizes);
  EXPECT_EQ(read.baseSize, "38");
  expectSame(graded, read, true, "ASTM graded nest round trip");
  // The grade rules of what was read are the written ones.
  const std::vector<GradeRule> want = gradeRules(graded);
  const std::vector<GradeRule> got = gradeRules(read);
  ASSERT_EQ(got.size(), want.size());
  double worst = 0.0;
  for (size_t r = 0; r < want.size(); ++r) {
    EXPECT_EQ(got[r].piece, want[r].piece);
    EXPECT_EQ(got[r].point, want[r].point);
    for (size_t s = 0; s < want[r].deltas.size(); ++s) worst = std::max(worst, (got[r].deltas[s] - want[r].deltas[s]).norm());
  }
  std::printf("ASTM: %zu grade rules read back, worst delta error %.2e mm\n", got.size(), worst);
  EXPECT_LT(worst, 0.01);
}

TEST(ExportDxf, FileIsRelease12SevenBitAsciiWithoutModelSpace) {
  const std::string text = dxfText(gradedBodice(), DxfFlavour::Astm);
  EXPECT_TRUE(std::all_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
  EXPECT_NE(text.find("$ACADVER\r\n  1\r\nAC1009\r\n"), std::string::npos);
  EXPECT_EQ(text.find("$INSUNITS"), std::string::npos);
  EXPECT_EQ(text.find("Model_Space"), std::string::npos);
  EXPECT_EQ(text.find("Paper_Space"), std::string::npos);
  EXPECT_NE(text.find("Units: METRIC"), std::string::npos);
  EXPECT_NE(text.find("Category: Corsage \\U+00E9paul\\U+00E9"), std::string::npos);
  // The header holds $ACADVER alone.
  const size_t header = text.find("HEADER");
  const size_t end = text.find("ENDSEC", header);
  EXPECT_EQ(std::count(text.begin() + static_cast<std::ptrdiff_t>(header), text.begin() + static_cast<std::ptrdiff_t>(end), '$'), 1);
  EXPECT_EQ(text.substr(text.size() - 10), "  0\r\nEOF\r\n");
}

// The independent reader: ezdxf opens the file and finds the layers, blocks and counts.
TEST(ExportDxf, EzdxfReadsTheExpectedLayersBlocksAndCounts) {
  if (std::system("python3 -c 'import ezdxf' 2>/dev/null") != 0) {
    GTEST_SKIP() << "python3 with ezdxf is not installed (Debian: python3-ezdxf): the DXF is not checked by an independent reader";
  }
  const GradedPattern graded = gradedBodice();
  for (const DxfFlavour flavour : {DxfFlavour::Aama, DxfFlavour::Astm}) {
    const bool astm = flavour == DxfFlavour::Astm;
    const std::string name = astm ? "bodice_astm" : "bodice_aama";
    const test::fs::path dxf = test::exportDir() / (name + ".dxf");
    test::writeText(dxf, dxfText(graded, flavour));
    // What each block must hold, from the pattern itself.
    nlohmann::json expected;
    expected["flavour"] = astm ? "astm" : "aama";
    expected["sample_size"] = graded.baseSize;
    int rule = 1;
    std::map<std::string, int> firstRule;
    for (const Piece& p : graded.base().pieces) {
      firstRule[p.id()] = rule;
      rule += p.nEdges();
    }
    for (size_t s = 0; s < graded.sizes.size(); ++s) {
      if (!astm && graded.sizes[s] != graded.baseSize) continue;
      for (const Piece& p : graded.patterns[s].pieces) {
        nlohmann::json b;
        b["piece"] = p.id();
        b["category"] = p.name;
        b["size"] = graded.sizes[s];
        b["quantity"] = p.quantity;
        b["corners"] = p.nEdges();
        b["area"] = p.area();
        b["cut_vertices"] = cuttingLine(p).size();
        int slits = 0;
        int tNotches = 0;
        for (const Notch& n : p.notches) {
          const int cuts = n.kind == NotchKind::DoubleSlit ? 2 : n.kind == NotchKind::TripleSlit ? 3 : 1;
          (astm && n.kind == NotchKind::T ? tNotches : slits) += cuts;
        }
        int folds = 0;
        for (const Edge& e : p.edges()) folds += e.onFold ? 1 : 0;
        b["layers"] = {{"4", {{"LINE", slits}}},
                       {"6", {{"LINE", folds}}},
                       {"7", {{"LINE", p.grainline ? 1 : 0}}},
                       {"8", {{"POLYLINE", p.internalLines.size() + p.darts.size()}}},
                       {"13", {{"POINT", p.drillHoles.size()}, {"CIRCLE", p.drillHoles.size()}}},
                       {"14", {{"POLYLINE", 1}}},
                       {"15", {{"TEXT", p.labels.size()}}},
                       {"80", {{"LINE", tNotches}}}};
        nlohmann::json rules = nlohmann::json::array();
        for (int i = 0; i < p.nEdges(); ++i) {
          rules.push_back({{"rule", firstRule[p.id()] + i}, {"x", p.edge(i).start().x()}, {"y", p.edge(i).start().y()}});
        }
        b["rules"] = rules;
        expected["blocks"].push_back(b);
      }
    }
    const test::fs::path expectation = test::exportDir() / (name + ".expected.json");
    test::writeText(expectation, expected.dump(1));
    const std::string command = "python3 " + std::string(SARTOR_PATTERN_TEST_DIR) + "/dxf_check.py " + dxf.string() + " " +
                                expectation.string() + " 2>&1";
    int status = 0;
    const std::string output = test::run(command, status);
    std::printf("%s", output.c_str());
    EXPECT_EQ(status, 0) << command << "\n" << output;
  }
}

// And the other way: a piece that ezdxf writes as R12 (its own header, tables, handles and
// $MODEL_SPACE blocks), in inches, is read as that piece in mm.
TEST(ExportDxf, ReadsAPieceThatEzdxfWrites) {
  if (std::system("python3 -c 'import ezdxf' 2>/dev/null") != 0) {
    GTEST_SKIP() << "python3 with ezdxf is not installed (Debian: python3-ezdxf): no DXF from an independent writer";
  }
  const test::fs::path dxf = test::exportDir() / "foreign_sleeve.dxf";
  const std::string command = "python3 " + std::string(SARTOR_PATTERN_TEST_DIR) + "/dxf_check.py --write-foreign " + dxf.string() + " 2>&1";
  int status = 0;
  std::printf("%s", test::run(command, status).c_str());
  ASSERT_EQ(status, 0) << command;
  std::ifstream in(dxf, std::ios::binary);
  const GradedPattern read = readDxf(in);
  ASSERT_EQ(read.sizes, std::vector<std::string>{"M"});
  ASSERT_EQ(read.base().pieces.size(), 1u);
  const Piece& sleeve = read.base().pieces[0];
  EXPECT_EQ(sleeve.id(), "SLEEVE");
  EXPECT_EQ(sleeve.quantity, 2);
  ASSERT_EQ(sleeve.nEdges(), 4);
  const std::vector<V> corners{{0, 0}, {14, 0}, {12, 20}, {2, 20}};
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, (sleeve.edge(i).start() - 25.4 * corners[static_cast<size_t>(i)]).norm());
  const double area = 25.4 * 25.4 * (14 + 10) / 2.0 * 20;
  std::printf("ezdxf's sleeve: %d edges, corners within %.2e mm, area %.3f mm² (exact %.3f), %zu notch, grain %s\n", sleeve.nEdges(),
              worst, sleeve.area(), area, sleeve.notches.size(), sleeve.grainline ? "read" : "missing");
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(sleeve.area(), area, 1e-6);
  ASSERT_EQ(sleeve.notches.size(), 1u);
  EXPECT_NEAR((sleeve.pointOnEdge(sleeve.notches[0].edge, sleeve.notches[0].positionMm) - V(7 * 25.4, 0)).norm(), 0.0, 1e-9);
  ASSERT_TRUE(sleeve.grainline.has_value());
  EXPECT_NEAR((sleeve.grainline->start - V(7 * 25.4, 2 * 25.4)).norm(), 0.0, 1e-9);
}

TEST(ExportDxf, RulFileHoldsEveryCornersRuleForEverySize) {
  const GradedPattern graded = gradedBodice();
  std::ostringstream out;
  writeRul(graded, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("NUMBER OF SIZES: 3\r\n"), std::string::npos);
  EXPECT_NE(text.find("SIZE LIST: 36 38 40\r\n"), std::string::npos);
  EXPECT_NE(text.find("SAMPLE SIZE: 38\r\n"), std::string::npos);
  EXPECT_NE(text.find("RULE: DELTA 1\r\n"), std::string::npos);
  test::writeText(test::exportDir() / "bodice.rul", text);
  std::istringstream in(text);
  const RuleTable table = readRul(in);
  EXPECT_EQ(table.sizes, graded.sizes);
  EXPECT_EQ(table.sampleSize, "38");
  // The rules against the scaling the sizes were made by: a corner (x, y) of the base moves
  // by (±0.04 x, ±0.03 y) / (1 ± 0) — exactly the corner's position scaled.
  const Pattern& base = graded.base();
  int rule = 1;
  double worst = 0.0;
  for (const Piece& piece : base.pieces) {
    for (int i = 0; i < piece.nEdges(); ++i, ++rule) {
      ASSERT_EQ(table.rules.count(rule), 1u) << "rule " << rule;
      const std::vector<V>& deltas = table.rules.at(rule);
      ASSERT_EQ(deltas.size(), 3u);
      const V c = piece.edge(i).start();
      for (int k = -1; k <= 1; ++k) {
        const V expected(0.04 * k * c.x(), 0.03 * k * c.y());
        worst = std::max(worst, (deltas[static_cast<size_t>(k + 1)] - expected).norm());
      }
    }
  }
  EXPECT_EQ(table.rules.size(), static_cast<size_t>(rule - 1));
  std::printf("RUL: %zu rules for 3 sizes, worst delta error %.2e mm (written to 0.001 mm)\n", table.rules.size(), worst);
  EXPECT_LT(worst, 0.0006);
}

TEST(ExportDxf, RulRefusesARuleWithTooFewDeltas) {
  std::istringstream in("NUMBER OF SIZES: 2\nSIZE LIST: S M\nSAMPLE SIZE: M\nRULE: DELTA 1\n0,0\nRULE: DELTA 2\n1,1\n0,0\nEND\n");
  try {
    (void)readRul(in);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    std::printf("refused: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
  }
}

// A piece as other CAD writes it: a boundary of LINEs in inches with turn points, no sew
// line; a D-shaped piece as one closed POLYLINE with a bulge; an unknown layer.
TEST(ExportDxf, ReadsPiecesAsOtherCadWritesThem) {
  auto g = [](int code, const std::string& value) { return std::to_string(code) + "\n" + value + "\n"; };
  std::string dxf = g(0, "SECTION") + g(2, "BLOCKS");
  dxf += g(0, "BLOCK") + g(8, "0") + g(2, "SQUARE") + g(70, "0") + g(10, "0") + g(20, "0") + g(3, "SQUARE");
  dxf += g(0, "TEXT") + g(8, "1") + g(10, "1") + g(20, "1") + g(40, "0.2") + g(1, "Piece Name: SQUARE");
  dxf += g(0, "TEXT") + g(8, "1") + g(10, "1") + g(20, "2") + g(40, "0.2") + g(1, "Quantity: 4");
  const std::vector<V> corners{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (size_t i = 0; i < 4; ++i) {
    const V& a = corners[(4 - i) % 4];  // clockwise, as some systems write
    const V& b = corners[(3 - i) % 4];
    dxf += g(0, "LINE") + g(8, "1") + g(10, std::to_string(a.x())) + g(20, std::to_string(a.y())) + g(11, std::to_string(b.x())) +
           g(21, std::to_string(b.y()));
    dxf += g(0, "POINT") + g(8, "2") + g(10, std::to_string(a.x())) + g(20, std::to_string(a.y()));
  }
  dxf += g(0, "LINE") + g(8, "4") + g(10, "5") + g(20, "0") + g(11, "5") + g(21, "0.25");
  dxf += g(0, "LINE") + g(8, "7") + g(10, "5") + g(20, "1") + g(11, "5") + g(21, "9");
  dxf += g(0, "CIRCLE") + g(8, "99") + g(10, "5") + g(20, "5") + g(40, "1");
  dxf += g(0, "ENDBLK") + g(8, "0");
  // A half disc of radius 5 in: the diameter from (10, 0) to (-10, 0)... in inches: bulge 1
  // is a half circle.
  dxf += g(0, "BLOCK") + g(8, "0") + g(2, "D") + g(70, "0") + g(10, "0") + g(20, "0") + g(3, "D");
  dxf += g(0, "POLYLINE") + g(8, "1") + g(66, "1") + g(70, "1");
  dxf += g(0, "VERTEX") + g(8, "1") + g(10, "5") + g(20, "0") + g(42, "1");
  dxf += g(0, "VERTEX") + g(8, "1") + g(10, "-5") + g(20, "0");
  dxf += g(0, "SEQEND") + g(8, "1");
  dxf += g(0, "ENDBLK") + g(8, "0");
  dxf += g(0, "ENDSEC") + g(0, "SECTION") + g(2, "ENTITIES");
  dxf += g(0, "TEXT") + g(8, "1") + g(10, "0") + g(20, "-2") + g(40, "0.2") + g(1, "Units: ENGLISH");
  dxf += g(0, "INSERT") + g(8, "0") + g(2, "SQUARE") + g(10, "0") + g(20, "0");
  dxf += g(0, "ENDSEC") + g(0, "EOF");
  const GradedPattern read = readText(dxf);
  ASSERT_EQ(read.base().pieces.size(), 2u);
  const Piece& square = read.base().pieces[0];
  EXPECT_EQ(square.id(), "SQUARE");
  EXPECT_EQ(square.quantity, 4);
  ASSERT_EQ(square.nEdges(), 4);
  EXPECT_NEAR(square.area(), 254.0 * 254.0, 1e-6);
  EXPECT_EQ(square.edge(0).allowanceMm, 0.0);
  ASSERT_EQ(square.notches.size(), 1u);
  EXPECT_NEAR((square.pointOnEdge(square.notches[0].edge, square.notches[0].positionMm) - V(127, 0)).norm(), 0.0, 1e-9);
  ASSERT_TRUE(square.grainline.has_value());
  EXPECT_NEAR((square.grainline->end - V(127, 228.6)).norm(), 0.0, 1e-9);
  const Piece& d = read.base().pieces[1];
  EXPECT_EQ(d.id(), "D");
  const double halfDisc = std::numbers::pi * 127.0 * 127.0 / 2.0;
  std::printf("other CAD: square %.3f mm² (254² = %.3f), half disc from a bulge %.3f mm² (exact %.3f), %d edges\n", square.area(),
              254.0 * 254.0, d.area(), halfDisc, d.nEdges());
  EXPECT_NEAR(d.area(), halfDisc, halfDisc * 1e-4);
}

/// Expects reading `text` to throw InvalidInput whose message has every one of `words`.
void expectRefused(const std::string& text, const std::vector<std::string>& words, const std::string& what) {
  try {
    (void)readText(text);
    ADD_FAILURE() << what << ": expected InvalidInput";
  } catch (const InvalidInput& e) {
    std::printf("%s: %s\n", what.c_str(), e.what());
    for (const std::string& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << what << ": " << e.what();
  }
}

/// The 1-based line number of the first line equal to `line` after line `after`.
size_t lineOf(const std::string& text, const std::string& line, size_t after = 0) {
  std::istringstream in(text);
  std::string l;
  for (size_t n = 1; std::getline(in, l); ++n) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (n > after && l == line) return n;
  }
  return 0;
}

TEST(ExportDxf, MalformedFilesAreRefusedNamingTheLine) {
  const std::string good = dxfText(singleSize(bodice(1, 1, "38"), "38"), DxfFlavour::Aama);
  // Truncated in the middle of the blocks.
  expectRefused(good.substr(0, good.size() / 2), {"line", "truncated"}, "truncated");
  // Cut after a group code, before its value.
  const size_t blocks = good.find("BLOCKS");
  const size_t codeEnd = good.find("\r\n", blocks + 8);
  expectRefused(good.substr(0, codeEnd + 2), {"line"}, "cut after a group code");
  // A BLOCK without its ENDBLK.
  {
    std::string text = good;
    const size_t at = text.find("  0\r\nENDBLK\r\n  8\r\n0\r\n");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, std::string("  0\r\nENDBLK\r\n  8\r\n0\r\n").size());
    const size_t next = lineOf(text, "BLOCK", lineOf(text, "BLOCK") + 1);
    expectRefused(text, {"line " + std::to_string(next), "ENDBLK", "front"}, "BLOCK without ENDBLK");
  }
  // A coordinate that is not a number.
  {
    std::string text = good;
    const size_t vertex = text.find("VERTEX");
    const size_t x = text.find(" 10\r\n", vertex);
    const size_t valueStart = x + 5;
    const size_t valueEnd = text.find("\r\n", valueStart);
    text.replace(valueStart, valueEnd - valueStart, "12,5");
    size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(valueStart), '\n'));
    expectRefused(text, {"line " + std::to_string(line) + ":", "group code 10", "'12,5'"}, "non-numeric coordinate");
  }
  // A group code that is not an integer.
  {
    std::string text = good;
    const size_t at = text.find("  8\r\n", text.find("POLYLINE"));
    text.replace(at, 3, " 8x");
    expectRefused(text, {"line", "'8x'", "not an integer"}, "bad group code");
  }
  // An unknown layer is fine.
  {
    std::string text = good;
    const size_t at = text.find("  0\r\nENDBLK");
    text.insert(at, "  0\r\nLINE\r\n  8\r\nMY_LAYER\r\n 10\r\n0\r\n 20\r\n0\r\n 11\r\n1\r\n 21\r\n1\r\n");
    EXPECT_NO_THROW((void)readText(text));
  }
  expectRefused("", {"empty"}, "empty file");
}

}  // namespace
}  // namespace sartor::geom::pattern
