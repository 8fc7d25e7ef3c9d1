// Intrinsic calibration from synthetic board views rendered with known intrinsics and
// distortion: what it recovers, its RMS with and without corner noise, and what it rejects.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "board_views.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board_corner_noise.hpp"
#include "sartor/scan/board_render.hpp"
#include "sartor/scan/calibration_intrinsics.hpp"

using namespace sartor::scan;
using sartor::testing::calibrationPoses;
using sartor::testing::trueCamera;

namespace {

const CalibrationBoard kChessboard{BoardKind::Chessboard, 9, 6, 25.0};


/// The rendered views of the chessboard at the test poses, rendered once for all tests.
const std::vector<BoardImage>& chessboardViews() {
  static const std::vector<BoardImage> views = [] {
    const BoardRenderer renderer(trueCamera());
    std::vector<BoardImage> out;
    const auto poses = calibrationPoses(kChessboard);
    for (size_t i = 0; i < poses.size(); ++i) out.push_back(renderer.render(kChessboard, poses[i], "view" + std::to_string(i) + ".png"));
    return out;
  }();
  return views;
}

struct Errors {
  double fx, fy, cx, cy;  // focal lengths relative (%), principal point (px)
};

Errors errorsAgainstTruth(const CameraCalibration& c, const char* label) {
  const CameraIntrinsics t = trueCamera();
  const Errors e{100.0 * (c.intrinsics.fx - t.fx) / t.fx, 100.0 * (c.intrinsics.fy - t.fy) / t.fy, c.intrinsics.cx - t.cx, c.intrinsics.cy - t.cy};
  std::printf("[%s] %zu views, rms %.4f px; fx %.3f (%+.3f %%), fy %.3f (%+.3f %%), cx %.3f (%+.3f px), cy %.3f (%+.3f px); k1 %.4f (true %.4f), k2 %.4f (true %.4f)\n",
              label, c.views.size(), c.rms, c.intrinsics.fx, e.fx, c.intrinsics.fy, e.fy, c.intrinsics.cx, e.cx, c.intrinsics.cy, e.cy,
              c.intrinsics.distortion[0], t.distortion[0], c.intrinsics.distortion[1], t.distortion[1]);
  return e;
}

}  // namespace

TEST(Calibration, DetectedChessboardCornersLieOnTheTrueProjectionInBoardOrder) {
  // Against the corners projected through the true camera: this also checks that corner 0 is
  // the same physical corner in every view (an order turned round would miss by the board's size).
  const auto poses = calibrationPoses(kChessboard);
  const auto corners = boardCorners(kChessboard);
  double sum = 0.0, worst = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const std::optional<BoardObservation> o = detectBoard(kChessboard, chessboardViews()[i]);
    ASSERT_TRUE(o) << chessboardViews()[i].name;
    ASSERT_EQ(o->pixels.size(), corners.size());
    std::vector<Eigen::Vector3d> inCamera;
    for (int id : o->cornerIds) inCamera.push_back(poses[i] * corners[static_cast<size_t>(id)]);
    const std::vector<Eigen::Vector2d> truth = projectToPixels(trueCamera(), inCamera);
    for (size_t k = 0; k < truth.size(); ++k) {
      const double e = (truth[k] - o->pixels[k]).norm();
      sum += e * e, worst = std::max(worst, e), ++n;
    }
  }
  const double rms = std::sqrt(sum / static_cast<double>(n));
  std::printf("[detection] %zu corners: %.4f px RMS from the true projection, worst %.4f px\n", n, rms, worst);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(worst, 0.3);
}

TEST(Calibration, RecoversTheIntrinsicsFromNoiseFreeRenders) {
  const CameraCalibration c = calibrateCamera(kChessboard, chessboardViews());
  ASSERT_TRUE(c.rejected.empty()) << c.rejected.front().imageName << ": " << c.rejected.front().reason;
  ASSERT_EQ(c.views.size(), chessboardViews().size());
  const Errors e = errorsAgainstTruth(c, "noise-free");
  EXPECT_LT(std::abs(e.fx), 0.5);
  EXPECT_LT(std::abs(e.fy), 0.5);
  EXPECT_LT(std::abs(e.cx), 2.0);
  EXPECT_LT(std::abs(e.cy), 2.0);
  EXPECT_LT(c.rms, 0.05);
  for (const CalibratedView& v : c.views) EXPECT_LT(v.rms, 0.08) << v.imageName;
  EXPECT_EQ(c.views.front().nCorners, 54);
  EXPECT_EQ(c.views.front().imageName, "view0.png");
  // For comparison: the corners as OpenCV's sample finds them (findChessboardCorners, cornerSubPix).
  const CameraCalibration subPixel = calibrateCamera(kChessboard, chessboardViews(), {.chessboardCorners = ChessboardCorners::SubPixel});
  const Errors s = errorsAgainstTruth(subPixel, "noise-free, sub-pixel corners");
  EXPECT_LT(std::abs(s.fx), 0.5);
  EXPECT_LT(std::abs(s.cx), 2.0);
  EXPECT_LT(subPixel.rms, 0.1);
}

