#include "sartor/core/workflow.hpp"

#include <algorithm>

#include "sartor/core/capture.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

WorkflowStep stepOf(std::string name, std::string label, const ProjectObject* o, std::string missing) {
  WorkflowStep s{std::move(name), std::move(label), StepState::NotStarted, {}, {}};
  if (!o) {
    s.detail = std::move(missing);
    return s;
  }
  s.objects.push_back(o->id);
  s.state = o->error ? StepState::Failed : o->stale ? StepState::Stale : StepState::Done;
  if (o->error) s.detail = *o->error;
  return s;
}

}  // namespace

std::string_view toString(StepState state) {
  switch (state) {
    case StepState::NotStarted: return "not started";
    case StepState::Done: return "done";
    case StepState::Stale: return "stale";
    case StepState::Failed: return "failed";
  }
  return "?";
}

const WorkflowStep* Workflow::next() const {
  for (const WorkflowStep& s : steps) {
    if (s.state != StepState::Done) return &s;
  }
  return nullptr;
}

Workflow captureWorkflow(const Project& project, const std::string& customerId) {
  const ProjectObject& customer = project.at(customerId);
  if (customer.kind() != ObjectKind::Customer) throw InvalidInput("'" + customerId + "' is not a customer");
  Workflow w{"capture", {}};
  WorkflowStep first{"customer", "Customer and consent", StepState::Done, {customer.id}, {}};
  if (!customer.as<Customer>()->consent) first.state = StepState::NotStarted, first.detail = "no consent recorded";
  w.steps.push_back(first);

  const ProjectObject* capture = project.newestDerivedFrom(ObjectKind::CaptureSession, customer.id);
  // The calibration the capture used, or before a capture the newest in the project.
  const ProjectObject* calibration = nullptr;
  if (capture) {
    for (const std::string& s : capture->provenance.sources) {
      if (const ProjectObject* o = project.find(s); o && o->kind() == ObjectKind::Calibration) calibration = o;
    }
  }
  if (!calibration && !project.ofKind(ObjectKind::Calibration).empty()) calibration = project.ofKind(ObjectKind::Calibration).back();
  WorkflowStep calibrate = stepOf("calibration", "Calibrate the camera", calibration, "no calibration in the project");
  // The synthetic turntable's poses are exact: its capture needs no calibration.
  if (!calibration && capture && capture->provenance.parameters.value("sensor_uri", "") == kSyntheticTurntableUri) {
    calibrate.state = StepState::Done, calibrate.detail = "the synthetic turntable's poses are exact";
  }
  w.steps.push_back(calibrate);
  w.steps.push_back(stepOf("capture", "Capture the customer", capture, "no capture of this customer"));
  const ProjectObject* body = capture ? project.newestDerivedFrom(ObjectKind::Body, capture->id) : nullptr;
  w.steps.push_back(stepOf("reconstruction", "Reconstruct the body", body, capture ? "the capture is not reconstructed" : "needs a capture"));
  const ProjectObject* landmarks = body ? project.newestDerivedFrom(ObjectKind::LandmarkSet, body->id) : nullptr;
  w.steps.push_back(stepOf("landmarks", "Review the landmarks", landmarks, body ? "the body's landmarks are not found" : "needs a body"));
  const ProjectObject* measurements = landmarks ? project.newestDerivedFrom(ObjectKind::MeasurementSet, landmarks->id) : nullptr;
  w.steps.push_back(stepOf("measurements", "Measure the body", measurements, landmarks ? "the body is not measured" : "needs landmarks"));
  return w;
}

Workflow designWorkflow(const Project& project, const std::string& measurementsId) {
  const ProjectObject& set = project.at(measurementsId);
  if (set.kind() != ObjectKind::MeasurementSet) throw InvalidInput("'" + measurementsId + "' is not a measurement set");
  Workflow w{"design", {}};
  w.steps.push_back(stepOf("measurements", "Body measurements", &set, {}));
  w.steps.push_back(stepOf("pattern", "Draft the pattern", project.newestDerivedFrom(ObjectKind::Pattern, set.id),
                           "no pattern drafted from " + set.name));
  return w;
}

}  // namespace sartor::core
