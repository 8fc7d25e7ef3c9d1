// The document: every command undoes exactly and redoes exactly; a change marks what was
// derived from it stale and recompute takes the stale objects in dependency order; the
// capture workflow's steps follow the document; a customer's deletion removes all of theirs.
#include <gtest/gtest.h>

#include <fstream>

#include "../geom/analytic_shapes.hpp"
#include "sample_project.hpp"
#include "sartor/core/customer_data.hpp"
#include "sartor/core/derivation.hpp"
#include "sartor/core/pattern_operations.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/project_json.hpp"
#include "sartor/core/recompute.hpp"
#include "sartor/core/workflow.hpp"
#include "sartor/core/zip_archive.hpp"
#include "sartor/geom/error.hpp"

namespace fs = std::filesystem;
using namespace sartor;
using namespace sartor::core;

namespace {

// The whole document as text: any difference in any field shows.
std::string dump(const Project& p) { return projectJson(p).dump(1); }

// The newest object of `kind`, or the one `back` before it.
const ProjectObject& last(const Project& p, ObjectKind kind, size_t back = 0) {
  const auto all = p.ofKind(kind);
  return *all[all.size() - 1 - back];
}

class Document : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = test::freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name()); }

  // Pushes the command, then checks that undo gives back exactly the document before it and
  // redo exactly the one after, and leaves it done.
  void pushAndCheckUndo(std::unique_ptr<Command> command) {
    const Project before = project_;
    const std::string text = command->text();
    stack_.push(std::move(command));
    const Project after = project_;
    EXPECT_FALSE(after == before) << text << " changed nothing";
    stack_.undo();
    EXPECT_TRUE(project_ == before) << "undo of '" << text << "' did not restore the document";
    EXPECT_EQ(dump(project_), dump(before)) << text;
    stack_.redo();
    EXPECT_TRUE(project_ == after) << "redo of '" << text << "' did not give the document it made";
    ++checked_;
  }

  fs::path folder_;
  Project project_;
  UndoStack stack_{project_};
  int checked_ = 0;
};

TEST_F(Document, UndoOfEveryCommandRestoresTheDocumentExactly) {
  pushAndCheckUndo(addCustomer(project_, "Ann Example"));
  const std::string customer = project_.objects().back().id;
  pushAndCheckUndo(setConsent(project_, customer, Consent{"2026-12-14", "capture and keep body measurements"}));
  pushAndCheckUndo(addCalibration(project_, test::calibrationFile(folder_)));
  const std::string calibration = project_.objects().back().id;
  pushAndCheckUndo(addCapture(project_, test::captureFolder(folder_), customer, calibration));
  BodyImportOptions import;
  import.customer = customer;
  pushAndCheckUndo(importBody(project_, test::mannequinFile(folder_), import));
  const std::string body = last(project_, ObjectKind::Body).id;
  const std::string landmarks = last(project_, ObjectKind::LandmarkSet).id;
  const std::string measurements = last(project_, ObjectKind::MeasurementSet).id;
  pushAndCheckUndo(renameObject(project_, body, "Ann, December"));
  pushAndCheckUndo(overrideMeasurement(project_, measurements, "waist_girth", 702.5));
  pushAndCheckUndo(overrideMeasurement(project_, measurements, "waist_girth", std::nullopt));
  pushAndCheckUndo(moveLandmark(project_, landmarks, "cervicale", project_.at(landmarks).as<Landmarks>()->set.found.at("cervicale").position +
                                                                   Eigen::Vector3d(0, 6, -2)));
  pushAndCheckUndo(addMannequin(project_, {geom::Sex::Female, measurements, 0.0, {}}));
  pushAndCheckUndo(draftPattern(project_, measurements, geom::pattern::Block::Skirt));
  const std::string pattern = last(project_, ObjectKind::Pattern).id;
  geom::pattern::DraftingOptions wider;
  wider.easeMm["hip_girth"] = 45.0;
  pushAndCheckUndo(setDraftingOptions(project_, pattern, wider));
  const geom::pattern::Piece& front = *patternOf(project_.at(pattern)).findPiece("front");
  pushAndCheckUndo(movePatternCorner(project_, pattern, "front", 1, front.edge(1).start() + Eigen::Vector2d(3.0, -2.0)));
  ASSERT_FALSE(patternOf(project_.at(pattern)).findPiece("front")->notches.empty());
  pushAndCheckUndo(moveNotch(project_, pattern, "front", 0, patternOf(project_.at(pattern)).findPiece("front")->notches[0].positionMm + 5.0));
  pushAndCheckUndo(overrideMeasurement(project_, measurements, "hip_girth", 1010.0));  // the mannequin and the pattern go stale
  pushAndCheckUndo(recompute(project_));
  pushAndCheckUndo(removeObjects(project_, {last(project_, ObjectKind::Body).id}));
  pushAndCheckUndo(setConsent(project_, customer, std::nullopt));
  pushAndCheckUndo(deleteCustomer(project_, customer));
  EXPECT_EQ(checked_, 19);
  // And all the way back: the empty document.
  while (stack_.canUndo()) stack_.undo();
  EXPECT_TRUE(project_ == Project{});
}

