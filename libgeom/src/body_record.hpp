#pragma once
// Private to libgeom's body measurement: what the finders have found so far, in the floored
// frame (soles at y = 0) that they work in, kept in the project frame for the result.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sartor/geom/body_measurement.hpp"

namespace sartor::geom {

/// What one measuring stage read of the record and wrote to it (MeasuredBody replays a stage
/// that read no landmark that changed).
struct StageTrace {
  std::set<std::string> read;       ///< landmarks looked up (found or not)
  std::set<std::string> values;     ///< measurement keys put or refused
  std::set<std::string> landmarks;  ///< landmarks placed or said missing
};

struct BodyRecord {
  double floor = 0.0;  ///< the mesh's lowest y, added back to every landmark
  /// The soles' smoothed height in the floored frame, which the heights are measured from (a
  /// noisy scan's lowest vertex lies 2-3 mm below the soles).
  double floorLift = 0.0;
  bool noisy = false;  ///< the soles' vertices are noisy (a scan's)
  BodyMeasurement result;
  /// Landmarks placed by hand (MeasuredBody::remeasured): a finder leaves them where they are,
  /// and a measurement taken where a finder would place one is taken where it was put.
  std::set<std::string> pinned;
  /// Where the stage running now is traced, if it is.
  StageTrace* trace = nullptr;

  void found(const std::string& name, const Eigen::Vector3d& floored, double confidence, std::string note = {}) {
    if (trace) trace->landmarks.insert(name);
    if (pinned.count(name)) return;
    result.landmarks.found[name] = Landmark{floored + Eigen::Vector3d(0, floor, 0), confidence, std::move(note)};
  }
  void missing(const std::string& name, const std::string& why) {
    if (trace) trace->landmarks.insert(name);
    if (!pinned.count(name)) result.landmarks.missing[name] = why;
  }
  /// A landmark placed by hand, in the floored frame.
  [[nodiscard]] std::optional<Eigen::Vector3d> pinnedAt(const std::string& name) const {
    if (trace) trace->read.insert(name);  // (read whether placed by hand or not: a stage depends on it)
    return pinned.count(name) ? at(name) : std::nullopt;
  }
  /// A landmark in the floored frame.
  [[nodiscard]] std::optional<Eigen::Vector3d> at(const std::string& name) const {
    if (trace) trace->read.insert(name);
    const Landmark* l = result.landmarks.find(name);
    if (!l) return std::nullopt;
    return l->position - Eigen::Vector3d(0, floor, 0);
  }
  [[nodiscard]] std::string whyMissing(const std::string& name) const {
    if (trace) trace->read.insert(name);
    const auto it = result.landmarks.missing.find(name);
    return it == result.landmarks.missing.end() ? "not found" : name + ": " + it->second;
  }
  /// A measurement; `path` (floored frame) where the tape lies, for drawing it.
  void put(const std::string& key, double value, std::vector<std::string> landmarks, std::vector<Eigen::Vector3d> path = {}) {
    if (trace) trace->values.insert(key);
    const MeasurementDefinition* d = findMeasurement(key);
    for (Eigen::Vector3d& p : path) p.y() += floor;
    result.measurements.values[key] = Measurement{value, d ? d->method : MeasurementMethod::Height, std::move(landmarks), std::move(path)};
  }
  void cannot(const std::string& key, const std::string& why) {
    if (trace) trace->values.insert(key);
    result.measurements.notMeasured[key] = why;
  }
};

}  // namespace sartor::geom
