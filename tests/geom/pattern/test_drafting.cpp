// The basic blocks drafted from measurement sets, checked on the drafted outlines against the
// measurements and ease they were drafted for: widths at the girth levels, the sleeve cap
// against the armhole, lengths, matching seams; every block valid, its JSON exact, bad sets
// refused with one message naming everything wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/pattern/drafting.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;
constexpr Block kBlocks[] = {Block::Bodice, Block::Sleeve, Block::Skirt, Block::Trousers};

// A measurement set written out by hand: typical adult female values (the ANSUR II medians of
// MEASUREMENTS.md §4 where it has them, the ISO waist a little under the navel girth).
MeasurementSet typicalSet(double girthScale = 1.0, double lengthScale = 1.0) {
  MeasurementSet set;
  const auto put = [&](const char* key, double mm, double scale) { set.values[key].valueMm = mm * scale; };
  // Girths and the widths across the body scale together, lengths along it together.
  for (const auto& [key, mm] : {std::pair{"bust_girth", 940.0}, {"waist_girth", 780.0}, {"hip_girth", 1018.0},
                                {"neck_base_girth", 370.0}, {"upper_arm_girth", 290.0}, {"wrist_girth", 154.0},
                                {"thigh_girth", 613.0}, {"knee_girth", 370.0}, {"ankle_girth", 215.0},
                                {"across_back_width", 340.0}, {"across_front_width", 320.0}, {"shoulder_length", 135.0}}) {
    put(key, mm, girthScale);
  }
  for (const auto& [key, mm] : {std::pair{"stature", 1626.0}, {"back_neck_to_waist", 410.0}, {"front_neck_to_waist", 350.0},
                                {"arm_length", 560.0}, {"waist_height", 1022.0}, {"hip_height", 831.0},
                                {"crotch_height", 780.0}, {"inside_leg_length", 780.0}, {"outside_leg_length", 1040.0},
                                {"knee_height", 448.0}, {"total_crotch_length", 680.0}}) {
    put(key, mm, lengthScale);
  }
  return set;
}

// A standard mannequin as the measurement engine measures it: a full real set.
MeasurementSet measuredMannequin(Sex sex) {
  const MeasurementSet s = measureBody(buildMannequin(defaultMannequin(sex))).measurements;
  for (const auto& [key, why] : s.notMeasured) std::printf("mannequin: %s not measured: %s\n", key.c_str(), why.c_str());
  return s;
}
const MeasurementSet& femaleMannequinSet() {
  static const MeasurementSet set = measuredMannequin(Sex::Female);
  return set;
}
const MeasurementSet& maleMannequinSet() {
  static const MeasurementSet set = measuredMannequin(Sex::Male);
  return set;
}

struct NamedSet {
  const char* name;
  MeasurementSet set;
};
std::vector<NamedSet> measurementSets() {
  return {{"typical", typicalSet()}, {"mannequin", femaleMannequinSet()}, {"male mannequin", maleMannequinSet()}};
}

double value(const MeasurementSet& set, const char* key) {
  const auto v = set.valueMm(key);
  EXPECT_TRUE(v.has_value()) << key;
  return v.value_or(std::nan(""));
}

double ease(Block block, const char* key, const DraftingOptions& options = {}) {
  const auto given = options.easeMm.find(key);
  return given != options.easeMm.end() ? given->second : defaultEaseMm(block).at(key);
}

// Prints value, target and error, and expects the error within the tolerance.
void expectClose(const std::string& what, double v, double target, double tolerance) {
  std::printf("  %-58s %9.3f  target %9.3f  error %+8.4f mm (tolerance %.2f)\n", what.c_str(), v, target, v - target, tolerance);
  EXPECT_NEAR(v, target, tolerance) << what;
}

const Piece& piece(const Pattern& p, const char* id) {
  const Piece* found = p.findPiece(id);
  if (!found) throw std::runtime_error(std::string("no piece ") + id);
  return *found;
}

