// Extrinsics from synthetic board views: depth-to-colour (stereo), a rig of sensors, and a
// turntable's axis, each against the truth the views were rendered from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "board_views.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board_render.hpp"
#include "sartor/scan/calibration_rig.hpp"
#include "sartor/scan/calibration_stereo.hpp"
#include "sartor/scan/calibration_turntable.hpp"
#include "sartor/scan/session_recording.hpp"
#include "sartor/scan/turntable.hpp"
#include "turntable_board_views.hpp"

using namespace sartor::scan;
using sartor::testing::boardPose;
using sartor::testing::radians;

namespace {

const CalibrationBoard kChessboard{BoardKind::Chessboard, 9, 6, 25.0};

double degrees(double r) { return r * 180.0 / std::numbers::pi; }

double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return degrees(Eigen::AngleAxisd(a.transpose() * b).angle()); }

/// An infrared camera and a colour camera of a depth sensor, as a Kinect-like device has them.
CameraIntrinsics infraredCamera() { return {640, 480, 575.0, 575.0, 319.5, 239.5, {-0.06, 0.01, 0.0, 0.0, 0.0}}; }
CameraIntrinsics colourCamera() { return {640, 480, 525.0, 526.0, 322.0, 244.0, {0.08, -0.15, 0.001, 0.0005, 0.0}}; }

/// Depth (infrared) frame → colour frame: 25 mm along X, turned by under a degree.
Eigen::Isometry3d trueDepthToColour() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(radians(0.6), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(radians(-0.3), Eigen::Vector3d::UnitX())).toRotationMatrix();
  t.translation() = Eigen::Vector3d(-25.0, 0.4, 1.1);
  return t;
}

}  // namespace

TEST(CalibrationExtrinsics, DepthToColourFromSyntheticInfraredAndColourPairs) {
  const BoardRenderer infrared(infraredCamera()), colour(colourCamera());
  std::vector<BoardImage> irImages, colourImages;
  const auto poses = sartor::testing::calibrationPoses(kChessboard, 1.35);
  for (size_t i = 0; i < poses.size(); i += 2) {
    irImages.push_back(infrared.render(kChessboard, poses[i], "ir" + std::to_string(i) + ".png"));
    colourImages.push_back(colour.render(kChessboard, trueDepthToColour() * poses[i], "colour" + std::to_string(i) + ".png"));
  }
  // A pair where the colour camera saw nothing.
  irImages.push_back(irImages.front());
  irImages.back().name = "ir_blocked.png";
  colourImages.push_back({"colour_blocked.png", 640, 480, std::vector<uint8_t>(640 * 480, 40)});

  const StereoCalibration s = calibrateDepthToColour(kChessboard, irImages, colourImages, infraredCamera(), colourCamera());
  ASSERT_EQ(s.rejected.size(), 1u);
  EXPECT_EQ(s.rejected[0].imageName, "ir_blocked.png");
  EXPECT_NE(s.rejected[0].reason.find("colour image colour_blocked.png"), std::string::npos) << s.rejected[0].reason;
  const double rotation = rotationErrorDeg(s.firstToSecond.linear(), trueDepthToColour().linear());
  const Eigen::Vector3d translation = s.firstToSecond.translation() - trueDepthToColour().translation();
  std::printf("[depth to colour] %d pairs, rms %.4f px; rotation off by %.4f deg, translation off by (%+.3f %+.3f %+.3f) mm = %.3f mm\n", s.nPairs, s.rms,
              rotation, translation.x(), translation.y(), translation.z(), translation.norm());
  EXPECT_GE(s.nPairs, 10);
  EXPECT_LT(rotation, 0.1);
  EXPECT_LT(translation.norm(), 1.0);
  EXPECT_LT(s.rms, 0.1);

  // Jointly with both cameras' intrinsics, starting from the known ones.
  std::vector<BoardObservation> a, b;
  for (size_t i = 0; i + 1 < irImages.size(); ++i) a.push_back(*detectBoard(kChessboard, irImages[i])), b.push_back(*detectBoard(kChessboard, colourImages[i]));
  const StereoCalibration joint = calibrateStereo(kChessboard, a, b, infraredCamera(), colourCamera(), {.refineIntrinsics = true});
  const double jointRotation = rotationErrorDeg(joint.firstToSecond.linear(), trueDepthToColour().linear());
  const double jointTranslation = (joint.firstToSecond.translation() - trueDepthToColour().translation()).norm();
  std::printf("[depth to colour, intrinsics refined] rms %.4f px; rotation off by %.4f deg, translation by %.3f mm; colour fx %.3f (true %.3f)\n", joint.rms,
              jointRotation, jointTranslation, joint.second.fx, colourCamera().fx);
  EXPECT_LT(jointRotation, 0.1);
  EXPECT_LT(jointTranslation, 1.0);

  EXPECT_THROW((void)calibrateStereo(kChessboard, a, std::span(b).first(2), infraredCamera(), colourCamera()), sartor::InvalidInput);
}

