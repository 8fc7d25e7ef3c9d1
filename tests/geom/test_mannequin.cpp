// The parametric mannequin's geometry: a closed, outward, symmetric body of the requested
// stature that the measurement engine recognises, with girths near the survey's.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>

#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/mesh_validation.hpp"

using namespace sartor::geom;

namespace {

const char* name(Sex sex) { return sex == Sex::Female ? "female" : "male"; }

// Built once per sex: a body takes about a second.
const TriangleMesh& body(Sex sex) {
  static std::map<Sex, TriangleMesh> cache;
  auto it = cache.find(sex);
  if (it == cache.end()) {
    const auto start = std::chrono::steady_clock::now();
    TriangleMesh mesh = buildMannequin(defaultMannequin(sex));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s mannequin: %lld vertices, %lld faces, built in %.0f ms\n", name(sex), static_cast<long long>(mesh.nVertices()),
                static_cast<long long>(mesh.nFaces()), ms);
    // Kept for looking at: tests/geom/output/mannequin_{female,male}.ply in the build tree.
    std::filesystem::create_directories(SARTOR_TEST_OUTPUT_DIR);
    writeMesh(std::filesystem::path(SARTOR_TEST_OUTPUT_DIR) / (std::string("mannequin_") + name(sex) + ".ply"), mesh);
    it = cache.emplace(sex, std::move(mesh)).first;
  }
  return it->second;
}

// The centroid of the enclosed volume (mm), by the divergence theorem.
Eigen::Vector3d volumeCentroid(const TriangleMesh& m) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double volume = 0.0;
  for (Eigen::Index f = 0; f < m.nFaces(); ++f) {
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)), c = m.vertices.row(m.faces(f, 2));
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    sum += v * (a + b + c) / 4.0;
  }
  return sum / volume;
}

class MannequinBody : public ::testing::TestWithParam<Sex> {};

}  // namespace

TEST_P(MannequinBody, IsWatertightManifoldAndOutward) {
  const TriangleMesh& m = body(GetParam());
  const MeshReport report = validateMesh(m);
  EXPECT_TRUE(report.watertight());
  for (const auto& p : report.problems()) ADD_FAILURE() << p;
  EXPECT_GT(enclosedVolume(m), 0.0);
}

TEST_P(MannequinBody, StandsOnTheFloorWithItsStatureSymmetricFacingFront) {
  const TriangleMesh& m = body(GetParam());
  const double stature = defaultMannequin(GetParam()).stature;
  const Eigen::AlignedBox3d box = boundingBox(m);
  EXPECT_NEAR(box.min().y(), 0.0, 1e-6);
  EXPECT_NEAR(box.max().y(), stature, 1.0);
  EXPECT_NEAR(box.min().x(), -box.max().x(), 1.0);
  EXPECT_NEAR(volumeCentroid(m).x(), 0.0, 1.0);
  // Facing +z: the feet reach far forward of the heels.
  double front = -1e9, back = 1e9;
  for (Eigen::Index v = 0; v < m.nVertices(); ++v) {
    if (m.vertices(v, 1) < 20.0) front = std::max(front, m.vertices(v, 2)), back = std::min(back, m.vertices(v, 2));
  }
  EXPECT_GT(front, -back + 50.0);
}

