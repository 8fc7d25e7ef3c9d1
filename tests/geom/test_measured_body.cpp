// A body kept measured takes its measurements again from landmarks moved by hand: unmoved it
// gives measureBody's values exactly; moved, each measurement is checked against a truth that
// does not go through the kept sweep (the rise of a level, a full section of the mesh at the
// new level, a straight breadth, the length a tape gains along a limb).
#include <gtest/gtest.h>

#include <cstdio>

#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/girth.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/section.hpp"

namespace sartor::geom {
namespace {

class MeasuredMannequin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new TriangleMesh(buildMannequin(defaultMannequin(Sex::Female)));
    body_ = new MeasuredBody(*mesh_);
  }
  static void TearDownTestSuite() {
    delete body_;
    delete mesh_;
  }

  static const LandmarkSet& found() { return body_->found().landmarks; }
  static double value(const BodyMeasurement& m, const char* key) { return m.measurements.values.at(key).valueMm; }
  static double found(const char* key) { return value(body_->found(), key); }
  // The found landmarks with `name` moved by `by`.
  static LandmarkSet moved(std::initializer_list<std::pair<const char*, Eigen::Vector3d>> moves) {
    LandmarkSet l = found();
    for (const auto& [name, by] : moves) l.found.at(name).position += by;
    return l;
  }
  // The trunk's girth at height y from a full section of the mesh (not the kept sweep): the
  // convex envelope of its largest loop, as a tape lies.
  static double trunkGirthAt(double y) {
    const Section s = sectionMesh(*mesh_, Plane::horizontal(y));
    const auto loop = largestLoop(s);
    EXPECT_TRUE(loop.has_value());
    return loop ? measureGirth(s.contours[*loop], s.plane).convexLength : 0.0;
  }

  static TriangleMesh* mesh_;
  static MeasuredBody* body_;
};
TriangleMesh* MeasuredMannequin::mesh_ = nullptr;
MeasuredBody* MeasuredMannequin::body_ = nullptr;

TEST_F(MeasuredMannequin, UnmovedItIsWhatMeasureBodyGives) {
  const BodyMeasurement fresh = measureBody(*mesh_);
  const BodyMeasurement again = body_->remeasured(found());
  ASSERT_EQ(again.measurements.values.size(), fresh.measurements.values.size());
  for (const auto& [key, m] : fresh.measurements.values) {
    ASSERT_TRUE(again.measurements.values.count(key)) << key;
    EXPECT_DOUBLE_EQ(again.measurements.values.at(key).valueMm, m.valueMm) << key;
    EXPECT_DOUBLE_EQ(body_->found().measurements.values.at(key).valueMm, m.valueMm) << key;
  }
  EXPECT_EQ(again.measurements.notMeasured, fresh.measurements.notMeasured);
  EXPECT_EQ(again.landmarks.found.size(), fresh.landmarks.found.size());
  EXPECT_TRUE(body_->isOf(*mesh_));
  const TriangleMesh copy = *mesh_;
  EXPECT_FALSE(body_->isOf(copy));
}

TEST_F(MeasuredMannequin, TheWaistRaisedIsTakenAtItsNewLevel) {
  const Eigen::Vector3d up(0, 30, 0);
  const BodyMeasurement m = body_->remeasured(moved({{"waist_side_left", up}, {"waist_side_right", up}}));
  const double y = found().find("waist_side_left")->position.y() + 30.0;
  const double truth = trunkGirthAt(y);
  std::printf("waist raised 30 mm: height %+.6f mm; girth %.2f mm, a full section there %.2f mm (%+.4f)\n", value(m, "waist_height") - found("waist_height"),
              value(m, "waist_girth"), truth, value(m, "waist_girth") - truth);
  EXPECT_NEAR(value(m, "waist_height") - found("waist_height"), 30.0, 1e-9);
  EXPECT_NEAR(value(m, "waist_girth"), truth, 0.01);
  // The tapes that start at the waist: down the side to the floor 30 mm further (over a side
  // that is nearly upright there), and through the crotch twice that, front and back.
  const double outside = value(m, "outside_leg_length") - found("outside_leg_length");
  const double crotch = value(m, "total_crotch_length") - found("total_crotch_length");
  const double back = value(m, "back_neck_to_waist") - found("back_neck_to_waist");
  std::printf("outside leg %+.2f mm (30 to 33), total crotch %+.2f mm (60 to 66), back neck to waist %+.2f mm (-33 to -30)\n", outside, crotch, back);
  EXPECT_GE(outside, 30.0 - 0.5);
  EXPECT_LE(outside, 33.0);
  EXPECT_GE(crotch, 60.0 - 1.0);
  EXPECT_LE(crotch, 66.0);
  EXPECT_GE(back, -33.0);
  EXPECT_LE(back, -30.0 + 0.5);
  // What no waist landmark enters stays.
  EXPECT_DOUBLE_EQ(value(m, "hip_girth"), found("hip_girth"));
  EXPECT_DOUBLE_EQ(value(m, "neck_base_girth"), found("neck_base_girth"));
}

TEST_F(MeasuredMannequin, AnAcromionMovedOutIsTheBreadthBetweenThemAsMoved) {
  const BodyMeasurement m = body_->remeasured(moved({{"acromion_left", {12, 0, 0}}}));
  const double truth = std::abs(found().find("acromion_left")->position.x() + 12.0 - found().find("acromion_right")->position.x());
  std::printf("left acromion 12 mm out: shoulder width %.3f mm, the breadth %.3f mm\n", value(m, "shoulder_width"), truth);
  EXPECT_NEAR(value(m, "shoulder_width"), truth, 1e-9);
}

