#include "sartor/core/recompute.hpp"

#include <algorithm>
#include <set>

#include "sartor/core/derivation.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {

std::vector<std::string> recomputeOrder(const Project& project) {
  std::set<std::string> pending;
  for (const ProjectObject& o : project.objects()) {
    if (o.stale) pending.insert(o.id);
  }
  // Kahn's order over the stale objects, ties in the project's order.
  std::vector<std::string> order;
  while (!pending.empty()) {
    bool progressed = false;
    for (const ProjectObject& o : project.objects()) {
      if (!pending.count(o.id)) continue;
      const auto& s = o.provenance.sources;
      if (std::any_of(s.begin(), s.end(), [&](const std::string& id) { return pending.count(id) > 0; })) continue;
      order.push_back(o.id), pending.erase(o.id), progressed = true;
    }
    if (!progressed) {
      std::string ids;
      for (const std::string& id : pending) ids += (ids.empty() ? "" : ", ") + id;
      throw InvalidInput("the provenance of " + ids + " runs in a circle: they cannot be recomputed");
    }
  }
  return order;
}

std::unique_ptr<Command> recompute(const Project& project, RecomputeReport* report, const geom::Progress& progress) {
  const std::vector<std::string> order = recomputeOrder(project);
  RecomputeReport r;
  DerivationCache cache;
  auto edit = ObjectsEdit::make("Recompute", project, [&](Project& p) {
    std::set<std::string> blocked;  // failed, or derived from one that did
    for (size_t i = 0; i < order.size(); ++i) {
      ProjectObject o = p.at(order[i]);
      const auto& s = o.provenance.sources;
      if (std::any_of(s.begin(), s.end(), [&](const std::string& id) { return blocked.count(id) > 0; })) {
        blocked.insert(o.id), r.skipped.push_back(o.id);
        continue;
      }
      const geom::Progress step = progress.subRange(static_cast<double>(i) / static_cast<double>(order.size()),
                                                    static_cast<double>(i + 1) / static_cast<double>(order.size()));
      try {
        o.data = derive(p, o, cache, step);
        o.stale = false, o.error.reset();
        r.recomputed.push_back(o.id);
      } catch (const Cancelled&) {
        throw;
      } catch (const Error& e) {
        o.error = e.what();
        blocked.insert(o.id), r.failed[o.id] = e.what();
      }
      p.replace(std::move(o));
    }
  });
  if (report) *report = std::move(r);
  return edit;
}

}  // namespace sartor::core