TEST_F(Document, AChangeMakesWhatWasDerivedFromItStaleAndRecomputeTakesItInOrder) {
  test::buildSampleProject(project_, stack_, folder_);
  const std::string measurements = last(project_, ObjectKind::MeasurementSet).id;
  // A mannequin fitted to the customer's measurements (small request: fast).
  stack_.push(addMannequin(project_, {geom::Sex::Female, measurements, 0.0, "Ann's mannequin"}));
  const std::string mannequin = last(project_, ObjectKind::Body).id;
  const std::string mannequinLandmarks = last(project_, ObjectKind::LandmarkSet).id;
  const std::string mannequinMeasurements = last(project_, ObjectKind::MeasurementSet).id;
  EXPECT_TRUE(recomputeOrder(project_).empty());

  // An override of the waist: the mannequin fitted to it, and what was taken of it, go stale.
  const double waist = *project_.at(measurements).as<Measurements>()->valueMm("waist_girth");
  stack_.push(overrideMeasurement(project_, measurements, "waist_girth", waist + 40.0));
  EXPECT_EQ(recomputeOrder(project_), (std::vector<std::string>{mannequin, mannequinLandmarks, mannequinMeasurements}));
  EXPECT_FALSE(project_.at(measurements).stale);  // an override is the user's value, not stale

  RecomputeReport report;
  stack_.push(recompute(project_, &report));
  EXPECT_EQ(report.recomputed, (std::vector<std::string>{mannequin, mannequinLandmarks, mannequinMeasurements}));
  EXPECT_TRUE(recomputeOrder(project_).empty());
  // The new mannequin has the waist asked (within the fit's 2 mm).
  const double fitted = *project_.at(mannequinMeasurements).as<Measurements>()->computed.valueMm("waist_girth");
  std::printf("waist asked %.1f mm, the recomputed mannequin's %.1f mm (error %+.2f mm)\n", waist + 40.0, fitted, fitted - waist - 40.0);
  EXPECT_NEAR(fitted, waist + 40.0, 2.0);

  // A landmark moved by hand: what was taken from it is taken again at once (the shoulder
  // width between the acromions as moved: the closed form), nothing goes stale, and a
  // recompute keeps the landmark where it was put and the measurement taken from it.
  const auto shoulder = [&] { return project_.at(mannequinMeasurements).as<Measurements>()->computed.values.at("shoulder_width").valueMm; };
  const auto& found = project_.at(mannequinLandmarks).as<Landmarks>()->set.found;
  const Eigen::Vector3d moved = found.at("acromion_left").position + Eigen::Vector3d(7, -3, 0);
  const Eigen::Vector3d right = found.at("acromion_right").position;
  stack_.push(moveLandmark(project_, mannequinLandmarks, "acromion_left", moved));
  EXPECT_NEAR(shoulder(), std::abs(moved.x() - right.x()), 1e-9);
  EXPECT_TRUE(recomputeOrder(project_).empty());
  stack_.push(overrideMeasurement(project_, measurements, "waist_girth", waist + 30.0));
  stack_.push(recompute(project_));
  EXPECT_EQ(project_.at(mannequinLandmarks).as<Landmarks>()->set.found.at("acromion_left").position, moved);
  EXPECT_NEAR(shoulder(), std::abs(moved.x() - project_.at(mannequinLandmarks).as<Landmarks>()->set.found.at("acromion_right").position.x()), 1e-9);
}

