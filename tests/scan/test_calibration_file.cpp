// Calibrations saved and loaded as OpenCV FileStorage YAML with the keys of OpenCV's sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

#include "sartor/geom/error.hpp"
#include "sartor/scan/calibration_file.hpp"

namespace fs = std::filesystem;
using namespace sartor::scan;

namespace {

fs::path outputFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  fs::create_directories(dir);
  return dir;
}

CameraCalibration sample() {
  CameraCalibration c;
  c.intrinsics = {640, 480, 600.25, 603.5, 318.5, 241.25, {-0.12, 0.04, 0.0008, -0.0005, 0.001}};
  c.rms = 0.0371;
  c.views = {{"view0.png", 0.03, 54, {}}, {"view1.png", 0.041, 54, {}}};
  c.views[1].boardToCamera.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 0.5, 0.2).normalized()).toRotationMatrix();
  c.views[1].boardToCamera.translation() = Eigen::Vector3d(-80.0, 35.5, 420.25);
  c.board = {BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"};
  c.flags = 2;
  c.sensorUri = "synth://0";
  c.sensorName = "Sartor synthetic sensor";
  c.calibrationTime = "Sun Dec 13 09:10:51 2026";
  return c;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(CalibrationFile, SaveThenLoadGivesTheSameCalibration) {
  const fs::path path = outputFolder() / "camera.yml";
  const CameraCalibration c = sample();
  saveCalibration(path, c);
  const std::string text = slurp(path);
  for (const char* key : {"calibration_time", "camera_matrix", "distortion_coefficients", "image_width", "image_height", "avg_reprojection_error",
                          "sensor_uri", "sensor_name", "per_view_reprojection_errors", "square_size"}) {
    EXPECT_NE(text.find(std::string(key) + ":"), std::string::npos) << key;
  }
  const CameraCalibration back = loadCalibration(path);
  EXPECT_EQ(back.intrinsics.width, 640);
  EXPECT_EQ(back.intrinsics.height, 480);
  EXPECT_DOUBLE_EQ(back.intrinsics.fx, c.intrinsics.fx);
  EXPECT_DOUBLE_EQ(back.intrinsics.fy, c.intrinsics.fy);
  EXPECT_DOUBLE_EQ(back.intrinsics.cx, c.intrinsics.cx);
  EXPECT_DOUBLE_EQ(back.intrinsics.cy, c.intrinsics.cy);
  for (size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(back.intrinsics.distortion[i], c.intrinsics.distortion[i]) << i;
  EXPECT_DOUBLE_EQ(back.rms, c.rms);
  EXPECT_EQ(back.sensorUri, c.sensorUri);
  EXPECT_EQ(back.sensorName, c.sensorName);
  EXPECT_EQ(back.calibrationTime, c.calibrationTime);
  EXPECT_EQ(back.flags, 2);
  EXPECT_EQ(back.board.kind, BoardKind::Charuco);
  EXPECT_EQ(back.board.columns, 5);
  EXPECT_EQ(back.board.rows, 7);
  EXPECT_NEAR(back.board.squareMm, 40.0, 1e-9);
  EXPECT_NEAR(back.board.markerMm, 20.0, 1e-9);
  EXPECT_EQ(back.board.dictionary, "6x6_250");
  ASSERT_EQ(back.views.size(), 2u);
  EXPECT_EQ(back.views[1].imageName, "view1.png");
  EXPECT_DOUBLE_EQ(back.views[1].rms, 0.041);
  EXPECT_TRUE(back.views[1].boardToCamera.isApprox(c.views[1].boardToCamera, 1e-12));
  EXPECT_NE(text.find("extrinsic_parameters:"), std::string::npos);
}

TEST(CalibrationFile, AnEmptyTimeIsWrittenAsNow) {
  const fs::path path = outputFolder() / "camera.yml";
  CameraCalibration c = sample();
  c.calibrationTime.clear();
  saveCalibration(path, c);
  EXPECT_FALSE(loadCalibration(path).calibrationTime.empty());
}

TEST(CalibrationFile, AFileWithoutARequiredFieldIsRefusedNamingIt) {
  const std::vector<std::string> required{"camera_matrix", "distortion_coefficients", "image_width", "image_height", "avg_reprojection_error"};
  for (const std::string& missing : required) {
    const fs::path path = outputFolder() / ("without_" + missing + ".yml");
    {
      cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
      fs << "calibration_time" << "Sun Dec 13 09:10:51 2026";
      if (missing != "image_width") fs << "image_width" << 640;
      if (missing != "image_height") fs << "image_height" << 480;
      if (missing != "camera_matrix") fs << "camera_matrix" << cv::Mat(cv::Matx33d(600, 0, 320, 0, 600, 240, 0, 0, 1));
      if (missing != "distortion_coefficients") fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 5, 1>(0.1, 0.01, 0, 0, 0));
      if (missing != "avg_reprojection_error") fs << "avg_reprojection_error" << 0.2;
    }
    try {
      (void)loadCalibration(path);
      ADD_FAILURE() << "loaded without " << missing;
    } catch (const sartor::FileError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + missing + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
    }
  }
}

TEST(CalibrationFile, MalformedFieldsAndFilesAreRefused) {
  const fs::path path = outputFolder() / "bad.yml";
  {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 480 << "avg_reprojection_error" << 0.2;
    fs << "camera_matrix" << cv::Mat(cv::Matx22d(1, 0, 0, 1));
    fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 5, 1>(0.1, 0.01, 0, 0, 0));
  }
  EXPECT_THROW((void)loadCalibration(path), sartor::FileError);
  std::ofstream(path) << "not: [a calibration";
  EXPECT_THROW((void)loadCalibration(path), sartor::FileError);
  EXPECT_THROW((void)loadCalibration(outputFolder() / "absent.yml"), sartor::FileError);
}

