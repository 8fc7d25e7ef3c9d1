// The board renderer: where the board lands in the image, its greys and anti-aliasing; and
// board images read and written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sartor/geom/error.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/board_render.hpp"

namespace fs = std::filesystem;
using namespace sartor::scan;

namespace {

const CalibrationBoard kChessboard{BoardKind::Chessboard, 9, 6, 25.0};

uint8_t at(const BoardImage& image, int u, int v) { return image.pixels[static_cast<size_t>(v * image.width + u)]; }

fs::path outputFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(BoardRender, ThePinholeSeesTheBoardWhereItsGeometrySays) {
  // No distortion, the board square-on 500 mm away with its corner 0 on the optical axis: board
  // point (x, y) is at pixel (cx + f x / 500, cy + f y / 500).
  const CameraIntrinsics camera{640, 480, 500.0, 500.0, 320.0, 240.0, {}};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 500.0);
  const BoardImage image = BoardRenderer(camera).render(kChessboard, pose, "square-on");
  EXPECT_EQ(image.name, "square-on");
  ASSERT_EQ(image.pixels.size(), 640u * 480u);
  EXPECT_EQ(at(image, 320 - 12, 240 - 12), 25);   // the square before corner 0: black
  EXPECT_EQ(at(image, 320 + 12, 240 - 12), 230);  // the next along X: white
  EXPECT_EQ(at(image, 320 - 12, 240 + 12), 230);  // the next along Y (down the image): white
  EXPECT_EQ(at(image, 320 + 12, 240 + 12), 25);
  EXPECT_EQ(at(image, 320 - 30, 240 - 30), 230);  // the white margin beyond the squares
  EXPECT_EQ(at(image, 5, 470), 110);              // beyond the paper
  // Anti-aliased: the pixel column straddling the edge x = 0 (pixels −0.5…0.5 around 320) is half grey.
  EXPECT_NEAR(at(image, 320, 240 - 12), 0.5 * (25 + 230), 3.0);
  // Behind the camera nothing is drawn.
  pose.translation().z() = -500.0;
  const BoardImage behind = BoardRenderer(camera).render(kChessboard, pose);
  EXPECT_EQ(at(behind, 320, 240), 110);
}

TEST(BoardRender, RefusesACameraItCannotRender) {
  EXPECT_THROW(BoardRenderer(CameraIntrinsics{0, 480, 500, 500, 320, 240, {}}), sartor::InvalidInput);
  EXPECT_THROW(BoardRenderer(CameraIntrinsics{640, 480, 0, 500, 320, 240, {}}), sartor::InvalidInput);
  EXPECT_THROW(BoardRenderer(CameraIntrinsics{64, 48, 50, 50, 32, 24, {}}, {.samplesPerPixel = 0}), sartor::InvalidInput);
}

TEST(BoardImageFile, WritesAndReadsPngAndScalesSixteenBitInfrared) {
  const fs::path png = outputFolder() / "grey.png";
  BoardImage image{"grey", 4, 3, {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 255}};
  writeBoardImage(png, image);
  const BoardImage back = readBoardImage(png);
  EXPECT_EQ(back.name, "grey.png");
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
  // A 16-bit infrared frame comes in scaled by its own range.
  const fs::path ir = outputFolder() / "ir.png";
  cv::Mat sixteen(2, 2, CV_16UC1);
  sixteen.at<uint16_t>(0, 0) = 100, sixteen.at<uint16_t>(0, 1) = 600, sixteen.at<uint16_t>(1, 0) = 1100, sixteen.at<uint16_t>(1, 1) = 1100;
  ASSERT_TRUE(cv::imwrite(ir.string(), sixteen));
  const BoardImage scaled = readBoardImage(ir);
  EXPECT_EQ(scaled.pixels, (std::vector<uint8_t>{0, 128, 255, 255}));
  // Not an image, no file, pixels that do not match the size.
  std::ofstream(outputFolder() / "notes.png") << "not a picture";
  EXPECT_THROW((void)readBoardImage(outputFolder() / "notes.png"), sartor::FileError);
  EXPECT_THROW((void)readBoardImage(outputFolder() / "absent.png"), sartor::FileError);
  EXPECT_THROW(writeBoardImage(png, BoardImage{"bad", 4, 4, std::vector<uint8_t>(3)}), sartor::InvalidInput);
}