// Moving a landmark re-takes the measurements from it against independent truths: a height
// rises by the landmark's rise; a girth taken at the hip's level is the engine's hip girth.
TEST_F(Document, AMovedLandmarkRetakesWhatWasMeasuredFromIt) {
  test::buildSampleProject(project_, stack_, folder_);
  const std::string landmarks = last(project_, ObjectKind::LandmarkSet).id, set = last(project_, ObjectKind::MeasurementSet).id;
  const auto value = [&](const char* key) { return project_.at(set).as<Measurements>()->computed.values.at(key).valueMm; };
  const auto position = [&](const char* name) { return project_.at(landmarks).as<Landmarks>()->set.found.at(name).position; };
  const double cervicale = value("cervicale_height"), hip = value("hip_girth");
  stack_.push(moveLandmark(project_, landmarks, "cervicale", position("cervicale") + Eigen::Vector3d(0, 12.5, 0)));
  std::printf("cervicale raised 12.5 mm: cervicale height %+.6f mm\n", value("cervicale_height") - cervicale);
  EXPECT_NEAR(value("cervicale_height") - cervicale, 12.5, 1e-9);
  const double hipY = position("hip_back").y();
  for (const char* side : {"waist_side_left", "waist_side_right"}) {
    Eigen::Vector3d p = position(side);
    p.y() = hipY;
    stack_.push(moveLandmark(project_, landmarks, side, p));
  }
  std::printf("waist landmarks moved to the hip's level: waist girth %.2f mm, the engine's hip girth %.2f mm (%+.3f)\n", value("waist_girth"), hip,
              value("waist_girth") - hip);
  EXPECT_NEAR(value("waist_girth"), hip, 0.5);
  // Undo puts the measurements back as they were.
  stack_.undo(), stack_.undo(), stack_.undo();
  EXPECT_EQ(value("cervicale_height"), cervicale);
}

TEST_F(Document, RecomputeOrderFollowsProvenanceNotTheListAndRefusesACircle) {
  // A diamond listed backwards: d from b and c, b and c from a.
  Project p;
  const auto object = [&](const std::string& id, std::vector<std::string> sources) {
    ProjectObject o;
    o.id = id, o.name = id, o.stale = true;
    o.provenance.sources = std::move(sources);
    o.data = Customer{};
    return o;
  };
  p.insert(object("d", {"b", "c"}));
  p.insert(object("c", {"a"}));
  p.insert(object("b", {"a"}));
  p.insert(object("a", {}));
  EXPECT_EQ(recomputeOrder(p), (std::vector<std::string>{"a", "c", "b", "d"}));
  ProjectObject a = p.at("a");
  a.provenance.sources = {"d"};
  p.replace(a);
  EXPECT_THROW((void)recomputeOrder(p), InvalidInput);
}

TEST_F(Document, AFailedRecomputeIsKeptOnItsObjectAndWhatDerivesFromItStaysStale) {
  test::buildSampleProject(project_, stack_, folder_);
  // The capture (random depths) reconstructed: the reconstruction fails, with a reason.
  const std::string capture = last(project_, ObjectKind::CaptureSession).id;
  ProjectObject body;
  body.id = "body-broken", body.name = "from noise", body.stale = true;
  body.provenance = {operation::kReconstruct, {capture}, nlohmann::json::object()};
  body.data = Body{};
  ProjectObject landmarks;
  landmarks.id = "landmarks-of-broken", landmarks.stale = true;
  landmarks.provenance = {operation::kFindLandmarks, {"body-broken"}, nlohmann::json::object()};
  landmarks.data = Landmarks{};
  stack_.push(addObjects(project_, {body, landmarks}, "add"));
  RecomputeReport report;
  stack_.push(recompute(project_, &report));
  ASSERT_EQ(report.failed.count("body-broken"), 1u);
  std::printf("the reconstruction of noise failed: %s\n", report.failed.at("body-broken").c_str());
  EXPECT_EQ(report.skipped, std::vector<std::string>{"landmarks-of-broken"});
  EXPECT_TRUE(project_.at("body-broken").stale);
  EXPECT_TRUE(project_.at("body-broken").error.has_value());
  const Workflow w = captureWorkflow(project_, project_.ofKind(ObjectKind::Customer).front()->id);
  EXPECT_EQ(w.steps[3].state, StepState::Failed);
}

