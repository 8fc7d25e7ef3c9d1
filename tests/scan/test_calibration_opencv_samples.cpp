// Calibration of OpenCV's own sample images (../shared/data/opencv-calib when present),
// against the results OpenCV published for them.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "sartor/scan/calibration_intrinsics.hpp"

namespace fs = std::filesystem;
using namespace sartor::scan;

namespace {

const fs::path kSamples = fs::path(SARTOR_SHARED_DATA_DIR) / "opencv-calib";

void print(const char* label, const CameraCalibration& c, const CameraCalibration& published) {
  const CameraIntrinsics& a = c.intrinsics;
  const CameraIntrinsics& p = published.intrinsics;
  std::printf("[%s] %zu views, rms %.4f (published %.4f); fx %.3f (%+.3f), fy %.3f (%+.3f), cx %.3f (%+.3f), cy %.3f (%+.3f); k1 %.5f (%+.5f), k2 %.5f (%+.5f)\n",
              label, c.views.size(), c.rms, published.rms, a.fx, a.fx - p.fx, a.fy, a.fy - p.fy, a.cx, a.cx - p.cx, a.cy, a.cy - p.cy,
              a.distortion[0], a.distortion[0] - p.distortion[0], a.distortion[1], a.distortion[1] - p.distortion[1]);
}

}  // namespace

TEST(CalibrationOpenCVSamples, LeftChessboardImagesGiveOpenCVsPublishedIntrinsics) {
  const fs::path folder = kSamples / "chessboard_stereo";
  if (!fs::exists(folder / "left_intrinsics.yml")) GTEST_SKIP() << "OpenCV's sample images are not in " << folder << ": skipped";
  // The published file is OpenCV's own, read by our loader: 13 views, CALIB_FIX_ASPECT_RATIO.
  const CameraCalibration published = loadCalibration(folder / "left_intrinsics.yml");
  EXPECT_EQ(published.board.columns, 9);
  EXPECT_NEAR(published.board.squareMm, 25.0, 1e-6);
  ASSERT_EQ(published.views.size(), 13u);  // with their errors and board poses
  EXPECT_NEAR(published.views[1].rms, 1.182, 1e-3);
  std::vector<BoardImage> images;
  for (const char* n : {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"}) {
    images.push_back(readBoardImage(folder / ("left" + std::string(n) + ".jpg")));
  }
  const CalibrationBoard board{BoardKind::Chessboard, 9, 6, 25.0};
  // Found as OpenCV's sample finds them (findChessboardCorners, cornerSubPix), with its flags.
  const CameraCalibration c = calibrateCamera(board, images, {.fixAspectRatio = true, .chessboardCorners = ChessboardCorners::SubPixel});
  print("OpenCV left01-14, sub-pixel corners", c, published);
  // The sector-based corners, for comparison only: they fit better but are not how the published
  // calibration was made.
  print("OpenCV left01-14, sector-based corners", calibrateCamera(board, images, {.fixAspectRatio = true}), published);
  for (const RejectedImage& r : c.rejected) ADD_FAILURE() << r.imageName << ": " << r.reason;
  EXPECT_EQ(c.views.size(), 13u);
  EXPECT_NEAR(c.intrinsics.fx, published.intrinsics.fx, 1.0);
  EXPECT_NEAR(c.intrinsics.fy, published.intrinsics.fy, 1.0);
  EXPECT_NEAR(c.intrinsics.cx, published.intrinsics.cx, 1.0);
  EXPECT_NEAR(c.intrinsics.cy, published.intrinsics.cy, 1.0);
  EXPECT_NEAR(c.intrinsics.distortion[0], published.intrinsics.distortion[0], 0.01);
  EXPECT_NEAR(c.rms, published.rms, 0.1);
  // The boards' poses agree with the published ones (translations in mm, the file's in metres).
  for (size_t v = 0; v < c.views.size(); ++v) {
    EXPECT_LT((c.views[v].boardToCamera.translation() - published.views[v].boardToCamera.translation()).norm(), 3.0) << c.views[v].imageName;
  }
}

TEST(CalibrationOpenCVSamples, ChArUcoTutorialImagesGiveOpenCVsPublishedIntrinsics) {
  const fs::path folder = kSamples / "charuco";
  if (!fs::exists(folder / "tutorial_camera_charuco.yml")) GTEST_SKIP() << "OpenCV's ChArUco tutorial images are not in " << folder << ": skipped";
  const CameraCalibration published = loadCalibration(folder / "tutorial_camera_charuco.yml");
  std::vector<BoardImage> images;
  for (const char* n : {"img_00.jpg", "img_01.jpg", "img_02.jpg", "img_03.jpg"}) images.push_back(readBoardImage(folder / n));
  const CalibrationBoard board{BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"};
  const CameraCalibration c = calibrateCamera(board, images);
  print("OpenCV ChArUco img_00-03", c, published);
  for (const RejectedImage& r : c.rejected) ADD_FAILURE() << r.imageName << ": " << r.reason;
  EXPECT_EQ(c.views.size(), 4u);
  // Four views determine a camera loosely: the published values and a re-check with a newer
  // OpenCV differ by about 1 %.
  EXPECT_NEAR(c.intrinsics.fx, published.intrinsics.fx, 0.02 * published.intrinsics.fx);
  EXPECT_NEAR(c.intrinsics.fy, published.intrinsics.fy, 0.02 * published.intrinsics.fy);
  EXPECT_NEAR(c.intrinsics.cx, published.intrinsics.cx, 5.0);
  EXPECT_NEAR(c.intrinsics.cy, published.intrinsics.cy, 5.0);
  EXPECT_LT(c.rms, 0.5);
}
