// The headless demo writes the sample body and a report that agree with each other.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sartor/core/demo.hpp"
#include "sartor/core/pattern_export.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/workflow.hpp"
#include "sartor/geom/body_measurement.hpp"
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
  ASSERT_EQ(report.outputs.size(), 10u);
  EXPECT_GT(report.nSections, 25);
  for (const auto& o : report.outputs) EXPECT_TRUE(fs::is_regular_file(o.path) || fs::is_directory(o.path)) << o.path;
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

  // The demo project: the customer, the mannequin and the scan, each body measured as the
  // engine measures the files the demo wrote beside it, the capture its session folder.
  const sartor::core::Project project = sartor::core::loadProject(folder / "demo.sartor");
  using sartor::core::ObjectKind;
  ASSERT_EQ(project.ofKind(ObjectKind::Customer).size(), 1u);
  ASSERT_EQ(project.ofKind(ObjectKind::Body).size(), 2u);
  ASSERT_EQ(project.ofKind(ObjectKind::MeasurementSet).size(), 2u);
  const auto* capture = project.ofKind(ObjectKind::CaptureSession).front()->as<sartor::core::CaptureSession>();
  EXPECT_EQ(capture->frames, 48);
  EXPECT_TRUE(capture->files.count("session.json"));
  const char* files[] = {"body.off", "scan.ply"};
  for (int i = 0; i < 2; ++i) {
    const auto& set = project.ofKind(ObjectKind::MeasurementSet)[static_cast<size_t>(i)]->as<sartor::core::Measurements>()->computed;
    const auto measured = sartor::geom::measureBody(sartor::geom::readMesh(folder / files[i]).mesh).measurements;
    EXPECT_EQ(set.values.size(), measured.values.size()) << files[i];
    for (const auto& [key, m] : measured.values) EXPECT_NEAR(set.valueMm(key).value_or(-1.0), m.valueMm, 1e-6) << files[i] << " " << key;
  }
  const auto workflow = sartor::core::captureWorkflow(project, project.ofKind(ObjectKind::Customer).front()->id);
  for (size_t s = 0; s < workflow.steps.size(); ++s) EXPECT_EQ(workflow.steps[s].state, sartor::core::StepState::Done) << workflow.steps[s].name;
  // The bodice block drafted from the mannequin's measurements, and its DXF read back.
  ASSERT_EQ(project.ofKind(ObjectKind::Pattern).size(), 1u);
  const auto& bodice = sartor::core::patternOf(*project.ofKind(ObjectKind::Pattern).front());
  const double bust = *project.ofKind(ObjectKind::MeasurementSet).front()->as<sartor::core::Measurements>()->valueMm("bust_girth");
  EXPECT_DOUBLE_EQ(std::stod(bodice.metadata.at("measurement.bust_girth")), bust);
  const auto dxf = sartor::core::readPatternFile(folder / "bodice.dxf");
  ASSERT_EQ(dxf.base().pieces.size(), bodice.pieces.size());
  for (const auto& piece : bodice.pieces) {
    const auto* back = dxf.base().findPiece(piece.id());
    ASSERT_TRUE(back) << piece.id();
    EXPECT_NEAR(back->area(), piece.area(), 1e-3 * piece.area()) << piece.id();  // its curves come back as polylines within 0.005 mm
  }
  EXPECT_GT(fs::file_size(folder / "bodice.pdf"), 1000u);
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
