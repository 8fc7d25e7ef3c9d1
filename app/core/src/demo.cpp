#include "sartor/core/demo.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "sartor/core/build_info.hpp"
#include "sartor/core/capture.hpp"
#include "sartor/core/pattern_export.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/edits.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/project_operations.hpp"
#include "sartor/core/section_measurement.hpp"
#include "sartor/geom/body_measurement.hpp"
#include "sartor/scan/capture_session.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/reconstruction.hpp"
#include "sartor/scan/synthetic_capture.hpp"

namespace sartor::core {

namespace {

// Horizontal sections of `body` every 50 mm from 100 mm up, with their girths, as JSON.
nlohmann::json sectionsOf(const geom::TriangleMesh& body, double stature, int& count) {
  nlohmann::json sections = nlohmann::json::array();
  for (double height = 100.0; height < stature; height += 50.0) {
    nlohmann::json level = toJson(measureSection(body, geom::Plane::horizontal(height)));
    level["height_mm"] = height;
    sections.push_back(std::move(level));
    ++count;
  }
  return sections;
}

void writeJson(const std::filesystem::path& path, const nlohmann::json& json) {
  geom::writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    out << json.dump(2) << '\n';
    if (!out.flush()) throw FileError(path.string() + ": writing failed");
  });
}

}  // namespace

