#pragma once

#include <optional>

#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// Which way a standing body faces, from its feet: each foot reaches further forward of its
/// ankle (to the toes) than back (to the heel), so the feet's part of the body lies in front
/// of the legs above them. Y up, feet on Y = 0 (a scan levelled on its floor).
struct BodyHeading {
  /// Radians about +Y from +Z to the direction the body faces (+Z: 0, +X: π/2).
  double angle = 0.0;
  /// mm: how far in front of the ankles the feet's middle lies (about 40 mm for an adult);
  /// a small value is a weak estimate.
  double reach = 0.0;
};

/// The body's heading: the horizontal offset of the middle of what lies below 3 % of its
/// height (the feet) from the middle of what lies between 8 % and 12 % (the lower legs).
/// None where either part holds too few vertices (no feet, a body lying down).
[[nodiscard]] std::optional<BodyHeading> headingFromFeet(const TriangleMesh& body);

}  // namespace sartor::geom