TEST(Calibration, RecoversTheIntrinsicsWithHalfAPixelOfCornerNoise) {
  // The noise is added to the detected corners: 0.5 px RMS of 2D displacement (σ = 0.35 px
  // along each axis), the measure the reprojection RMS uses.
  std::vector<BoardObservation> found;
  for (const BoardImage& image : chessboardViews()) found.push_back(*detectBoard(kChessboard, image));
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<BoardObservation> noisy = withCornerNoise(found, 0.5, seed);
    const CameraCalibration c = calibrateFromObservations(kChessboard, noisy, 640, 480);
    const Errors e = errorsAgainstTruth(c, ("0.5 px noise, seed " + std::to_string(seed)).c_str());
    EXPECT_LT(std::abs(e.fx), 0.5);
    EXPECT_LT(std::abs(e.fy), 0.5);
    EXPECT_LT(std::abs(e.cx), 2.0);
    EXPECT_LT(std::abs(e.cy), 2.0);
    EXPECT_LT(c.rms, 0.6);
    EXPECT_GT(c.rms, 0.4);  // the noise is there: the fit cannot explain it away
  }
  // For the record, the other reading of "0.5 px of noise": σ = 0.5 px along each axis (0.71 px RMS).
  const CameraCalibration perAxis = calibrateFromObservations(kChessboard, withCornerNoise(found, 0.5 * std::sqrt(2.0), 1), 640, 480);
  const Errors e = errorsAgainstTruth(perAxis, "sigma 0.5 px per axis, seed 1");
  EXPECT_LT(std::abs(e.fx), 0.5);
  EXPECT_LT(perAxis.rms, 0.75);
}

TEST(Calibration, RejectsAnImageWithoutABoardByName) {
  std::vector<BoardImage> images = chessboardViews();
  images.insert(images.begin() + 3, BoardImage{"empty_wall.png", 640, 480, std::vector<uint8_t>(640 * 480, 128)});
  const CameraCalibration c = calibrateCamera(kChessboard, images);
  ASSERT_EQ(c.rejected.size(), 1u);
  EXPECT_EQ(c.rejected[0].imageName, "empty_wall.png");
  EXPECT_EQ(c.rejected[0].reason, "no chessboard:9x6 found");
  EXPECT_EQ(c.views.size(), chessboardViews().size());
}

TEST(Calibration, RejectsImagesOfTheWrongSizeWithTheReason) {
  std::vector<BoardImage> images = chessboardViews();
  // A half-size copy of a view: a board is in it, but it is not this camera's image.
  BoardImage small{"from_another_camera.png", 320, 240, std::vector<uint8_t>(320 * 240)};
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) small.pixels[static_cast<size_t>(v * 320 + u)] = images[0].pixels[static_cast<size_t>(2 * v * 640 + 2 * u)];
  }
  images.insert(images.begin(), small);
  const CameraCalibration c = calibrateCamera(kChessboard, images);
  ASSERT_EQ(c.rejected.size(), 1u);
  EXPECT_EQ(c.rejected[0].imageName, "from_another_camera.png");
  EXPECT_NE(c.rejected[0].reason.find("320x240"), std::string::npos) << c.rejected[0].reason;
  EXPECT_NE(c.rejected[0].reason.find("640x480"), std::string::npos) << c.rejected[0].reason;
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.views.size(), chessboardViews().size());
  // Observations of another size are refused outright.
  std::vector<BoardObservation> found{*detectBoard(kChessboard, images[1]), *detectBoard(kChessboard, images[2]), *detectBoard(kChessboard, images[3])};
  found[1].imageWidth = 320;
  EXPECT_THROW((void)calibrateFromObservations(kChessboard, found, 640, 480), sartor::InvalidInput);
}

TEST(Calibration, TooFewViewsIsAnErrorThatListsTheRejectedImages) {
  std::vector<BoardImage> images{chessboardViews()[0], chessboardViews()[1], BoardImage{"lens_cap.png", 640, 480, std::vector<uint8_t>(640 * 480, 0)}};
  try {
    (void)calibrateCamera(kChessboard, images);
    FAIL() << "two views calibrated";
  } catch (const sartor::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("lens_cap.png: no chessboard:9x6 found"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)calibrateCamera(kChessboard, std::span<const BoardImage>()), sartor::InvalidInput);
}