TEST_F(MeasuredMannequin, TheWristMovedDownTheArmLengthensTheArmByAsMuch) {
  const Eigen::Vector3d e = found().find("elbow_right")->position, w = found().find("wrist_right")->position;
  const Eigen::Vector3d along = 20.0 * (w - e).normalized();
  const BodyMeasurement m = body_->remeasured(moved({{"wrist_right", along}}));
  const double change = value(m, "arm_length") - found("arm_length");
  std::printf("wrist 20 mm further down the forearm: arm length %+.2f mm\n", change);
  EXPECT_NEAR(change, 20.0, 2.0);
  EXPECT_NE(value(m, "wrist_girth"), found("wrist_girth"));  // taken at the new wrist
}

TEST_F(MeasuredMannequin, ObliqueGirthsFollowTheirLandmarks) {
  // The front neck point 8 mm lower: the neck base's plane tips down at the front and its
  // loop, over the front of the neck's base, grows.
  const BodyMeasurement neck = body_->remeasured(moved({{"front_neck_point", {0, -8, 0}}}));
  // The armpit 10 mm lower: the armhole's loop, closed under the arm by it, reaches lower.
  const BodyMeasurement arm = body_->remeasured(moved({{"armpit_right", {0, -10, 0}}}));
  const double neckChange = value(neck, "neck_base_girth") - found("neck_base_girth");
  const double armChange = value(arm, "armscye_girth") - found("armscye_girth");
  // Under the arm the tape spans from the front armpit fold to the back one: the point under
  // the arm 10 mm lower lengthens it as two sides of a triangle over that span, 2·√((w/2)² + 10²) − w.
  const double w = std::abs(found().find("armpit_fold_front_right")->position.z() - found().find("armpit_fold_back_right")->position.z());
  const double underTheArm = 2.0 * std::hypot(0.5 * w, 10.0) - w;
  std::printf("front neck point 8 mm down: neck base girth %+.2f mm; armpit 10 mm down: armscye girth %+.2f mm, the tape under the arm over the folds' span (%.1f mm) %+.2f mm\n",
              neckChange, armChange, w, underTheArm);
  EXPECT_GT(neckChange, 1.0);
  EXPECT_LT(neckChange, 16.0);
  EXPECT_NEAR(armChange, underTheArm, 1.0);
}

TEST_F(MeasuredMannequin, ALandmarkThatMeasuringPlacesIsReplacedUnlessMovedItself) {
  // The underbust level, placed below the bust points while measuring: moved by hand, the
  // underbust girth is the trunk's girth at its new level.
  const BodyMeasurement m = body_->remeasured(moved({{"underbust_front", {0, -20, 0}}}));
  const double y = found().find("underbust_front")->position.y() - 20.0;
  const double truth = trunkGirthAt(y);
  std::printf("underbust level 20 mm lower: girth %.2f mm, a full section there %.2f mm\n", value(m, "underbust_girth"), truth);
  EXPECT_NEAR(value(m, "underbust_girth"), truth, 0.01);
  EXPECT_NEAR(m.landmarks.find("underbust_front")->position.y(), y, 1e-9);
  // The bust points 15 mm lower: the underbust level is found again below them.
  const BodyMeasurement lower = body_->remeasured(moved({{"bust_point_left", {0, -15, 0}}, {"bust_point_right", {0, -15, 0}}}));
  const double before = found().find("underbust_front")->position.y(), after = lower.landmarks.find("underbust_front")->position.y();
  std::printf("bust points 15 mm lower: the underbust level %+.2f mm\n", after - before);
  EXPECT_LT(after, before - 5.0);
  EXPECT_NEAR(value(lower, "bust_girth"), trunkGirthAt(found().find("bust_point_left")->position.y() - 15.0), 0.01);
}

// A stage that read no moved landmark is given again without running: for every landmark
// moved in turn, the same as every stage run again, to the last digit.
TEST_F(MeasuredMannequin, StagesGivenAgainAreWhatRunningThemGives) {
  int compared = 0;
  for (const auto& [name, l] : found().found) {
    const BodyMeasurement fast = body_->remeasured(moved({{name.c_str(), {3.0, -4.0, 2.0}}}));
    const BodyMeasurement full = body_->remeasured(moved({{name.c_str(), {3.0, -4.0, 2.0}}}), true);
    ASSERT_EQ(fast.measurements.values.size(), full.measurements.values.size()) << name;
    for (const auto& [key, m] : full.measurements.values) {
      ASSERT_TRUE(fast.measurements.values.count(key)) << name << ": " << key;
      EXPECT_EQ(fast.measurements.values.at(key).valueMm, m.valueMm) << name << " moved: " << key;
    }
    EXPECT_EQ(fast.measurements.notMeasured, full.measurements.notMeasured) << name;
    ASSERT_EQ(fast.landmarks.found.size(), full.landmarks.found.size()) << name;
    for (const auto& [n, p] : full.landmarks.found) EXPECT_EQ(fast.landmarks.found.at(n).position, p.position) << name << " moved: " << n;
    ++compared;
  }
  std::printf("%d landmarks moved in turn: every measurement as every stage run again gives it\n", compared);
  EXPECT_GT(compared, 20);  // every landmark the mannequin has
}

TEST_F(MeasuredMannequin, AVertexMovedDownIsTheStatureLess) {
  const BodyMeasurement m = body_->remeasured(moved({{"vertex", {0, -4, 0}}}));
  EXPECT_NEAR(value(m, "stature") - found("stature"), -4.0, 1e-9);
}

}  // namespace
}  // namespace sartor::geom