TEST(CalibrationFile, StereoCalibrationRoundTripsWithOpenCVsStereoKeys) {
  const fs::path path = outputFolder() / "depth_to_colour.yml";
  StereoCalibration s;
  s.first = {640, 480, 575.0, 575.5, 319.5, 239.5, {-0.06, 0.01, 0.0, 0.0, 0.0}};
  s.second = {1280, 960, 1050.0, 1052.0, 644.0, 488.0, {0.08, -0.15, 0.001, 0.0005, 0.0}};
  s.firstToSecond.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d(0.2, 1.0, -0.1).normalized()).toRotationMatrix();
  s.firstToSecond.translation() = Eigen::Vector3d(-25.0, 0.4, 1.1);
  s.rms = 0.067;
  s.nPairs = 13;
  saveStereoCalibration(path, s, "synth://0", "bench");
  const std::string text = slurp(path);
  for (const char* key : {"M1:", "D1:", "M2:", "D2:", "R:", "T:", "sensor_uri:", "calibration_time:"}) EXPECT_NE(text.find(key), std::string::npos) << key;
  const StereoCalibration back = loadStereoCalibration(path);
  EXPECT_TRUE(back.firstToSecond.isApprox(s.firstToSecond, 1e-12));
  EXPECT_DOUBLE_EQ(back.second.fx, 1050.0);
  EXPECT_EQ(back.second.width, 1280);
  EXPECT_DOUBLE_EQ(back.first.distortion[0], -0.06);
  EXPECT_EQ(back.nPairs, 13);
  EXPECT_DOUBLE_EQ(back.rms, 0.067);
  // Without T, it is refused by name.
  {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    fs << "M1" << cv::Mat(cv::Matx33d::eye()) << "D1" << cv::Mat(cv::Matx<double, 5, 1>()) << "M2" << cv::Mat(cv::Matx33d::eye())
       << "D2" << cv::Mat(cv::Matx<double, 5, 1>()) << "R" << cv::Mat(cv::Matx33d::eye());
  }
  try {
    (void)loadStereoCalibration(path);
    FAIL() << "loaded without T";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'T'"), std::string::npos) << e.what();
  }
}