DemoReport runDemo(const std::filesystem::path& folder, const DemoOptions& options, const geom::Progress& progress) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw FileError(folder.string() + ": cannot create the output folder: " + ec.message());

  DemoReport report;
  report.folder = std::filesystem::absolute(folder);
  progress.report(0.0, "building the standard mannequin");
  const geom::TriangleMesh body = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
  report.statureMm = geom::boundingBox(body).sizes().y();
  report.nVertices = body.nVertices();
  report.nFaces = body.nFaces();
  report.surfaceAreaMm2 = geom::surfaceArea(body);

  progress.report(0.2, "writing the body");
  const auto glb = report.folder / "body.glb";
  geom::writeMesh(glb, body);
  report.outputs.push_back({glb, "the standard mannequin (female, ANSUR II medians), glTF binary (metres, +Y up)"});
  const auto off = report.folder / "body.off";
  geom::writeMesh(off, body);
  report.outputs.push_back({off, "the standard mannequin, OFF (millimetres, +Y up, facing +Z)"});

  progress.report(0.3, "measuring sections");
  const auto sectionsPath = report.folder / "sections.json";
  writeJson(sectionsPath, sectionsOf(body, report.statureMm, report.nSections));
  report.outputs.push_back({sectionsPath, "horizontal sections every 50 mm with their girths by every method"});

  Project project;
  UndoStack edits(project);
  edits.push(addCustomer(project, "Demo customer", Consent{nowIso8601().substr(0, 10), "synthetic demo data"}));
  const std::string customer = project.objects().back().id;
  progress.report(0.32, "measuring the standard mannequin");
  const geom::BodyMeasurement measured = geom::measureBody(body);
  ProjectObject mannequin;
  mannequin.name = "Standard mannequin (female)";
  mannequin.provenance = {operation::kMannequin, {}, {{"sex", "female"}, {"edge_mm", 0.0}}};
  mannequin.data = Body{BodyKind::Mannequin, std::make_shared<const geom::TriangleMesh>(body)};
  edits.push(ObjectsEdit::make("Add the standard mannequin", project, [&](Project& p) {
    mannequin.id = p.newId(ObjectKind::Body), mannequin.created = nowIso8601();
    ProjectObject landmarks = landmarksObject(p, mannequin, measured);
    ProjectObject measurements = measurementsObject(p, mannequin, landmarks, measured);
    p.insert(mannequin), p.insert(std::move(landmarks)), p.insert(std::move(measurements));
  }));
  // The pattern maker's first step: the close-fitting bodice drafted from the mannequin's
  // measurements, kept in the project and written for cutting and for printing at 1:1.
  progress.report(0.325, "drafting the bodice block");
  edits.push(draftPattern(project, project.ofKind(ObjectKind::MeasurementSet).back()->id, geom::pattern::Block::Bodice, {}, "Bodice block"));
  const geom::pattern::GradedPattern bodice = geom::pattern::singleSize(patternOf(project.objects().back()), "base");
  const auto dxfPath = report.folder / "bodice.dxf", pdfPath = report.folder / "bodice.pdf";
  (void)exportPattern(bodice, dxfPath, PatternFormat::DxfAama);
  report.outputs.push_back({dxfPath, "the bodice block drafted from the mannequin's measurements, DXF-AAMA for cutting-room CAD (mm)"});
  const PatternExport printed = exportPattern(bodice, pdfPath, PatternFormat::Pdf);
  report.outputs.push_back({pdfPath, "the bodice block tiled on " + std::to_string(printed.pages) + " A4 sheets at 1:1, with a 10 cm test square"});
  if (options.scan) {
    // The body standing on a turntable before a column of two synthetic sensors 1.5 m away,
    // and the views fused back into a body.
    const auto start = std::chrono::steady_clock::now();
    const auto sessionFolder = report.folder / "capture";
    std::filesystem::remove_all(sessionFolder);
    CaptureOptions capture;
    capture.subject = std::make_shared<const geom::TriangleMesh>(body);
    const scan::CaptureSession session = captureSession(capture, sessionFolder, progress.subRange(0.33, 0.4));
    report.outputs.push_back({sessionFolder, "the turntable capture: session.json and its 16-bit PNG depth frames"});
    edits.push(addCapture(project, sessionFolder, customer, std::nullopt, "Turntable capture"));
    edits.push(reconstructCapture(project, project.objects().back().id, nlohmann::json::object(), progress.subRange(0.4, 0.75)));
    const auto& bodies = project.ofKind(ObjectKind::Body);
    const geom::TriangleMesh& reconstructed = *bodyOf(*bodies.back()).mesh;
    const auto scanPath = report.folder / "scan.ply";
    geom::writeMesh(scanPath, reconstructed);
    report.outputs.push_back({scanPath, "the body reconstructed from 24 synthetic turntable views by two sensors (TSDF), PLY (millimetres)"});
    report.scan.made = true, report.scan.views = capture.turntableSteps, report.scan.frames = static_cast<int>(session.nFrames()), report.scan.nFaces = reconstructed.nFaces();
    report.scan.statureMm = geom::boundingBox(reconstructed).max().y();
    progress.report(0.75, "measuring the scan's sections");
    int count = 0;
    const auto scanSections = report.folder / "scan_sections.json";
    writeJson(scanSections, sectionsOf(reconstructed, report.scan.statureMm, count));
    report.outputs.push_back({scanSections, "the reconstruction's sections at the same heights, to compare with sections.json"});
    report.scan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  const auto projectPath = report.folder / "demo.sartor";
  saveProject(project, projectPath);
  report.outputs.push_back({projectPath, std::string("the demo project: a customer and the standard mannequin") +
                                             (options.scan ? ", the capture and the body reconstructed from it" : "") +
                                             ", each body with its landmarks and measurements, and the bodice block drafted from the mannequin's"});

  progress.report(0.9, "writing the report");
  nlohmann::json json;
  json["sartor"] = build::version;
  json["body"] = {{"stature_mm", report.statureMm},
                  {"vertices", report.nVertices},
                  {"faces", report.nFaces},
                  {"surface_area_mm2", report.surfaceAreaMm2}};
  for (const DemoOutput& o : report.outputs) json["outputs"].push_back({{"path", o.path.string()}, {"description", o.description}});
  if (report.scan.made) {
    json["scan"] = {{"views", report.scan.views}, {"frames", report.scan.frames}, {"faces", report.scan.nFaces}, {"stature_mm", report.scan.statureMm}, {"seconds", report.scan.seconds}};
  }
  const auto reportPath = report.folder / "report.json";
  writeJson(reportPath, json);
  report.outputs.push_back({reportPath, "what the demo did, as JSON"});
  progress.report(1.0, "done");
  return report;
}

}  // namespace sartor::core
