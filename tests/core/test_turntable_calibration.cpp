// A turntable calibrated from images of a board fixed on it (rendered at known angles: the
// truth is the turntable's axis) and kept in the project: the axis it holds against the truth,
// through a save and a load, and a capture derived from it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "sample_project.hpp"
#include "sartor/core/command.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/core/turntable_calibration.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_file.hpp"
#include "turntable_board_views.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

class TurntableCalibration : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("sartor_turntable_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    views_ = testing::renderTurntableBoard({-40.0, -20.0, 0.0, 20.0, 40.0});
    for (const scan::BoardImage& image : views_.images) {
      input_.images.push_back(folder_ / image.name);
      scan::writeBoardImage(input_.images.back(), image);
    }
    scan::CameraCalibration camera;
    camera.intrinsics = views_.camera, camera.board = views_.board, camera.sensorUri = "synthetic://turntable", camera.sensorName = "test camera";
    input_.camera = folder_ / "camera.yml";
    scan::saveCalibration(input_.camera, camera);
    input_.board = views_.board;
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_;
  testing::TurntableBoardViews views_;
  TurntableCalibrationInput input_;
};

TEST_F(TurntableCalibration, ItsAxisIsTheTurntablesAndTheProjectKeepsIt) {
  input_.images.push_back(folder_ / "missing.png");  // cannot be read: left out, by name
  const scan::TurntableCalibration c = calibrateTurntable(input_);
  const double angle = testing::angleBetweenDeg(c.axis.direction, views_.direction);
  const double off = testing::distanceFromLine(c.axis.point, views_.point, views_.direction);
  std::printf("axis from %zu views: direction %.4f° from the truth, %.3f mm from it; RMS %.3f mm\n", c.viewNames.size(), angle, off, c.axis.rmsMm);
  EXPECT_EQ(c.viewNames.size(), 5u);
  ASSERT_EQ(c.rejected.size(), 1u);
  EXPECT_EQ(c.rejected[0].imageName, "missing.png");
  EXPECT_LT(angle, 0.1);
  EXPECT_LT(off, 1.0);
  EXPECT_EQ(c.sensorUri, "synthetic://turntable");  // the camera file's

  const fs::path file = folder_ / "turntable.yml";
  scan::saveTurntableCalibration(file, c);
  EXPECT_TRUE(isTurntableCalibrationFile(file));
  EXPECT_FALSE(isTurntableCalibrationFile(input_.camera));
  Project project;
  UndoStack stack(project);
  stack.push(addTurntableCalibration(project, file, "Turntable"));
  const ProjectObject o = project.objects().back();
  EXPECT_EQ(o.kind(), ObjectKind::Calibration);
  EXPECT_EQ(o.provenance.operation, kCalibrateTurntable);
  EXPECT_EQ(o.provenance.parameters.at("views"), 5);
  // Through a save and a load, the same axis.
  const fs::path saved = folder_ / "p.sartor";
  saveProject(project, saved);
  const Project loaded = loadProject(saved);
  const auto kept = turntableCalibrationOf(loaded.at(o.id));
  ASSERT_TRUE(kept.has_value());
  EXPECT_LT((kept->axis.direction - c.axis.direction).norm(), 1e-9);
  EXPECT_LT((kept->axis.point - c.axis.point).norm(), 1e-6);
  EXPECT_EQ(kept->viewNames, c.viewNames);
  // Written out for a capture to read.
  writeTurntableCalibration(loaded.at(o.id), folder_ / "out" / "t.yml");
  EXPECT_LT((scan::loadTurntableCalibration(folder_ / "out" / "t.yml").axis.direction - c.axis.direction).norm(), 1e-9);
  // A capture made on it is derived from it.
  stack.push(addCustomer(project, "Ann Example", Consent{"2026-12-14", "capture"}));
  const std::string customer = project.objects().back().id;
  stack.push(addCapture(project, test::captureFolder(folder_), customer, o.id));
  EXPECT_EQ(project.objects().back().provenance.sources, (std::vector<std::string>{customer, o.id}));
}

TEST_F(TurntableCalibration, WhatCannotBeOneIsAClearError) {
  // A camera's calibration is not a turntable's.
  Project project;
  try {
    (void)addTurntableCalibration(project, input_.camera);
    FAIL() << "a camera's calibration was taken for a turntable's";
  } catch (const Error& e) {
    std::printf("a camera's file as a turntable's: %s\n", e.what());
  }
  EXPECT_THROW((void)writeTurntableCalibration(ProjectObject{}, folder_ / "x.yml"), InvalidInput);
  // One image: no turn to find.
  input_.images.resize(1);
  try {
    (void)calibrateTurntable(input_);
    FAIL() << "one image calibrated a turntable";
  } catch (const InvalidInput& e) {
    std::printf("one image: %s\n", e.what());
  }
}

}  // namespace
}  // namespace sartor::core