TEST_P(MannequinBody, MeasuresNearTheSurveyTable) {
  const Sex sex = GetParam();
  const MannequinParameters p = defaultMannequin(sex);
  const BodyMeasurement result = measureBody(body(sex));
  for (const char* landmark : {"crotch", "armpit_left", "armpit_right", "waist_side_left", "hip_back"}) {
    EXPECT_TRUE(result.landmarks.find(landmark)) << landmark << ": "
                                                 << (result.landmarks.missing.count(landmark) ? result.landmarks.missing.at(landmark) : "");
  }
  // Our key, the survey column, whether asserted (within 5 %, and the levels and the
  // shoulder width within 10 mm: the sections are placed so that the engine finds them where
  // the table says) or only reported.
  const bool female = sex == Sex::Female;
  const std::vector<std::tuple<std::string, std::string, bool>> rows{
      {"stature", "stature", true},
      {"crotch_height", "crotchheight", true},
      {"hip_height", "buttockheight", true},
      {"waist_height", "waist_height_iso", true},
      {"cervicale_height", "cervicaleheight", true},
      {"shoulder_width", "biacromialbreadth", true},
      {"knee_height", "kneeheightmidpatella", true},
      {"bust_girth", "chestcircumference", female},
      {"chest_girth", "chestcircumference", !female},
      {"waist_girth", "waistcircumference", true},
      {"hip_girth", "buttockcircumference", true},
      {"thigh_girth", "thighcircumference", true},
      {"calf_girth", "calfcircumference", true},
      {"ankle_girth", "anklecircumference", true},
      {"neck_girth", "neckcircumference", false},
      {"neck_base_girth", "neckcircumferencebase", true},
      {"upper_arm_girth", "bicepscircumferenceflexed", false},  // the mannequin's arm is relaxed
      {"wrist_girth", "wristcircumference", false},
  };
  std::printf("%-7s %-16s %10s %10s %7s\n", name(sex), "key", "table", "measured", "diff%");
  for (const auto& [key, column, asserted] : rows) {
    if (!p.sourceMeasurements.count(column)) continue;
    const double table = p.sourceMeasurements.at(column);
    const auto measured = result.measurements.valueMm(key);
    if (!measured) {
      std::printf("%-7s %-16s %10.1f %10s  (%s)\n", name(sex), key.c_str(), table, "-",
                  result.measurements.notMeasured.count(key) ? result.measurements.notMeasured.at(key).c_str() : "");
      if (asserted) {
        ADD_FAILURE() << key << " not measured";
      }
      continue;
    }
    const double diff = 100.0 * (*measured - table) / table;
    std::printf("%-7s %-16s %10.1f %10.1f %+7.1f%s\n", name(sex), key.c_str(), table, *measured, diff, asserted ? "" : "  (reported)");
    if (asserted) {
      EXPECT_LT(std::abs(diff), 5.0) << key;
      if (key.ends_with("_height") || key == "shoulder_width") {
        EXPECT_LT(std::abs(*measured - table), 10.0) << key;
      }
    }
  }
}

// The knee is found, not assumed: the engine finds the kneecap's bump on the leg's front
// profile at the knee section's level (the construction is the truth), for both sexes and
// the corners of the fit's grid.
// The neck's base is a tilted loop: the side neck points lie below the line from the
// cervicale to the front neck point (14 mm on the GarmentCode woman, 6 mm by the engine's own
// comment on both GarmentCode bodies, 19 mm on MakeHuman's), so that the neck base's plane
// runs round the neck and not over the shoulders, and the shoulders fall from them to the
// shoulder points (18° on the GarmentCode bodies; the mannequin's fell 32° when its neck met
// the shoulders at one height all round).
TEST_P(MannequinBody, TheNeckBaseIsATiltedLoopAboveFallingShoulders) {
  const Sex sex = GetParam();
  const BodyMeasurement m = measureBody(body(sex));
  const Landmark* c7 = m.landmarks.find("cervicale");
  const Landmark* fnp = m.landmarks.find("front_neck_point");
  ASSERT_TRUE(c7 && fnp);
  for (const char* side : {"left", "right"}) {
    const Landmark* snp = m.landmarks.find(std::string("side_neck_point_") + side);
    const Landmark* acromion = m.landmarks.find(std::string("acromion_") + side);
    ASSERT_TRUE(snp && acromion) << side;
    // The line's height at the side neck point's depth.
    const double t = (snp->position.z() - c7->position.z()) / (fnp->position.z() - c7->position.z());
    const double line = c7->position.y() + t * (fnp->position.y() - c7->position.y());
    const double below = line - snp->position.y();
    const double fall = std::atan2(snp->position.y() - acromion->position.y(), std::abs(acromion->position.x() - snp->position.x())) * 180.0 / std::numbers::pi;
    std::printf("%-7s %-5s side neck point %.1f mm below the cervicale-front neck point line; shoulder falls %.1f°\n", name(sex), side, below, fall);
    EXPECT_GT(below, 5.0) << side;
    EXPECT_LT(below, 25.0) << side;
    EXPECT_GT(fall, 5.0) << side;
    EXPECT_LT(fall, 25.0) << side;
  }
  EXPECT_TRUE(m.measurements.valueMm("neck_base_girth").has_value()) << m.measurements.notMeasured.at("neck_base_girth");
}

