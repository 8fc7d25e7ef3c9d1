#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sartor/core/command.hpp"
#include "sartor/geom/body_measurement.hpp"

namespace sartor::core {

// The document's changes, each a command for an undo stack. Each checks its arguments
// against `project` (throwing sartor::InvalidInput naming what is wrong) and leaves the
// project as it is: pushing the command does the change.

/// Adds objects made elsewhere (an import's body, landmarks and measurements), in order.
[[nodiscard]] std::unique_ptr<Command> addObjects(const Project& project, std::vector<ProjectObject> objects, std::string text);

/// A new customer; `consent` may be recorded later.
[[nodiscard]] std::unique_ptr<Command> addCustomer(const Project& project, const std::string& name, std::optional<Consent> consent = std::nullopt);

[[nodiscard]] std::unique_ptr<Command> renameObject(const Project& project, const std::string& id, const std::string& name);

/// Records (or, with none, withdraws) a customer's consent.
[[nodiscard]] std::unique_ptr<Command> setConsent(const Project& project, const std::string& customer, std::optional<Consent> consent);

/// Enters a value in place of a computed measurement (or, with none, goes back to the
/// computed one); the computed value is kept. What was derived from the set goes stale.
[[nodiscard]] std::unique_ptr<Command> overrideMeasurement(const Project& project, const std::string& measurements, const std::string& key,
                                                           std::optional<double> valueMm);

/// Moves a landmark by hand (a correction): every measurement of the body is taken again at
/// once with the landmarks where they now are (geom::MeasuredBody::remeasured: the engine's
/// own rules), those that measuring places follow, recompute keeps the moved one where it
/// was put, and what was derived from the measurements goes stale. `measured`, where given,
/// is the body's kept measurement (a view keeps one while the body is shown, for drags);
/// without it the body is measured again first.
[[nodiscard]] std::unique_ptr<Command> moveLandmark(const Project& project, const std::string& landmarks, const std::string& name,
                                                    const Eigen::Vector3d& position, const geom::MeasuredBody* measured = nullptr);

/// Removes objects and everything derived from them.
[[nodiscard]] std::unique_ptr<Command> removeObjects(const Project& project, const std::vector<std::string>& ids);

/// Deletes a customer and every object of theirs (captures with their raw frames,
/// calibrations made for them, bodies, landmarks, measurements); the next save also removes
/// the backup and the recovery copies that still hold them.
[[nodiscard]] std::unique_ptr<Command> deleteCustomer(const Project& project, const std::string& customer);

/// The objects that deleting `customer` removes: the customer and all derived from it.
[[nodiscard]] std::vector<std::string> objectsOfCustomer(const Project& project, const std::string& customer);

}  // namespace sartor::core
