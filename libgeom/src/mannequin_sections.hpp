#pragma once

#include "sartor/geom/mannequin.hpp"

namespace sartor::geom {

/// A kneecap's bump (MannequinSection::kneecap): its width in angle about the section's front
/// (rad, σ; about 45 mm across a knee of 100), and its height along the limb as a share of the
/// section's mean semi-depth (σ; about 29 mm on a median knee).
constexpr double kKneecapSpread = 0.35;
constexpr double kKneecapHeight = 0.5;

/// The kneecap's bump at the angle `fromFront` (rad) from the section's front and `along` (mm)
/// from its level: how far (mm) it stands forward there.
[[nodiscard]] double kneecapBump(const MannequinSection& section, double fromFront, double along);

/// The squareness in [0, 0.8] that gives `section` (its other numbers kept) the girth closest
/// to `girth` (mm), by bisection: the girth grows with the squareness.
[[nodiscard]] double squarenessForGirth(MannequinSection section, double girth);

/// The semi-axes (a, b) of an ellipse of girth `girth` (mm) with b = aspect·a, squareness 0.
[[nodiscard]] Eigen::Vector2d ellipseAxesForGirth(double girth, double aspect);

}  // namespace sartor::geom
