// A pattern as JSON: an exact round trip, the published schema (checked by Python's
// jsonschema where installed), and clear refusals of malformed documents.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pattern_test_support.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/nurbs/conics.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"

namespace sartor::geom::pattern {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using V = Eigen::Vector2d;

// A bodice front with every kind of marking: a curved armhole (a cubic B-spline with
// awkward coordinates), a rational neckline, a fold, notches, a dart; and a back.
Pattern samplePattern() {
  Edge hem;
  hem.name = "hem";
  hem.allowanceMm = 40.0;
  hem.endCorner = CornerStyle::MirroredFirst;
  hem.segments.push_back(Segment::line({0, 0}, {250.1, 0}));
  Edge side;
  side.name = "side seam";
  side.allowanceMm = 15.0;
  side.segments.push_back(Segment::line({250.1, 0}, {240, 300}));
  Edge armhole;
  armhole.name = "armhole";
  armhole.allowanceMm = 0.1 + 0.2;  // not exactly 0.3: the round trip must keep the double
  armhole.endCorner = CornerStyle::Squared;
  const Eigen::MatrixXd cp = (Eigen::MatrixXd(4, 2) << 240, 300, 200.0 / 3.0 + 150, 320, 180, 400, 190, 480).finished();
  armhole.segments.push_back(Segment::curve(nurbs::Curve(3, {0, 0, 0, 0, 1, 1, 1, 1}, cp)));
  Edge shoulder;
  shoulder.name = "shoulder";
  shoulder.segments.push_back(Segment::line({190, 480}, {80, 520}));
  Edge neck;
  neck.name = "neckline";
  neck.allowanceMm = 6.0;
  const Eigen::MatrixXd np = (Eigen::MatrixXd(3, 2) << 80, 520, 80, 450, 0, 450).finished();
  const Eigen::VectorXd nw = (Eigen::VectorXd(3) << 1, std::sqrt(0.5), 1).finished();
  neck.segments.push_back(Segment::curve(nurbs::Curve(2, {0, 0, 0, 1, 1, 1}, np, nw)));
  Edge centre;
  centre.name = "centre front";
  centre.onFold = true;
  centre.allowanceMm = 0.0;
  centre.segments.push_back(Segment::line({0, 450}, {0, 200}));
  centre.segments.push_back(Segment::line({0, 200}, {0, 0}));
  Piece front("front", {hem, side, armhole, shoulder, neck, centre});
  front.name = "Bodice front";
  front.notches = {{1, 120.5, NotchKind::Slit}, {2, 60.0, NotchKind::DoubleSlit}, {3, 0.0, NotchKind::V}};
  front.grainline = Grainline{{60, 60}, {60, 400}};
  front.darts.push_back({{150, 0}, {180, 0}, {165, 180}});
  front.drillHoles.push_back({{165, 170}, 3.0});
  InternalLine pocket;
  pocket.name = "pocket";
  pocket.segments = {Segment::line({40, 100}, {120, 100}), Segment::line({120, 100}, {120, 160})};
  front.internalLines.push_back(pocket);
  front.labels.push_back({"FRONT cut 1 on fold", {70, 250}, 90.0});

  Piece back("back", straightOutline(std::vector<V>{{0, 0}, {250, 0}, {250, 480}, {0, 480}}, 12.0));
  back.quantity = 2;
  back.mirrored = true;
  back.grainline = Grainline{{125, 40}, {125, 440}};

  Pattern pattern;
  pattern.name = "bodice block";
  pattern.metadata = {{"measurements", "customer 12 / measurement set 3"}, {"size", "38"}};
  pattern.pieces = {front, back};
  pattern.seams.push_back({"side seam", {"front", 1, false}, {"back", 3, true}});
  pattern.seams.push_back({"shoulder", {"front", 3, false}, {"back", 2, true}});
  return pattern;
}

fs::path outputDir() {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "pattern";
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

TEST(PatternJson, RoundTripIsExact) {
  const Pattern pattern = samplePattern();
  const json written = patternJson(pattern);
  const Pattern read = patternFromJson(json::parse(written.dump()));
  EXPECT_EQ(patternJson(read), written);
  EXPECT_EQ(patternJson(read).dump(), written.dump());
  // The doubles themselves, not their printing.
  const Piece& front = read.pieces[0];
  EXPECT_EQ(front.edge(2).allowanceMm, 0.1 + 0.2);
  EXPECT_EQ(front.edge(2).segments[0].nurbs()->controlPoints()(1, 0), 200.0 / 3.0 + 150);
  EXPECT_EQ(front.edge(4).segments[0].nurbs()->weights()(1), std::sqrt(0.5));
  EXPECT_EQ(front.edge(0).endCorner, CornerStyle::MirroredFirst);
  EXPECT_EQ(front.edge(2).endCorner, CornerStyle::Squared);
  EXPECT_TRUE(front.edge(5).onFold);
  EXPECT_EQ(front.edge(5).segments.size(), 2u);
  EXPECT_EQ(front.notches[1].kind, NotchKind::DoubleSlit);
  EXPECT_EQ(front.notches[0].positionMm, 120.5);
  EXPECT_EQ(front.labels[0].text, "FRONT cut 1 on fold");
  EXPECT_EQ(front.darts[0].apex, V(165, 180));
  EXPECT_EQ(read.pieces[1].quantity, 2);
  EXPECT_TRUE(read.pieces[1].mirrored);
  EXPECT_EQ(read.metadata.at("size"), "38");
  EXPECT_EQ(read.seams[0].second.reversed, true);
  // The same geometry: equal areas, lengths and cutting lines.
  EXPECT_EQ(front.area(), pattern.pieces[0].area());
  EXPECT_EQ(front.perimeter(), pattern.pieces[0].perimeter());
  EXPECT_EQ(cuttingLine(front), cuttingLine(pattern.pieces[0]));
  std::printf("front: area %.1f mm², perimeter %.1f mm, %zu-point cutting line\n", front.area(), front.perimeter(),
              cuttingLine(front).size());
}

// The document as written follows resources/pattern.schema.json, and the schema refuses a
// document that is not a pattern.
TEST(PatternJson, WrittenJsonFollowsThePublishedSchema) {
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) {
    GTEST_SKIP() << "python3 with jsonschema is not installed: the schema is not checked";
  }
  const fs::path schema = defaultResourcesDir() / "pattern.schema.json";
  ASSERT_TRUE(fs::exists(schema)) << schema;
  const std::string validate =
      "python3 -c 'import json,sys,jsonschema; s=json.load(open(sys.argv[2])); "
      "jsonschema.Draft202012Validator.check_schema(s); "
      "jsonschema.Draft202012Validator(s).validate(json.load(open(sys.argv[1])))' ";
  const json written = patternJson(samplePattern());
  const fs::path good = outputDir() / "pattern.json";
  writeText(good, written.dump(2));
  const std::string check = validate + good.string() + " " + schema.string();
  EXPECT_EQ(std::system(check.c_str()), 0) << check;

  const auto refused = [&](const json& bad, const char* name) {
    const fs::path file = outputDir() / name;
    writeText(file, bad.dump(2));
    const std::string command = validate + file.string() + " " + schema.string() + " 2>/dev/null";
    EXPECT_NE(std::system(command.c_str()), 0) << name << " was accepted by the schema";
  };
  json noAllowance = written;
  noAllowance["pieces"][0]["edges"][1].erase("allowance_mm");
  refused(noAllowance, "no_allowance.json");
  json roundCorner = written;
  roundCorner["pieces"][0]["edges"][0]["corner"] = "round";
  refused(roundCorner, "round_corner.json");
  json negative = written;
  negative["pieces"][1]["edges"][0]["allowance_mm"] = -1.0;
  refused(negative, "negative_allowance.json");
  json threeD = written;
  threeD["pieces"][0]["edges"][0]["segments"][0]["start"] = {0, 0, 0};
  refused(threeD, "three_coordinates.json");
}

std::string refusal(const json& document) {
  try {
    (void)patternFromJson(document);
  } catch (const InvalidInput& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  return {};
}

void expectMentions(const std::string& message, std::initializer_list<const char*> words) {
  ASSERT_FALSE(message.empty()) << "the document was accepted";
  for (const char* w : words) EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' missing in: " << message;
}

TEST(PatternJson, MalformedDocumentsAreRefusedNamingThePlace) {
  const json good = patternJson(samplePattern());
  json missing = good;
  missing["pieces"][0]["edges"][1].erase("allowance_mm");
  expectMentions(refusal(missing), {"pieces[0] ('front').edges[1]", "no 'allowance_mm'"});

  json wrongType = good;
  wrongType["pieces"][1]["quantity"] = "two";
  expectMentions(refusal(wrongType), {"pieces[1]", "'quantity' is not a whole number"});

  json notPoint = good;
  notPoint["pieces"][0]["edges"][0]["segments"][0]["end"] = {250.1};
  expectMentions(refusal(notPoint), {"pieces[0] ('front').edges[0].segments[0]", "'end' is not two numbers"});

  json open = good;
  open["pieces"][1]["edges"][2]["segments"][0]["end"] = {0.0, 481.0};
  expectMentions(refusal(open), {"pieces[1] ('back')", "piece 'back'", "open", "edge 2", "1.000 mm"});

  json badCurve = good;
  badCurve["pieces"][0]["edges"][2]["segments"][0]["knots"] = {0, 0, 0, 1, 1, 1};
  expectMentions(refusal(badCurve), {"pieces[0] ('front').edges[2].segments[0]"});

  json corner = good;
  corner["pieces"][0]["edges"][3]["corner"] = "round";
  expectMentions(refusal(corner), {"edges[3]", "'corner' is 'round'", "mitred"});

  json seam = good;
  seam["seams"][1]["second"]["edge"] = 9;
  expectMentions(refusal(seam), {"seam 'shoulder'", "edge 9", "piece 'back'"});

  json format = good;
  format["format"] = "something else";
  expectMentions(refusal(format), {"format 'something else'", "sartor-pattern"});
  json version = good;
  version["schema_version"] = "2.0";
  expectMentions(refusal(version), {"schema version '2.0'", "1.x"});
  expectMentions(refusal(json::array()), {"the document is not an object"});
}

}  // namespace
}  // namespace sartor::geom::pattern