int edge(const Piece& piece, const std::string& name) {
  for (int i = 0; i < piece.nEdges(); ++i) {
    if (piece.edge(i).name == name) return i;
  }
  ADD_FAILURE() << "piece '" << piece.id() << "' has no edge '" << name << "'";
  return 0;
}

const Seam& seam(const Pattern& p, const std::string& name) {
  for (const Seam& s : p.seams) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no seam " + name);
}

// The piece's extent across the horizontal line y, on its seam line sampled to 1 µm: from
// the leftmost to the rightmost crossing.
double widthAt(const Piece& piece, double y) {
  const std::vector<V> outline = piece.outlinePolyline(0.001);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (size_t i = 0; i < outline.size(); ++i) {
    const V& a = outline[i];
    const V& b = outline[(i + 1) % outline.size()];
    if ((a.y() - y) * (b.y() - y) > 0.0 || a.y() == b.y()) continue;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo;
}

double distanceToEdge(const Piece& piece, int e, const V& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : piece.edge(e).segments) {
    const std::vector<V> points = s.sample(0.001);
    for (size_t i = 1; i < points.size(); ++i) {
      const V ab = points[i] - points[i - 1];
      const double t = std::clamp((p - points[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - points[i - 1] - t * ab).norm());
    }
  }
  return best;
}

// The waist seam once its darts are sewn: the waist edge's length less the opening of every
// dart whose legs are on it.
double waistAfterDarts(const Piece& piece) {
  const int waist = edge(piece, "waist");
  double length = piece.edgeLength(waist);
  int darts = 0;
  for (const Dart& d : piece.darts) {
    if (distanceToEdge(piece, waist, d.firstLeg) < 0.01 && distanceToEdge(piece, waist, d.secondLeg) < 0.01) {
      length -= (d.firstLeg - d.secondLeg).norm();
      ++darts;
    }
  }
  EXPECT_GT(darts, 0) << piece.id() << ": no dart on the waist";
  return length;
}

double seamEase(const Pattern& p, const std::string& name) {
  const SeamReport r = seamReport(p, seam(p, name));
  std::printf("  seam %-22s %9.3f vs %9.3f  ease %+8.4f mm\n", name.c_str(), r.firstLengthMm, r.secondLengthMm, r.easeMm);
  return r.easeMm;
}

// The drafted pattern as an SVG (y up), for looking at.
void writeSvg(const Pattern& p, const std::string& file) {
  namespace fs = std::filesystem;
  fs::create_directories(SARTOR_TEST_OUTPUT_DIR);
  double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
  std::string body;
  for (const Piece& piece : p.pieces) {
    const std::vector<V> lines[2] = {piece.outlinePolyline(0.2), cuttingLine(piece)};
    for (int k = 0; k < 2; ++k) {
      const std::vector<V>& line = lines[k];
      std::string d;
      for (const V& q : line) {
        minX = std::min(minX, q.x()), maxX = std::max(maxX, q.x()), minY = std::min(minY, q.y()), maxY = std::max(maxY, q.y());
        d += (d.empty() ? "M" : "L") + std::to_string(q.x()) + "," + std::to_string(-q.y()) + " ";
      }
      body += "<path d=\"" + d + "Z\" fill=\"none\" stroke=\"" + (k == 0 ? "black" : "grey") + "\" stroke-width=\"0.5\"/>\n";
    }
    for (const Dart& dart : piece.darts) {
      body += "<path d=\"M" + std::to_string(dart.firstLeg.x()) + "," + std::to_string(-dart.firstLeg.y()) + " L" +
              std::to_string(dart.apex.x()) + "," + std::to_string(-dart.apex.y()) + " L" + std::to_string(dart.secondLeg.x()) +
              "," + std::to_string(-dart.secondLeg.y()) + "\" fill=\"none\" stroke=\"red\" stroke-width=\"0.5\"/>\n";
    }
    for (const Notch& n : piece.notches) {
      const V q = piece.pointOnEdge(n.edge, n.positionMm);
      body += "<circle cx=\"" + std::to_string(q.x()) + "\" cy=\"" + std::to_string(-q.y()) + "\" r=\"3\" fill=\"blue\"/>\n";
    }
  }
  std::ofstream out(fs::path(SARTOR_TEST_OUTPUT_DIR) / file);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << minX - 20 << " " << -maxY - 20 << " " << maxX - minX + 40 << " "
      << maxY - minY + 40 << "\">\n"
      << body << "</svg>\n";
}

TEST(Drafting, BlockNamesRoundTrip) {
  for (const Block b : kBlocks) {
    EXPECT_EQ(parseBlock(toString(b)), b);
    EXPECT_FALSE(measurementsNeeded(b).empty());
  }
  EXPECT_EQ(toString(Block::Trousers), "trousers");
  EXPECT_FALSE(parseBlock("dress").has_value());
}

TEST(Drafting, BodiceWidthsAtTheBustLineAndTheWaist) {
  for (const auto& [name, set] : measurementSets()) {
    for (const double bustEase : {100.0, 60.0}) {
      DraftingOptions options;
      options.easeMm["bust_girth"] = bustEase;
      const Pattern p = draftBlock(Block::Bodice, set, options);
      const Piece& back = piece(p, "back");
      const Piece& front = piece(p, "front");
      std::printf("%s set, bust ease %.0f mm:\n", name, bustEase);
      // The bust line: just below the underarm point, where the side seam runs straight down.
      const double underarm = back.edge(edge(back, "side seam")).end().y();
      for (const double below : {1.0, 20.0}) {
        expectClose("back + front width " + std::to_string(int(below)) + " mm below the underarm",
                    widthAt(back, underarm - below) + widthAt(front, underarm - below),
                    (value(set, "bust_girth") + bustEase) / 2.0, 1.0);
      }
      expectClose("back + front waist after darts", waistAfterDarts(back) + waistAfterDarts(front),
                  (value(set, "waist_girth") + ease(Block::Bodice, "waist_girth")) / 2.0, 1.0);
      // The centre back, from the back neck point to the waist, is the nape-to-waist length.
      expectClose("centre back length", back.edgeLength(edge(back, "centre back")), value(set, "back_neck_to_waist"), 1.0);
      EXPECT_TRUE(back.edge(edge(back, "centre back")).onFold);
      EXPECT_TRUE(front.edge(edge(front, "centre front")).onFold);
      writeSvg(p, std::string("drafting_bodice_") + name + ".svg");
    }
  }
}

TEST(Drafting, BodiceSeamsMatch) {
  for (const auto& [name, set] : measurementSets()) {
    std::printf("%s set:\n", name);
    const Pattern p = draftBlock(Block::Bodice, set);
    EXPECT_NEAR(seamEase(p, "side seam"), 0.0, 1.0);
    // Aldrich's block has no shoulder ease: the back shoulder is 1 cm longer than the front
    // by its shoulder dart, which is sewn out.
    const double shoulder = seamEase(p, "shoulder seam");
    EXPECT_NEAR(shoulder, 10.0, 1e-6);
    const Piece& back = piece(p, "back");
    const Dart& dart = back.darts.at(0);
    expectClose("back shoulder less its dart", back.edgeLength(edge(back, "shoulder")) - (dart.firstLeg - dart.secondLeg).norm(),
                value(set, "shoulder_length"), 1e-6);
    const Piece& front = piece(p, "front");
    expectClose("front shoulder", front.edgeLength(edge(front, "shoulder")), value(set, "shoulder_length"), 1e-6);
  }
}

TEST(Drafting, SleeveCapFitsTheArmholeAndTheArm) {
  for (const auto& [name, set] : measurementSets()) {
    for (const double capEase : {30.0, 0.0, 45.0}) {
      DraftingOptions options;
      options.sleeveCapEaseMm = capEase;
      const Pattern p = draftBlock(Block::Sleeve, set, options);
      ASSERT_EQ(p.pieces.size(), 3u);
      const Piece& back = piece(p, "back");
      const Piece& front = piece(p, "front");
      const Piece& sleeve = piece(p, "sleeve");
      std::printf("%s set, cap ease %.0f mm:\n", name, capEase);
      const double armhole = back.edgeLength(edge(back, "armhole")) + front.edgeLength(edge(front, "armhole"));
      const int frontCap = edge(sleeve, "sleeve cap, front");
      const int backCap = edge(sleeve, "sleeve cap, back");
      const double cap = sleeve.edgeLength(frontCap) + sleeve.edgeLength(backCap);
      expectClose("sleeve cap length vs armhole + cap ease", cap, armhole + capEase, 0.1);
      // The biceps line joins the cap's two ends, the underarm points.
      const V frontUnderarm = sleeve.edge(frontCap).start();
      const V backUnderarm = sleeve.edge(backCap).end();
      EXPECT_NEAR(frontUnderarm.y(), backUnderarm.y(), 1e-9);
      expectClose("biceps width vs upper arm girth + ease", (frontUnderarm - backUnderarm).norm(),
                  value(set, "upper_arm_girth") + ease(Block::Sleeve, "upper_arm_girth"), 1.0);
      const V crown = sleeve.edge(frontCap).end();
      const double wristLine = sleeve.edge(edge(sleeve, "hem")).start().y();
      expectClose("sleeve length, crown to wrist, vs arm length", crown.y() - wristLine, value(set, "arm_length"), 1.0);
      expectClose("wrist width vs wrist girth + ease", sleeve.edgeLength(edge(sleeve, "hem")),
                  value(set, "wrist_girth") + ease(Block::Sleeve, "wrist_girth"), 1.0);
      // The cap is sewn to both armholes, its ease shared between them; the underarm seam matches.
      const double easeFront = seamEase(p, "sleeve cap, front");
      const double easeBack = seamEase(p, "sleeve cap, back");
      expectClose("cap ease, front + back", easeFront + easeBack, capEase, 0.1);
      const double frontArmhole = front.edgeLength(edge(front, "armhole"));
      expectClose("cap ease on the front, in proportion to its armhole", easeFront, capEase * frontArmhole / armhole, 0.1);
      EXPECT_NEAR(seamEase(p, "underarm seam"), 0.0, 1e-6);
      std::printf("  cap height %.1f mm, crown %.1f mm towards the front of the centre line\n",
                  std::stod(p.metadata.at("derived.sleeve_cap_height")), std::stod(p.metadata.at("derived.sleeve_crown_shift")));
      EXPECT_EQ(sleeve.quantity, 2);
      EXPECT_TRUE(sleeve.mirrored);
      if (capEase == 30.0) writeSvg(p, std::string("drafting_sleeve_") + name + ".svg");
    }
  }
}

TEST(Drafting, SkirtWaistHipAndSideSeams) {
  for (const auto& [name, set] : measurementSets()) {
    const Pattern p = draftBlock(Block::Skirt, set);
    const Piece& back = piece(p, "back");
    const Piece& front = piece(p, "front");
    std::printf("%s set:\n", name);
    // The hip line lies waist-to-hip below the waist line at the centres (y = 0).
    const double hipLine = -(value(set, "waist_height") - value(set, "hip_height"));
    expectClose("back + front width at the hip line", widthAt(back, hipLine) + widthAt(front, hipLine),
                (value(set, "hip_girth") + ease(Block::Skirt, "hip_girth")) / 2.0, 1.0);
    expectClose("back + front width 50 mm below the hip line", widthAt(back, hipLine - 50.0) + widthAt(front, hipLine - 50.0),
                (value(set, "hip_girth") + ease(Block::Skirt, "hip_girth")) / 2.0, 1.0);
    expectClose("back + front waist after darts", waistAfterDarts(back) + waistAfterDarts(front),
                (value(set, "waist_girth") + ease(Block::Skirt, "waist_girth")) / 2.0, 1.0);
    expectClose("centre back length, waist to knee", back.edgeLength(edge(back, "centre back")),
                value(set, "waist_height") - value(set, "knee_height"), 1.0);
    const double side = seamEase(p, "side seam");
    EXPECT_NEAR(side, 0.0, 1.0);
    EXPECT_EQ(back.darts.size(), 2u);
    EXPECT_EQ(front.darts.size(), 1u);
    writeSvg(p, std::string("drafting_skirt_") + name + ".svg");
  }
}

TEST(Drafting, TrousersAgainstTheMeasurements) {
  for (const auto& [name, set] : measurementSets()) {
    const Pattern p = draftBlock(Block::Trousers, set);
    const Piece& back = piece(p, "back");
    const Piece& front = piece(p, "front");
    std::printf("%s set:\n", name);
    const double hipLine = -(value(set, "waist_height") - value(set, "hip_height"));
    expectClose("front + back width at the hip line", widthAt(front, hipLine) + widthAt(back, hipLine),
                (value(set, "hip_girth") + ease(Block::Trousers, "hip_girth")) / 2.0, 1.0);
    expectClose("front + back waist after darts", waistAfterDarts(front) + waistAfterDarts(back),
                (value(set, "waist_girth") + ease(Block::Trousers, "waist_girth")) / 2.0, 1.0);
    // Aldrich's crutch line: the body rise (waist to crotch) plus 1 cm below the waist line.
    const V fork = front.edge(edge(front, "inside leg")).start();
    const double hem = front.edge(edge(front, "hem")).start().y();
    const double sideWaist = front.edge(edge(front, "side seam")).end().y();
    expectClose("crotch depth, waist line to fork", sideWaist - fork.y(),
                value(set, "waist_height") - value(set, "crotch_height") + 10.0, 1.0);
    // The legs as long as the waist is above the floor; the inside leg 1 cm short of the body's.
    expectClose("side seam height, waist to hem, vs waist height", sideWaist - hem, value(set, "waist_height"), 1.0);
    expectClose("inside leg height, fork to hem, vs inside leg length - 10", fork.y() - hem, value(set, "inside_leg_length") - 10.0, 1.0);
    // Along the curved side seam, over the hip, the outside leg: the system does not set it,
    // so it is reported and held only to a few per cent.
    const double outside = front.edgeLength(edge(front, "side seam"));
    std::printf("  outside leg along the front side seam %.1f mm vs outside_leg_length %.1f (%+.1f %%)\n", outside,
                value(set, "outside_leg_length"), 100.0 * (outside / value(set, "outside_leg_length") - 1.0));
    EXPECT_NEAR(outside / value(set, "outside_leg_length"), 1.0, 0.05);
    if (const auto crotch = set.valueMm("total_crotch_length")) {
      const double drafted = front.edgeLength(edge(front, "crotch seam")) + back.edgeLength(edge(back, "crotch seam"));
      std::printf("  crotch seams, front + back %.1f mm vs total_crotch_length %.1f (%+.1f %%)\n", drafted, *crotch,
                  100.0 * (drafted / *crotch - 1.0));
    }
    EXPECT_NEAR(seamEase(p, "side seam"), 0.0, 1e-6);
    EXPECT_NEAR(seamEase(p, "inside leg seam"), 0.0, 1e-6);
    std::printf("  back hem corners moved by the truing: side %+.1f mm, inside leg %+.1f mm\n",
                std::stod(p.metadata.at("derived.back_side_seam_trued_by")), std::stod(p.metadata.at("derived.back_inside_leg_trued_by")));
    writeSvg(p, std::string("drafting_trousers_") + name + ".svg");
  }
}

TEST(Drafting, EveryBlockPassesThePatternCheckAndRoundTripsThroughJson) {
  for (const auto& [name, set] : measurementSets()) {
    for (const Block b : kBlocks) {
      const Pattern p = draftBlock(b, set);
      std::vector<std::string> warnings;
      ASSERT_NO_THROW(warnings = checkPattern(p)) << toString(b);
      std::printf("%s %s: %zu pieces, %zu seams, %zu warnings\n", name, std::string(toString(b)).c_str(), p.pieces.size(),
                  p.seams.size(), warnings.size());
      for (const std::string& w : warnings) std::printf("  warning: %s\n", w.c_str());
      for (const Piece& piece : p.pieces) {
        EXPECT_TRUE(piece.grainline.has_value()) << piece.id();
        EXPECT_NO_THROW((void)cuttingLine(piece)) << piece.id();
      }
      EXPECT_EQ(p.metadata.at("block"), toString(b));
      EXPECT_NE(p.metadata.at("drafting_system").find("Aldrich"), std::string::npos);
      for (const std::string& key : measurementsNeeded(b)) EXPECT_TRUE(p.metadata.contains("measurement." + key)) << key;
      const nlohmann::json json = patternJson(p);
      const Pattern back = patternFromJson(json);
      EXPECT_EQ(patternJson(back), json) << toString(b);
      ASSERT_EQ(back.pieces.size(), p.pieces.size());
      for (size_t i = 0; i < p.pieces.size(); ++i) {
        EXPECT_EQ(back.pieces[i].area(), p.pieces[i].area()) << p.pieces[i].id();
        EXPECT_EQ(back.pieces[i].perimeter(), p.pieces[i].perimeter()) << p.pieces[i].id();
      }
      EXPECT_EQ(back.metadata, p.metadata);
    }
  }
}

// The message of the InvalidInput that `draft` throws, printed; empty if it throws none.
template <class F>
std::string refusal(F draft) {
  try {
    draft();
  } catch (const InvalidInput& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  return {};
}

void expectMentions(const std::string& message, const std::vector<std::string>& words) {
  ASSERT_FALSE(message.empty()) << "nothing was refused";
  for (const std::string& w : words) EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' missing in: " << message;
}

TEST(Drafting, MissingMeasurementsAreNamedInOneMessage) {
  MeasurementSet set = typicalSet();
  for (const char* key : {"arm_length", "wrist_girth", "across_back_width"}) set.values.erase(key);
  set.notMeasured["wrist_girth"] = "the hands were not found";
  expectMentions(refusal([&] { (void)draftBlock(Block::Sleeve, set); }),
                 {"sleeve block", "arm_length", "wrist_girth", "across_back_width", "the hands were not found", "bodice"});
  for (const Block b : kBlocks) {
    std::vector<std::string> words = measurementsNeeded(b);
    words.emplace_back(std::string(toString(b)) + " block");
    expectMentions(refusal([&] { (void)draftBlock(b, MeasurementSet{}); }), words);
  }
}

TEST(Drafting, ImpossibleValuesAreRefused) {
  MeasurementSet set = typicalSet();
  set.values["waist_girth"].valueMm = 1100.0;  // larger than the hip
  expectMentions(refusal([&] { (void)draftBlock(Block::Skirt, set); }), {"skirt block", "waist", "larger than the hip"});
  expectMentions(refusal([&] { (void)draftBlock(Block::Trousers, set); }), {"trousers block", "waist", "hip"});
  expectMentions(refusal([&] { (void)draftBlock(Block::Bodice, set); }), {"bodice block", "waist", "bust"});
  set = typicalSet();
  set.values["hip_height"].valueMm = 1100.0;  // above the waist
  expectMentions(refusal([&] { (void)draftBlock(Block::Skirt, set); }), {"hip height", "waist height"});
  set = typicalSet();
  set.values["bust_girth"].valueMm = -940.0;
  expectMentions(refusal([&] { (void)draftBlock(Block::Bodice, set); }), {"bust_girth", "-940", "positive"});
  DraftingOptions options;
  options.easeMm["hip_girth"] = -20.0;
  options.easeMm["bust"] = 50.0;
  options.sleeveCapEaseMm = -1.0;
  expectMentions(refusal([&] { (void)draftBlock(Block::Skirt, typicalSet(), options); }),
                 {"hip_girth", "-20", "'bust'", "no block uses", "sleeveCapEaseMm"});
}

TEST(Drafting, TwoSizesGiveTwoDifferentValidPatterns) {
  const MeasurementSet small = typicalSet(0.92, 0.97);
  const MeasurementSet large = typicalSet(1.12, 1.04);
  for (const Block b : kBlocks) {
    const Pattern p1 = draftBlock(b, small);
    const Pattern p2 = draftBlock(b, large);
    EXPECT_NO_THROW((void)checkPattern(p1));
    EXPECT_NO_THROW((void)checkPattern(p2));
    EXPECT_NE(patternJson(p1), patternJson(p2)) << toString(b);
    double area1 = 0.0, area2 = 0.0;
    for (const Piece& piece : p1.pieces) area1 += piece.area();
    for (const Piece& piece : p2.pieces) area2 += piece.area();
    std::printf("%-8s small %.0f cm², large %.0f cm²\n", std::string(toString(b)).c_str(), area1 / 100.0, area2 / 100.0);
    EXPECT_GT(area2, area1) << toString(b);
  }
}

// Small to large, short to tall: every block drafts a valid pattern, or is refused with a
// message that says which block and why.
TEST(Drafting, ASpreadOfSizesDraftsValidPatterns) {
  int drafted = 0;
  for (const double girths : {0.80, 0.90, 1.00, 1.15, 1.30}) {
    for (const double lengths : {0.90, 1.00, 1.10}) {
      const MeasurementSet set = typicalSet(girths, lengths);
      for (const Block b : kBlocks) {
        try {
          const Pattern p = draftBlock(b, set);
          const std::vector<std::string> warnings = checkPattern(p);
          for (const std::string& w : warnings) std::printf("girths x%.2f lengths x%.2f %s: %s\n", girths, lengths, std::string(toString(b)).c_str(), w.c_str());
          for (const Piece& piece : p.pieces) EXPECT_NO_THROW((void)cuttingLine(piece));
          if ((girths == 0.80 && lengths == 1.10) || (girths == 1.30 && lengths == 0.90)) {
            writeSvg(p, "drafting_" + std::string(toString(b)) + (girths < 1.0 ? "_small.svg" : "_large.svg"));
          }
          ++drafted;
        } catch (const InvalidInput& e) {
          ADD_FAILURE() << "girths x" << girths << " lengths x" << lengths << ": " << e.what();
        }
      }
    }
  }
  std::printf("%d patterns drafted over 15 sizes\n", drafted);
}

TEST(Drafting, BiggerBustGivesWiderBodice) {
  double previous = 0.0;
  for (double bust = 800.0; bust <= 1300.0; bust += 50.0) {
    MeasurementSet set = typicalSet();
    set.values["bust_girth"].valueMm = bust;
    const Pattern p = draftBlock(Block::Bodice, set);
    const Piece& back = piece(p, "back");
    const double underarm = back.edge(edge(back, "side seam")).end().y();
    const double width = widthAt(back, underarm - 5.0) + widthAt(piece(p, "front"), underarm - 5.0);
    const double armhole = back.edgeLength(edge(back, "armhole")) + piece(p, "front").edgeLength(edge(piece(p, "front"), "armhole"));
    std::printf("bust %6.0f: half width %.1f mm (target %.1f), armhole %.1f mm\n", bust, width, (bust + 100.0) / 2.0, armhole);
    EXPECT_GT(width, previous) << bust;
    EXPECT_NEAR(width, (bust + 100.0) / 2.0, 1.0);
    EXPECT_NO_THROW((void)checkPattern(p));
    previous = width;
  }
}

}  // namespace
}  // namespace sartor::geom::pattern