TEST(CalibrationExtrinsics, RigOfThreeSensorsFromABoardSeenByAll) {
  // Three sensors 1 m from the board's placements: the first in the middle, the others 0.4 m to
  // its sides turned 20° towards the middle.
  const CameraIntrinsics camera = sartor::testing::trueCamera();
  std::vector<Eigen::Isometry3d> sensorToFirst(3, Eigen::Isometry3d::Identity());
  for (int side : {1, 2}) {
    const double sign = side == 1 ? 1.0 : -1.0;
    sensorToFirst[static_cast<size_t>(side)].linear() = Eigen::AngleAxisd(radians(-20.0 * sign), Eigen::Vector3d::UnitY()).toRotationMatrix();
    sensorToFirst[static_cast<size_t>(side)].translation() = Eigen::Vector3d(400.0 * sign, 10.0 * sign, 30.0);
  }
  const BoardRenderer renderer(camera);
  std::vector<std::vector<BoardObservation>> observations(3);
  const std::vector<Eigen::Isometry3d> placements{boardPose(kChessboard, 0, 0, 0, {0, 0, 700}), boardPose(kChessboard, 15, 0, 5, {30, -20, 650}),
                                                  boardPose(kChessboard, -10, 8, -5, {-30, 20, 720})};
  for (size_t p = 0; p < placements.size(); ++p) {
    for (size_t s = 0; s < 3; ++s) {
      // Board → sensor s = (sensor s → first)⁻¹ · (board → first).
      const BoardImage image = renderer.render(kChessboard, sensorToFirst[s].inverse() * placements[p], "s" + std::to_string(s) + "p" + std::to_string(p));
      const std::optional<BoardObservation> o = detectBoard(kChessboard, image);
      ASSERT_TRUE(o) << image.name;
      observations[s].push_back(*o);
    }
  }
  const std::vector<CameraIntrinsics> cameras(3, camera);
  const RigCalibration rig = calibrateRig(kChessboard, observations, cameras);
  ASSERT_EQ(rig.sensorToFirst.size(), 3u);
  EXPECT_TRUE(rig.sensorToFirst[0].isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  for (size_t s = 1; s < 3; ++s) {
    const double rotation = rotationErrorDeg(rig.sensorToFirst[s].linear(), sensorToFirst[s].linear());
    const double translation = (rig.sensorToFirst[s].translation() - sensorToFirst[s].translation()).norm();
    std::printf("[rig] sensor %zu: rotation off by %.4f deg, translation by %.3f mm (spread over placements %.4f deg, %.3f mm)\n", s, rotation, translation,
                rig.rotationSpreadDeg[s], rig.translationSpreadMm[s]);
    EXPECT_LT(rotation, 0.2);
    EXPECT_LT(translation, 3.0);
  }
  EXPECT_THROW((void)calibrateRig(kChessboard, observations, std::span(cameras).first(2)), sartor::InvalidInput);
}

TEST(CalibrationExtrinsics, TurntableAxisFromABoardSeenAtSeveralAngles) {
  // The axis: nearly vertical (the camera's −Y, tipped 4° towards it), 200 mm behind the board.
  const CameraIntrinsics camera = sartor::testing::trueCamera();
  const Eigen::Vector3d direction = Eigen::AngleAxisd(radians(4.0), Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0.0, -1.0, 0.0);
  const Eigen::Vector3d point(25.0, 0.0, 850.0);
  const Eigen::Isometry3d atZero = boardPose(kChessboard, 0, 0, 0, {0, 0, 650});
  const BoardRenderer renderer(camera);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> angles;
  for (double angle = -40.0; angle <= 40.0; angle += 10.0) {
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(radians(angle), direction).toRotationMatrix();
    turn.translation() = point - turn.linear() * point;
    const BoardImage image = renderer.render(kChessboard, turn * atZero, "angle" + std::to_string(static_cast<int>(angle)));
    const std::optional<BoardObservation> o = detectBoard(kChessboard, image);
    ASSERT_TRUE(o) << image.name;
    poses.push_back(estimateBoardPose(kChessboard, *o, camera));
    angles.push_back(angle);
  }
  const std::vector<Eigen::Vector3d> corners = boardCorners(kChessboard);
  const TurntableAxis axis = fitTurntableAxis(poses, corners);
  const double directionError = degrees(std::acos(std::min(1.0, axis.direction.dot(direction))));
  // The fitted point's distance from the true axis line.
  const Eigen::Vector3d offset = axis.point - point;
  const double pointError = (offset - offset.dot(direction) * direction).norm();
  double worstAngle = 0.0;
  for (size_t k = 0; k < angles.size(); ++k) worstAngle = std::max(worstAngle, std::abs(axis.anglesDeg[k] - (angles[k] - angles[0])));
  std::printf("[turntable] %zu views: direction off by %.4f deg, point %.3f mm from the true axis, angles off by %.4f deg at worst, rms %.3f mm\n",
              poses.size(), directionError, pointError, worstAngle, axis.rmsMm);
  EXPECT_LT(directionError, 0.2);
  EXPECT_LT(pointError, 2.0);
  EXPECT_LT(worstAngle, 0.25);  // each angle is from the first view, whose own pose error it carries
  EXPECT_LT(axis.rmsMm, 1.0);
  EXPECT_THROW((void)fitTurntableAxis(std::span(poses).first(1)), sartor::InvalidInput);
  const std::vector<Eigen::Isometry3d> still(3, atZero);
  EXPECT_THROW((void)fitTurntableAxis(still), sartor::InvalidInput);
}

TEST(CalibrationExtrinsics, TurntableCalibratedFromRenderedImagesOfTheSyntheticScenesTurntable) {
  const sartor::testing::TurntableBoardViews truth = sartor::testing::renderTurntableBoard({-40, -30, -20, -10, 0, 10, 20, 30, 40});
  std::vector<BoardImage> images = truth.images;
  images.insert(images.begin() + 3, BoardImage{"floor.png", 640, 480, std::vector<uint8_t>(640 * 480, 90)});
  images.push_back(BoardImage{"small.png", 320, 240, std::vector<uint8_t>(320 * 240, 90)});
  const TurntableCalibration c = calibrateTurntable(truth.board, images, truth.camera);
  ASSERT_EQ(c.rejected.size(), 2u);
  EXPECT_EQ(c.rejected[0].imageName, "floor.png");
  EXPECT_EQ(c.rejected[0].reason, "no chessboard:9x6 found");
  EXPECT_NE(c.rejected[1].reason.find("320x240"), std::string::npos) << c.rejected[1].reason;
  ASSERT_EQ(c.viewNames.size(), 9u);
  EXPECT_EQ(c.viewNames[0], "angle-40.png");
  const double directionError = sartor::testing::angleBetweenDeg(c.axis.direction, truth.direction);
  const double pointError = sartor::testing::distanceFromLine(c.axis.point, truth.point, truth.direction);
  double worstAngle = 0.0;
  for (size_t k = 0; k < truth.anglesDeg.size(); ++k) worstAngle = std::max(worstAngle, std::abs(c.axis.anglesDeg[k] - (truth.anglesDeg[k] + 40.0)));
  std::printf("[turntable calibration, 1.25 m] direction off by %.4f deg, point %.3f mm from the true axis, angles off by %.4f deg at worst, rms %.3f mm\n",
              directionError, pointError, worstAngle, c.axis.rmsMm);
  EXPECT_LT(directionError, 0.5);
  EXPECT_LT(pointError, 3.0);
  EXPECT_LT(worstAngle, 0.3);
  ASSERT_EQ(c.axis.viewRmsMm.size(), 9u);
  EXPECT_EQ(c.axis.viewRmsMm[0], 0.0);
  EXPECT_LT(c.axis.rmsMm, 2.0);
}

TEST(CalibrationExtrinsics, PosesOnACalibratedTurntableAreTheSyntheticTurntablesOwn) {
  // With the true axis the poses are those the synthetic turntable renders its views from, in
  // the turntable's frame: the world's, its origin raised to the axis point's height.
  const SyntheticScene scene;  // 1.5 m from the axis, 1 m up
  const Eigen::Isometry3d sensor = scene.sensorPose();
  const Eigen::Isometry3d worldToCamera = sensor.inverse(Eigen::Isometry);
  TurntableAxis axis;
  axis.direction = worldToCamera.linear() * Eigen::Vector3d::UnitY();
  axis.point = worldToCamera * Eigen::Vector3d(0.0, 1000.0, 0.0);
  const Turntable turntable{Eigen::Vector3d::Zero(), 6};
  const Eigen::Isometry3d raised(Eigen::Translation3d(0.0, -1000.0, 0.0));
  const std::vector<SessionView> views = turntableViews(axis, 6);
  ASSERT_EQ(views.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Isometry3d expected = raised * turntable.cameraPoseInSubject(k, sensor);
    EXPECT_TRUE(views[static_cast<size_t>(k)].cameraToSubject.isApprox(expected, 1e-9)) << "view " << k << "\n"
                                                                                        << views[static_cast<size_t>(k)].cameraToSubject.matrix() << "\n"
                                                                                        << expected.matrix();
    EXPECT_NEAR(*views[static_cast<size_t>(k)].turntableAngleDeg, 60.0 * k, 1e-12);
  }
  // The frame is the project's whichever way the axis was found: Y up, the camera towards +Z.
  TurntableAxis downwards = axis;
  downwards.direction = -axis.direction;
  EXPECT_TRUE(cameraToTurntable(downwards).isApprox(cameraToTurntable(axis), 1e-12));
  EXPECT_NEAR((cameraToTurntable(axis) * Eigen::Vector3d::Zero()).z(), 1500.0, 1e-9);
  TurntableAxis throughCamera = axis;
  throughCamera.point = Eigen::Vector3d(0.0, 0.0, 0.0);
  EXPECT_THROW((void)cameraToTurntable(throughCamera), sartor::InvalidInput);
  EXPECT_THROW((void)turntableViews(axis, 0), sartor::InvalidInput);
}

TEST(CalibrationExtrinsics, TurntableAxisOrientedAndItsAnglesUnwrappedRoundAFullTurn) {
  // Views at 0°, 100°, 200°, 300° (no single board sees them all, but poses can): the last view
  // is 60° short of the first the other way round, which must not flip the axis.
  const Eigen::Vector3d direction = Eigen::Vector3d(0.05, -1.0, 0.02).normalized();
  const Eigen::Vector3d point(30.0, 100.0, 1500.0);
  const Eigen::Isometry3d atZero = boardPose(kChessboard, 0, 0, 0, {0, 0, 1250});
  std::vector<Eigen::Isometry3d> poses;
  for (double angle : {0.0, 100.0, 200.0, 300.0}) {
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(radians(angle), direction).toRotationMatrix();
    turn.translation() = point - turn.linear() * point;
    poses.push_back(turn * atZero);
  }
  const TurntableAxis axis = fitTurntableAxis(poses, boardCorners(kChessboard));
  EXPECT_GT(axis.direction.dot(direction), 1.0 - 1e-9);
  ASSERT_EQ(axis.anglesDeg.size(), 4u);
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(axis.anglesDeg[k], 100.0 * static_cast<double>(k), 1e-6);
  EXPECT_LT(axis.rmsMm, 1e-6);
}