TEST(MannequinKnee, TheKneecapIsFoundAtTheKneeSection) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const std::map<std::string, double> median = surveyTable(sex);
    for (const auto& [s, g] : {std::pair{1.0, 1.0}, std::pair{0.92, 0.90}, std::pair{1.08, 1.12}, std::pair{0.92, 1.12}, std::pair{1.08, 0.90}}) {
      std::map<std::string, double> request{{"stature", s * median.at("stature")}};
      for (const auto& [key, column] : {std::pair{"bust_girth", "chestcircumference"}, std::pair{"waist_girth", "waistcircumference"},
                                        std::pair{"hip_girth", "buttockcircumference"}}) {
        request[key] = g * median.at(column);
      }
      const MannequinParameters p = mannequinFromSurveyTable(sex, completedSurveyTable(sex, request));
      const auto knee = std::find_if(p.leg.sections.begin(), p.leg.sections.end(), [](const MannequinSection& x) { return x.name == "knee"; });
      ASSERT_NE(knee, p.leg.sections.end());
      const BodyMeasurement m = measureBody(buildMannequin(p));
      const Landmark* k = m.landmarks.find("knee_right");
      ASSERT_TRUE(k) << m.landmarks.missing.at("knee_right");
      const double height = m.measurements.valueMm("knee_height").value_or(NAN);
      std::printf("%-7s stature x%.2f girths x%.2f: knee section at %.1f, knee_height %.1f (%+.2f), confidence %.2f\n", name(sex), s, g,
                  knee->height, height, height - knee->height, k->confidence);
      EXPECT_NEAR(height, knee->height, 4.0) << name(sex) << " x" << s << " x" << g;
      EXPECT_GE(k->confidence, 0.8);
      EXPECT_TRUE(k->note.empty()) << k->note;
    }
  }
}