TEST(CalibrationFile, TurntableCalibrationRoundTripsWithReadableKeys) {
  const fs::path path = outputFolder() / "turntable.yml";
  TurntableCalibration t;
  t.axis.direction = Eigen::Vector3d(0.01, -0.998, 0.06).normalized();
  t.axis.point = Eigen::Vector3d(25.5, 10.25, 1450.0);
  t.axis.anglesDeg = {0.0, 10.02, 19.97};
  t.axis.viewRmsMm = {0.0, 0.12, 0.21};
  t.axis.rmsMm = 0.17;
  t.viewNames = {"t0.png", "t1.png", "t2.png"};
  t.camera = {640, 480, 570.3, 570.3, 319.5, 239.5, {0.01, 0.0, 0.0, 0.0, 0.0}};
  t.board = {BoardKind::Chessboard, 9, 6, 60.0};
  t.sensorUri = "synth://0";
  t.sensorName = "bench";
  saveTurntableCalibration(path, t);
  const std::string text = slurp(path);
  for (const char* key : {"axis_direction:", "axis_point_mm:", "axis_rms_mm:", "view_angles_deg:", "view_names:", "view_rms_mm:", "camera_matrix:",
                          "image_width:", "sensor_uri:", "sensor_name:", "calibration_time:", "board: \"chessboard:9x6\"", "square_size:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const TurntableCalibration back = loadTurntableCalibration(path);
  EXPECT_TRUE(back.axis.direction.isApprox(t.axis.direction, 1e-12));
  EXPECT_TRUE(back.axis.point.isApprox(t.axis.point, 1e-12));
  EXPECT_EQ(back.axis.anglesDeg, t.axis.anglesDeg);
  EXPECT_EQ(back.axis.viewRmsMm, t.axis.viewRmsMm);
  EXPECT_DOUBLE_EQ(back.axis.rmsMm, 0.17);
  EXPECT_EQ(back.viewNames, t.viewNames);
  EXPECT_EQ(back.camera.width, 640);
  EXPECT_DOUBLE_EQ(back.camera.fx, 570.3);
  EXPECT_DOUBLE_EQ(back.camera.distortion[0], 0.01);
  EXPECT_EQ(back.board.columns, 9);
  EXPECT_DOUBLE_EQ(back.board.squareMm, 60.0);
  EXPECT_EQ(back.sensorUri, "synth://0");
  EXPECT_EQ(back.sensorName, "bench");
  EXPECT_FALSE(back.calibrationTime.empty());
}

TEST(CalibrationFile, ATurntableCalibrationWithoutItsAxisIsRefusedNamingTheField) {
  for (const std::string missing : {"axis_direction", "axis_point_mm"}) {
    const fs::path path = outputFolder() / ("without_" + missing + ".yml");
    {
      cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
      fs << "calibration_time" << "Sun Dec 13 09:10:51 2026";
      if (missing != "axis_direction") fs << "axis_direction" << cv::Mat(cv::Vec3d(0, -1, 0));
      if (missing != "axis_point_mm") fs << "axis_point_mm" << cv::Mat(cv::Vec3d(0, 0, 1500));
    }
    try {
      (void)loadTurntableCalibration(path);
      ADD_FAILURE() << "loaded without " << missing;
    } catch (const sartor::FileError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + missing + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
    }
  }
  // Malformed: a zero direction, a point of 2 values; and a camera file is not a turntable's.
  const fs::path path = outputFolder() / "bad.yml";
  {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    fs << "axis_direction" << cv::Mat(cv::Vec3d(0, 0, 0)) << "axis_point_mm" << cv::Mat(cv::Vec3d(0, 0, 1500));
  }
  EXPECT_THROW((void)loadTurntableCalibration(path), sartor::FileError);
  {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    fs << "axis_direction" << cv::Mat(cv::Vec3d(0, -1, 0)) << "axis_point_mm" << cv::Mat(cv::Vec2d(0, 1500));
  }
  try {
    (void)loadTurntableCalibration(path);
    FAIL() << "loaded a 2-value point";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'axis_point_mm' must have 3 values"), std::string::npos) << e.what();
  }
  const fs::path camera = outputFolder() / "camera.yml";
  saveCalibration(camera, sample());
  EXPECT_THROW((void)loadTurntableCalibration(camera), sartor::FileError);
}
