#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sartor/core/command.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::core {

/// The stale objects in the order recompute takes them: each after the stale objects it is
/// derived from (a new reconstruction, then its landmarks, then its measurements). Throws
/// sartor::InvalidInput naming the objects when provenance runs in a circle.
[[nodiscard]] std::vector<std::string> recomputeOrder(const Project& project);

/// What a recompute did.
struct RecomputeReport {
  std::vector<std::string> recomputed;          ///< in order
  std::map<std::string, std::string> failed;    ///< id → why; the object stays stale, the reason kept on it
  std::vector<std::string> skipped;             ///< derived from one that failed: left stale
};

/// Derives every stale object again from its sources, in recomputeOrder, as one command
/// (undo puts back the stale objects). A failure is kept on its object (ProjectObject::error)
/// and what derives from it is left stale; cancelling through `progress` throws
/// sartor::Cancelled and changes nothing. Reads `project` only, so it may run on a copy in a
/// worker thread while the user looks at the document.
[[nodiscard]] std::unique_ptr<Command> recompute(const Project& project, RecomputeReport* report = nullptr,
                                                 const geom::Progress& progress = {});

}  // namespace sartor::core
