// sartor-cli calibrate: synthetic board images rendered with the library and calibrated through
// the binary; boards printed as PDF; and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../scan/board_views.hpp"
#include "cli_runner.hpp"
#include "sartor/scan/board_render.hpp"
#include "sartor/scan/calibration_file.hpp"

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::testFolder;
using namespace sartor::scan;

namespace {

/// Writes twelve renders of the chessboard 9x6 (25 mm) seen by the true camera into `folder`;
/// returns their paths as shell words.
std::string renderViews(const fs::path& folder) {
  const CalibrationBoard board{BoardKind::Chessboard, 9, 6, 25.0};
  const BoardRenderer renderer(sartor::testing::trueCamera());
  const auto poses = sartor::testing::calibrationPoses(board);
  std::string paths;
  for (size_t i = 0; i < 12; ++i) {
    const fs::path path = folder / ("view" + std::to_string(i) + ".png");
    writeBoardImage(path, renderer.render(board, poses[2 * i]));
    paths += " " + path.string();
  }
  return paths;
}

}  // namespace

TEST(CliCalibrate, CalibratesRenderedChessboardImagesListingTheRejected) {
  const fs::path folder = testFolder();
  std::string images = renderViews(folder);
  writeBoardImage(folder / "wall.png", {"wall", 640, 480, std::vector<uint8_t>(640 * 480, 128)});
  writeBoardImage(folder / "small.png", {"small", 320, 240, std::vector<uint8_t>(320 * 240, 128)});
  images += " " + (folder / "wall.png").string() + " " + (folder / "small.png").string();
  const fs::path out = folder / "camera.yml";
  const CliRun r = cli("calibrate" + images + " --board chessboard:9x6 --square 25mm --sensor-uri synth://0 --sensor-name bench -o " + out.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const CameraIntrinsics truth = sartor::testing::trueCamera();
  std::printf("[cli] rms %.4f px, fx %.3f (true %.3f), cx %.3f (true %.3f)\n", json["rms_px"].get<double>(), json["fx"].get<double>(), truth.fx,
              json["cx"].get<double>(), truth.cx);
  EXPECT_NEAR(json["fx"].get<double>(), truth.fx, 0.005 * truth.fx);
  EXPECT_NEAR(json["fy"].get<double>(), truth.fy, 0.005 * truth.fy);
  EXPECT_NEAR(json["cx"].get<double>(), truth.cx, 2.0);
  EXPECT_NEAR(json["cy"].get<double>(), truth.cy, 2.0);
  EXPECT_LT(json["rms_px"].get<double>(), 0.05);
  ASSERT_EQ(json["views"].size(), 12u);
  EXPECT_EQ(json["views"][0]["image"], "view0.png");
  EXPECT_LT(json["views"][0]["rms_px"].get<double>(), 0.1);
  ASSERT_EQ(json["rejected"].size(), 2u);
  EXPECT_EQ(json["rejected"][0]["image"], "wall.png");
  EXPECT_EQ(json["rejected"][0]["reason"], "no chessboard:9x6 found");
  EXPECT_EQ(json["rejected"][1]["image"], "small.png");
  EXPECT_NE(json["rejected"][1]["reason"].get<std::string>().find("320x240"), std::string::npos);
  EXPECT_NE(r.err.find("2 of 14 images rejected"), std::string::npos) << r.err;
  // The file is what was printed, with the sensor's identity.
  const CameraCalibration saved = loadCalibration(out);
  EXPECT_DOUBLE_EQ(saved.intrinsics.fx, json["fx"].get<double>());
  EXPECT_EQ(saved.sensorUri, "synth://0");
  EXPECT_EQ(saved.sensorName, "bench");
  EXPECT_FALSE(saved.calibrationTime.empty());
  EXPECT_EQ(saved.views.size(), 12u);

  // The text form names each image with its RMS, the overall RMS and the rejected.
  const CliRun text = cli("calibrate" + images + " --board chessboard:9x6 --square 25mm -o " + (folder / "again.yml").string());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  for (const char* expected : {"view11.png", "overall rms", "rejected 2 images:", "wall.png: no chessboard:9x6 found", "fx "}) {
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << "\n" << text.out;
  }
}

TEST(CliCalibrate, CalibratesRenderedChArUcoImages) {
  const CalibrationBoard board{BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"};
  const BoardRenderer renderer(sartor::testing::trueCamera());
  const auto poses = sartor::testing::calibrationPoses(board, 1.6);
  std::string images;
  for (size_t i = 0; i < 12; ++i) {
    const fs::path path = testFolder() / ("charuco" + std::to_string(i) + ".png");
    writeBoardImage(path, renderer.render(board, poses[2 * i]));
    images += " " + path.string();
  }
  const fs::path out = testFolder() / "camera.yml";
  const CliRun r = cli("calibrate" + images + " --board charuco:5x7 --square 40mm --marker 20mm --dict 6x6_250 -o " + out.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const CameraIntrinsics truth = sartor::testing::trueCamera();
  std::printf("[cli ChArUco] rms %.4f px, fx %.3f (true %.3f), cy %.3f (true %.3f)\n", json["rms_px"].get<double>(), json["fx"].get<double>(), truth.fx,
              json["cy"].get<double>(), truth.cy);
  EXPECT_EQ(json["views"].size(), 12u);
  EXPECT_NEAR(json["fx"].get<double>(), truth.fx, 0.005 * truth.fx);
  EXPECT_NEAR(json["cy"].get<double>(), truth.cy, 2.0);
  EXPECT_LT(json["rms_px"].get<double>(), 0.1);
  const CameraCalibration saved = loadCalibration(out);
  EXPECT_EQ(saved.board.kind, BoardKind::Charuco);
  EXPECT_NEAR(saved.board.markerMm, 20.0, 1e-9);
}

TEST(CliCalibrate, PrintsBoardsAsPdf) {
  const fs::path chessboard = testFolder() / "chessboard.pdf", charuco = testFolder() / "charuco.pdf";
  const CliRun a = cli("calibrate --print-board chessboard:9x6 --square 25mm -o " + chessboard.string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_NE(a.out.find("A4 landscape"), std::string::npos) << a.out;
  std::ifstream in(chessboard, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_EQ(head, "%PDF-1.4");
  const CliRun b = cli("calibrate --print-board charuco:5x7 --square 40mm --marker 20mm --dict 6x6_250 -o " + charuco.string() + " --json");
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const auto json = nlohmann::json::parse(b.out);
  EXPECT_EQ(json["page"], "A3 portrait");
  EXPECT_EQ(json["marker_mm"].get<double>(), 20.0);
  EXPECT_GT(fs::file_size(charuco), 5000u);  // the markers' cells are there
}

TEST(CliCalibrate, RefusesBadBoardsAndUsageWithExitTwo) {
  const fs::path out = testFolder() / "x.yml";
  const fs::path image = testFolder() / "wall.png";
  writeBoardImage(image, {"wall", 64, 48, std::vector<uint8_t>(64 * 48, 128)});
  const CliRun spec = cli("calibrate " + image.string() + " --board chessboard:9 --square 25mm -o " + out.string());
  EXPECT_EQ(spec.exitCode, 2);
  EXPECT_NE(spec.err.find("chessboard:9"), std::string::npos) << spec.err;
  const CliRun kind = cli("calibrate " + image.string() + " --board circles:4x11 --square 25mm -o " + out.string());
  EXPECT_EQ(kind.exitCode, 2);
  EXPECT_NE(kind.err.find("circles:4x11"), std::string::npos) << kind.err;
  const CliRun dictionary = cli("calibrate --print-board charuco:5x7 --dict 6x6_999 -o " + (testFolder() / "b.pdf").string());
  EXPECT_EQ(dictionary.exitCode, 2);
  EXPECT_NE(dictionary.err.find("6x6_999"), std::string::npos) << dictionary.err;
  EXPECT_EQ(cli("calibrate --print-board chessboard:9x6 --square 25in -o " + (testFolder() / "b.pdf").string()).exitCode, 2);
  EXPECT_EQ(cli("calibrate " + image.string() + " --board chessboard:9x6 -o " + out.string()).exitCode, 2);  // no --square
  EXPECT_EQ(cli("calibrate --board chessboard:9x6 --square 25mm -o " + out.string()).exitCode, 2);             // no images
  EXPECT_EQ(cli("calibrate " + image.string() + " --print-board chessboard:9x6 -o " + out.string()).exitCode, 2);
  EXPECT_EQ(cli("calibrate " + (testFolder() / "absent.png").string() + " --board chessboard:9x6 --square 25mm -o " + out.string()).exitCode, 2);
  EXPECT_EQ(cli("calibrate --print-board chessboard:9x6 --square 40mm -o " + (testFolder() / "b.pdf").string()).exitCode, 1);  // larger than A3
  // Boards in too few images: a failure (exit 1) that names the rejected images.
  const CliRun few = cli("calibrate " + image.string() + " --board chessboard:9x6 --square 25mm -o " + out.string());
  EXPECT_EQ(few.exitCode, 1);
  EXPECT_NE(few.err.find("wall.png"), std::string::npos) << few.err;
  EXPECT_FALSE(fs::exists(out));
}