TEST(Calibration, RecoversTheIntrinsicsFromChArUcoRenders) {
  const CalibrationBoard board{BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"};
  const BoardRenderer renderer(trueCamera());
  std::vector<BoardImage> images;
  const auto poses = calibrationPoses(board, 1.6);
  for (size_t i = 0; i < poses.size(); ++i) images.push_back(renderer.render(board, poses[i], "charuco" + std::to_string(i) + ".png"));
  const CameraCalibration c = calibrateCamera(board, images);
  for (const RejectedImage& r : c.rejected) ADD_FAILURE() << r.imageName << ": " << r.reason;
  // Corners by id: each where the truth projects that corner (a wrong id misses by a square, 40 px and more).
  double sum = 0.0, worst = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  size_t n = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    const std::optional<BoardObservation> o = detectBoard(board, images[i]);
    if (!o) continue;
    for (size_t k = 0; k < o->pixels.size(); ++k) {
      const Eigen::Vector3d corner = poses[i] * boardCorners(board)[static_cast<size_t>(o->cornerIds[k])];
      const double e = (projectToPixels(trueCamera(), std::vector{corner})[0] - o->pixels[k]).norm();
      mean += o->pixels[k] - projectToPixels(trueCamera(), std::vector{corner})[0];
      sum += e * e, worst = std::max(worst, e), ++n;
    }
  }
  std::printf("[ChArUco detection] %zu corners: %.4f px RMS from the true projection, worst %.4f px, mean (%.3f %.3f)\n", n, std::sqrt(sum / static_cast<double>(n)), worst, mean.x() / n, mean.y() / n);
  // Unbiased: OpenCV 4.6 alone puts them (+0.5, +0.5) px off, which detectBoard takes back.
  EXPECT_LT(mean.norm() / static_cast<double>(n), 0.05);
  EXPECT_LT(std::sqrt(sum / static_cast<double>(n)), 0.15);
  EXPECT_LT(worst, 0.6);
  const Errors e = errorsAgainstTruth(c, "ChArUco noise-free");
  EXPECT_LT(std::abs(e.fx), 0.5);
  EXPECT_LT(std::abs(e.fy), 0.5);
  EXPECT_LT(std::abs(e.cx), 2.0);
  EXPECT_LT(std::abs(e.cy), 2.0);
  EXPECT_LT(c.rms, 0.1);
}

TEST(Calibration, LiveFramesAreKeptOrRejectedAsTheyArrive) {
  IntrinsicCalibrator calibrator(kChessboard, 640, 480, {.minCornerMotionPx = 15.0});
  EXPECT_TRUE(calibrator.addFrame(chessboardViews()[0]));
  BoardImage again = chessboardViews()[0];
  again.name = "frame_still.png";  // the camera did not move
  EXPECT_FALSE(calibrator.addFrame(again));
  EXPECT_FALSE(calibrator.addFrame({"frame_dark.png", 640, 480, std::vector<uint8_t>(640 * 480, 10)}));
  EXPECT_FALSE(calibrator.addFrame({"frame_small.png", 320, 240, std::vector<uint8_t>(320 * 240, 10)}));
  ASSERT_EQ(calibrator.rejected().size(), 3u);
  EXPECT_EQ(calibrator.rejected()[0].reason, "nearly the same view as view0.png");
  EXPECT_EQ(calibrator.rejected()[1].reason, "no chessboard:9x6 found");
  EXPECT_NE(calibrator.rejected()[2].reason.find("320x240"), std::string::npos);
  EXPECT_THROW((void)calibrator.calibrate(), sartor::InvalidInput);  // one view so far
  for (size_t i = 1; i < chessboardViews().size(); ++i) calibrator.addFrame(chessboardViews()[i]);
  const CameraCalibration c = calibrator.calibrate();
  EXPECT_EQ(c.views.size(), static_cast<size_t>(calibrator.nViews()));
  EXPECT_EQ(c.rejected.size(), calibrator.rejected().size());
  const Errors e = errorsAgainstTruth(c, "live frames");
  EXPECT_LT(std::abs(e.fx), 0.5);
  EXPECT_LT(std::abs(e.cx), 2.0);
  EXPECT_THROW(IntrinsicCalibrator(kChessboard, 0, 480), sartor::InvalidInput);
}

TEST(Calibration, ObservationsOpenCVCannotUseAreRefusedAsBadInput) {
  // Three views of four collinear corners: no homography, no calibration — an error, not a crash.
  std::vector<BoardObservation> views(3);
  for (size_t v = 0; v < views.size(); ++v) {
    views[v] = {"line" + std::to_string(v) + ".png", 640, 480, {0, 1, 2, 3}, {}};
    for (int k = 0; k < 4; ++k) views[v].pixels.emplace_back(100.0 + 30.0 * k + 5.0 * static_cast<double>(v), 200.0);
  }
  EXPECT_THROW((void)calibrateFromObservations(kChessboard, views, 640, 480), sartor::InvalidInput);
  views[0].cornerIds[0] = 999;  // not a corner of the board
  EXPECT_THROW((void)calibrateFromObservations(kChessboard, views, 640, 480), sartor::InvalidInput);
}
