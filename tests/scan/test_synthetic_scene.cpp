// The synthetic sensor's scene as a file (what the OpenNI2 driver renders): its keys, its
// defaults, and the errors that name the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sartor/geom/error.hpp"
#include "sartor/scan/synthetic_scene.hpp"

namespace fs = std::filesystem;
using namespace sartor::scan;

namespace {

fs::path writeScene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "synthetic_scene";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST(SyntheticScene, DefaultsToTheStandardWomanStandingStill1500mmAway) {
  const SyntheticScene scene;
  EXPECT_TRUE(scene.mesh.empty());
  EXPECT_EQ(scene.turntableSteps, 1);
  const Eigen::Isometry3d pose = scene.sensorPose();
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(0, 1000, 1500)));
  EXPECT_TRUE((pose.linear().col(2)).isApprox(Eigen::Vector3d(0, 0, -1)));  // looking at the body's front
  const SyntheticSourceOptions o = scene.sourceOptions();
  EXPECT_EQ(o.name, "0");
  EXPECT_TRUE(o.loop);
  EXPECT_EQ(o.sensor.model.seed, 1u);
}

TEST(SyntheticScene, ReadsEveryKeyWithCommentsAndAMeshBesideTheFile) {
  const fs::path file = writeScene("full.txt",
                                   "# a turntable capture\n"
                                   "mesh = body.ply   # beside this file\n"
                                   "mesh_units = m\n"
                                   "turntable_steps = 8\n"
                                   "frames_per_view = 3\n"
                                   "distance_mm = 2000\n"
                                   "height_mm = 900\n"
                                   "seed = 42\n"
                                   "\n"
                                   "disconnect_after_frames = 10\n");
  const SyntheticScene s = readSyntheticScene(file);
  EXPECT_EQ(s.mesh, file.parent_path() / "body.ply");
  EXPECT_EQ(s.meshUnits, sartor::geom::LengthUnit::Metre);
  EXPECT_EQ(s.turntableSteps, 8);
  EXPECT_EQ(s.framesPerView, 3);
  EXPECT_DOUBLE_EQ(s.distance, 2000.0);
  EXPECT_DOUBLE_EQ(s.height, 900.0);
  EXPECT_EQ(s.seed, 42u);
  ASSERT_TRUE(s.disconnectAfterFrames);
  EXPECT_EQ(*s.disconnectAfterFrames, 10);
  EXPECT_EQ(s.sourceOptions().turntable.steps, 8);
  EXPECT_EQ(s.sourceOptions().sensor.model.seed, 42u);
}

TEST(SyntheticScene, ErrorsNameTheFileLineAndKey) {
  const auto message = [](const fs::path& file) {
    try {
      (void)readSyntheticScene(file);
    } catch (const sartor::FileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const fs::path unknown = writeScene("unknown.txt", "seed = 1\nturntable = 8\n");
  EXPECT_NE(message(unknown).find(unknown.string() + ":2: unknown key 'turntable'"), std::string::npos) << message(unknown);
  const fs::path steps = writeScene("steps.txt", "turntable_steps = 0\n");
  EXPECT_NE(message(steps).find(":1 turntable_steps: '0' is not a number from 1"), std::string::npos) << message(steps);
  const fs::path text = writeScene("text.txt", "distance_mm = far\n");
  EXPECT_NE(message(text).find("'far'"), std::string::npos) << message(text);
  const fs::path fraction = writeScene("fraction.txt", "frames_per_view = 1.5\n");
  EXPECT_NE(message(fraction).find("not a whole number"), std::string::npos) << message(fraction);
  const fs::path noEquals = writeScene("noequals.txt", "mesh body.ply\n");
  EXPECT_NE(message(noEquals).find("expected 'key = value'"), std::string::npos) << message(noEquals);
  EXPECT_NE(message("/nonexistent/scene.txt").find("cannot be read"), std::string::npos);
}