TEST_F(Document, TheCaptureWorkflowFollowsTheDocument) {
  stack_.push(addCustomer(project_, "Ann Example"));
  const std::string customer = project_.objects().back().id;
  const auto states = [&] {
    std::vector<StepState> s;
    for (const WorkflowStep& step : captureWorkflow(project_, customer).steps) s.push_back(step.state);
    return s;
  };
  using S = StepState;
  EXPECT_EQ(states(), (std::vector<S>{S::NotStarted, S::NotStarted, S::NotStarted, S::NotStarted, S::NotStarted, S::NotStarted}));
  // No capture without consent.
  const fs::path session = test::captureFolder(folder_);
  EXPECT_THROW((void)addCapture(project_, session, customer), InvalidInput);
  stack_.push(setConsent(project_, customer, Consent{"2026-12-14", "capture"}));
  stack_.push(addCalibration(project_, test::calibrationFile(folder_)));
  EXPECT_EQ(captureWorkflow(project_, customer).next()->name, "capture");
  stack_.push(addCapture(project_, session, customer, project_.objects().back().id));
  EXPECT_EQ(states(), (std::vector<S>{S::Done, S::Done, S::Done, S::NotStarted, S::NotStarted, S::NotStarted}));
  // The reconstruction step stands in for a real one here: the body imported, derived from the capture.
  auto body = importBody(project_, test::mannequinFile(folder_), {});
  stack_.push(std::move(body));
  ProjectObject b = last(project_, ObjectKind::Body);
  b.provenance = {operation::kReconstruct, {last(project_, ObjectKind::CaptureSession).id}, nlohmann::json::object()};
  stack_.push(ObjectsEdit::make("as if reconstructed", project_, [&](Project& p) { p.replace(b); }));
  EXPECT_EQ(states(), (std::vector<S>{S::Done, S::Done, S::Done, S::Done, S::Done, S::Done}));
  EXPECT_EQ(captureWorkflow(project_, customer).next(), nullptr);
  // A landmark moved: what was taken from it follows at once; what derives from the
  // measurements goes stale.
  const std::string set = last(project_, ObjectKind::MeasurementSet).id;
  stack_.push(addMannequin(project_, {geom::Sex::Female, set, 0.0, {}}));
  stack_.push(moveLandmark(project_, last(project_, ObjectKind::LandmarkSet, 1).id, "crotch", Eigen::Vector3d(0, 760, 0)));
  EXPECT_EQ(states().back(), S::Done);
  EXPECT_TRUE(project_.at(last(project_, ObjectKind::Body).id).stale);
}

TEST_F(Document, DeletingACustomerRemovesAllOfTheirsFromTheProjectAndItsBackup) {
  test::buildSampleProject(project_, stack_, folder_);
  // Another customer's body stays.
  stack_.push(addCustomer(project_, "Bea Other"));
  BodyImportOptions other;
  other.customer = project_.objects().back().id;
  stack_.push(importBody(project_, test::mannequinFile(folder_), other));
  const fs::path file = folder_ / "P.sartor";
  saveProject(project_, file);
  saveProject(project_, file);  // the backup holds Ann too
  ASSERT_TRUE(fs::exists(backupPathOf(file)));

  const std::string ann = project_.findByName(ObjectKind::Customer, "Ann Example")->id;
  // Her data first, in one folder.
  const fs::path exported = folder_ / "ann";
  const auto written = exportCustomerData(project_, ann, exported);
  EXPECT_TRUE(fs::exists(exported / "customer.json"));
  const nlohmann::json theirs = nlohmann::json::parse(std::ifstream(exported / "customer.json"));
  EXPECT_EQ(theirs["objects"].size(), 5u);  // customer, capture, body, landmarks, measurements (the calibration is the store's)
  size_t frames = 0;
  for (const auto& f : written) frames += f.extension() == ".png";
  EXPECT_EQ(frames, 2u);
  EXPECT_THROW((void)exportCustomerData(project_, ann, exported), FileError);  // never over what is there

  stack_.push(deleteCustomer(project_, ann));
  for (const ProjectObject& o : project_.objects()) {
    const ProjectObject* c = project_.customerOf(o.id);
    EXPECT_TRUE(!c || c->name == "Bea Other") << o.id << " is still Ann's";
  }
  EXPECT_EQ(project_.ofKind(ObjectKind::CaptureSession).size(), 0u);
  EXPECT_EQ(project_.ofKind(ObjectKind::Body).size(), 1u);
  EXPECT_EQ(project_.ofKind(ObjectKind::Calibration).size(), 1u);
  const SaveReport r = saveProject(project_, file);
  EXPECT_TRUE(r.historyPurged);
  EXPECT_FALSE(fs::exists(backupPathOf(file)));
  const std::string json = ZipReader(file).read("project.json");
  EXPECT_EQ(json.find("Ann Example"), std::string::npos);
  EXPECT_NE(json.find("Bea Other"), std::string::npos);
}

TEST_F(Document, ImportRefusesWhatIsNotABodyAndChangesNothing) {
  const geom::TriangleMesh cube = sartor::testing::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(400.0));
  geom::writeMesh(folder_ / "cube.ply", cube);
  const Project before = project_;
  try {
    (void)importBody(project_, folder_ / "cube.ply", {});
    ADD_FAILURE() << "a cube was imported as a body";
  } catch (const InvalidInput& e) {
    std::printf("cube: %s\n", e.what());
  }
  EXPECT_TRUE(project_ == before);
}

}  // namespace