TEST_P(MannequinBody, ArmpitsNearTheSurveyAxillaHeight) {
  const MannequinParameters p = defaultMannequin(GetParam());
  const BodyMeasurement result = measureBody(body(GetParam()));
  const auto axilla = p.sourceMeasurements.find("axillaheight");
  for (const char* side : {"armpit_left", "armpit_right"}) {
    const Landmark* a = result.landmarks.find(side);
    ASSERT_TRUE(a) << side;
    std::printf("%s %s at y = %.1f (survey axilla height %s)\n", name(GetParam()), side, a->position.y(),
                axilla == p.sourceMeasurements.end() ? "-" : std::to_string(axilla->second).c_str());
    if (axilla != p.sourceMeasurements.end()) {
      EXPECT_NEAR(a->position.y(), axilla->second, 0.05 * axilla->second);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Mannequin, MannequinBody, ::testing::Values(Sex::Female, Sex::Male),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(MannequinVolume, A1650MillimetreWomanIsInTheHumanRange) {
  const TriangleMesh m = buildMannequin(scaledToStature(defaultMannequin(Sex::Female), 1650.0));
  const double litres = enclosedVolume(m) * 1e-6;
  std::printf("1650 mm woman: %.1f litres\n", litres);
  EXPECT_GT(litres, 50.0);
  EXPECT_LT(litres, 90.0);
}

TEST(MannequinSections, GirthOfAnEllipseAndItsSquareness) {
  MannequinSection s;
  s.halfWidth = 100.0, s.halfDepth = 100.0;
  EXPECT_NEAR(sectionGirth(s), 2.0 * 3.14159265 * 100.0, 0.1);
  s.squareness = 0.5;
  EXPECT_GT(sectionGirth(s), 2.0 * 3.14159265 * 100.0);
  EXPECT_LT(sectionGirth(s), 800.0);
}

TEST(MannequinDefaults, TheEnvironmentMovesTheResources) {
  ::setenv("SARTOR_RESOURCES", "/opt/sartor/resources", 1);
  EXPECT_EQ(defaultResourcesDir(), std::filesystem::path("/opt/sartor/resources"));
  ::unsetenv("SARTOR_RESOURCES");
  EXPECT_TRUE(std::filesystem::exists(defaultResourcesDir() / "mannequin" / "female.json"));
}

TEST(MannequinDefaults, AMissingResourceDirectoryIsAClearError) {
  try {
    (void)defaultMannequin(Sex::Female, "/nonexistent/resources");
    FAIL() << "expected a FileError";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/resources/mannequin/female.json"), std::string::npos) << e.what();
  }
}

// A man's chest is flat across its front: a bump beside the midline on one side (as a scan's
// noise can raise there) must not turn that side's search for its pectoral into a flat
// chest's, which puts the underbust halfway down to the waist. The other side, and the
// mirror image, are the truth: the bust points stay symmetric and the underbust level stays.
TEST(MannequinBustPoints, ABumpBesideTheMidlineOnOneSideLeavesTheBustPointsSymmetric) {
  const TriangleMesh& clean = body(Sex::Male);
  const BodyMeasurement before = measureBody(clean);
  const Landmark* left = before.landmarks.find("bust_point_left");
  const Landmark* right = before.landmarks.find("bust_point_right");
  const Landmark* under = before.landmarks.find("underbust_front");
  ASSERT_TRUE(left && right && under);
  // 8 mm forward, 20 mm out from the midline on the left, at the bust points' level (σ 12 mm
  // across and 25 mm in height): the left side's most forward run is then at the midline.
  TriangleMesh bumped = clean;
  const double y0 = 0.5 * (left->position.y() + right->position.y());
  for (Eigen::Index v = 0; v < bumped.nVertices(); ++v) {
    const double x = bumped.vertices(v, 0), y = bumped.vertices(v, 1), z = bumped.vertices(v, 2);
    if (z <= 0.0) continue;
    bumped.vertices(v, 2) += 8.0 * std::exp(-0.5 * (std::pow((x - 20.0) / 12.0, 2) + std::pow((y - y0) / 25.0, 2)));
  }
  const BodyMeasurement after = measureBody(bumped);
  const Landmark* l = after.landmarks.find("bust_point_left");
  const Landmark* r = after.landmarks.find("bust_point_right");
  const Landmark* u = after.landmarks.find("underbust_front");
  ASSERT_TRUE(l && r && u);
  std::printf("bust points: left %.1f %.1f (clean %.1f %.1f), right %.1f %.1f; underbust %.1f (clean %.1f)\n", l->position.x(), l->position.y(),
              left->position.x(), left->position.y(), r->position.x(), r->position.y(), u->position.y(), under->position.y());
  EXPECT_NEAR(l->position.x(), -r->position.x(), 5.0);
  EXPECT_NEAR(l->position.y(), r->position.y(), 10.0);
  EXPECT_NEAR(u->position.y(), under->position.y(), 5.0);
  EXPECT_NEAR(after.measurements.valueMm("underbust_girth").value_or(NAN), before.measurements.valueMm("underbust_girth").value_or(NAN), 5.0);
}
