// The headless demo writes the sample body and a report that agree with each other.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sartor/core/demo.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"

namespace fs = std::filesystem;

TEST(Demo, WritesTheSampleBodyAndAReportThatAgree) {
  const fs::path folder = fs::path(SARTOR_TEST_OUTPUT_DIR) / "demo";
  fs::remove_all(folder);
  std::vector<double> progress;
  const auto report = sartor::core::runDemo(folder, {}, sartor::geom::Progress([&](double f, std::string_view) {
                                              progress.push_back(f);
                                              return true;
                                            }));
  ASSERT_EQ(report.outputs.size(), 6u);
  EXPECT_GT(report.nSections, 25);
  for (const auto& o : report.outputs) EXPECT_TRUE(fs::is_regular_file(o.path)) << o.path;
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);

  const auto glb = sartor::geom::readMesh(folder / "body.glb");
  const auto off = sartor::geom::readMesh(folder / "body.off");
  EXPECT_EQ(glb.mesh.nFaces(), report.nFaces);
  EXPECT_EQ(off.mesh.nVertices(), report.nVertices);
  EXPECT_NEAR(sartor::geom::boundingBox(off.mesh).sizes().y(), report.statureMm, 1e-9);

  std::ifstream in(folder / "report.json");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["body"]["faces"].get<long long>(), report.nFaces);
  EXPECT_NEAR(json["body"]["stature_mm"].get<double>(), 1626.0, 1e-6);  // the ANSUR II female median
  // The scan's sections stand at the body's heights, the same number up to the crown.
  std::ifstream bodySections(folder / "sections.json"), scanSections(folder / "scan_sections.json");
  const auto a = nlohmann::json::parse(bodySections), b = nlohmann::json::parse(scanSections);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(json["scan"]["views"], 24);
  EXPECT_NEAR(json["scan"]["stature_mm"].get<double>(), report.statureMm, 10.0);
}

TEST(Demo, CancelStopsTheWork) {
  const fs::path folder = fs::path(SARTOR_TEST_OUTPUT_DIR) / "demo_cancelled";
  fs::remove_all(folder);
  const sartor::geom::Progress cancelAtOnce([](double, std::string_view) { return false; });
  EXPECT_THROW((void)sartor::core::runDemo(folder, {}, cancelAtOnce), sartor::Cancelled);
  EXPECT_FALSE(fs::exists(folder / "report.json"));
}

TEST(Demo, AnUnwritableFolderIsAClearError) {
  const fs::path file = fs::path(SARTOR_TEST_OUTPUT_DIR) / "a_file";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "x";
  EXPECT_THROW((void)sartor::core::runDemo(file / "sub", {.scan = false}), sartor::Error);
}
