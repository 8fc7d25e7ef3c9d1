#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sartor::geom {

/// How a body measurement is taken (the published methods of digital anthropometry).
enum class MeasurementMethod {
  Height,        ///< vertical distance from the floor
  Breadth,       ///< straight, across the body (the x part)
  Straight,      ///< straight, between two landmarks
  Girth,         ///< the convex envelope of a horizontal section
  ObliqueGirth,  ///< the convex envelope of a tilted section (neck base, armscye)
  SurfaceCurve,  ///< along the surface between landmarks
};
/// "height", "breadth", "straight", "girth", "oblique_girth", "surface_curve".
[[nodiscard]] std::string_view toString(MeasurementMethod method);
/// The inverse of toString; empty for an unknown name.
[[nodiscard]] std::optional<MeasurementMethod> parseMeasurementMethod(std::string_view name);

/// One measurement: its value, how it was taken and from which landmarks, so that a number
/// can always be shown on the body.
struct Measurement {
  double valueMm = 0.0;
  MeasurementMethod method = MeasurementMethod::Height;
  std::vector<std::string> landmarks;
  /// Where the tape lies on the body (mm, the measured mesh's frame), for drawing it: a
  /// girth's convex envelope as a closed polyline, a breadth's two ends; empty where the
  /// engine does not record it.
  std::vector<Eigen::Vector3d> path;
};

/// A set of body measurements by key (the keys of bodyMeasurementKeys()), and, for those
/// that could not be taken, the reason.
struct MeasurementSet {
  std::map<std::string, Measurement> values;
  std::map<std::string, std::string> notMeasured;

  [[nodiscard]] std::optional<double> valueMm(const std::string& key) const;
};

/// A measurement the program knows: its key, its method, and its definition after ISO 8559-1
/// (with the clause where known).
struct MeasurementDefinition {
  std::string_view key;
  MeasurementMethod method;
  std::string_view name;        ///< its name in ISO 8559-1's words, e.g. "Bust girth"
  std::string_view clause;      ///< the clause of ISO 8559-1 that defines it, where known (e.g. "5.3.4")
  std::string_view definition;  ///< how it is taken, in words
};

/// Every body measurement key, in the order reports list them.
[[nodiscard]] const std::vector<MeasurementDefinition>& bodyMeasurementKeys();
/// The definition of `key`, or none for an unknown key.
[[nodiscard]] const MeasurementDefinition* findMeasurement(std::string_view key);

}  // namespace sartor::geom
