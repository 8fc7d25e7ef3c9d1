#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/core/project.hpp"

namespace sartor::core {

enum class StepState { NotStarted, Done, Stale, Failed };
/// "not started", "done", "stale", "failed".
[[nodiscard]] std::string_view toString(StepState state);

/// One step of a workflow: its state, derived from the document, and the objects that
/// make it done (or stale).
struct WorkflowStep {
  std::string name;   ///< "capture"
  std::string label;  ///< "Capture the customer"
  StepState state = StepState::NotStarted;
  std::vector<std::string> objects;
  std::string detail;  ///< what is missing, or why it failed
};

/// A named sequence of steps, guiding a user (the GUI) or driving a test.
struct Workflow {
  std::string name;
  std::vector<WorkflowStep> steps;
  /// The first step that is not done: where the user goes next; none when all are.
  [[nodiscard]] const WorkflowStep* next() const;
};

/// The technician's capture workflow for one customer: customer (with consent) →
/// calibration → capture → reconstruction → landmarks → measurements. Each step is done
/// when the project holds its object for this customer (the newest one, following
/// provenance from the capture on), stale or failed as that object is. Throws
/// sartor::InvalidInput when `customer` is not a customer of the project.
[[nodiscard]] Workflow captureWorkflow(const Project& project, const std::string& customer);

/// The pattern maker's forward design from one measurement set, as far as it is built:
/// measurements → pattern drafted from them (the newest). The set's step is done when it
/// exists (stale or failed as it is). Throws sartor::InvalidInput when `measurements` is not
/// a measurement set of the project.
[[nodiscard]] Workflow designWorkflow(const Project& project, const std::string& measurements);

}  // namespace sartor::core
