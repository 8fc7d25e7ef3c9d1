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

/// The semi-axis a of an ellipse of girth `girth` (mm) whose other semi-axis is b; 0 where
/// b alone is too long for it.
[[nodiscard]] double semiAxisForGirth(double girth, double b);

/// The section's back (its most rearward point in the depth axis), and how far along the
/// part's axis that point lies: its level, raised by its tilt.
[[nodiscard]] double backOf(const MannequinSection& section);
[[nodiscard]] double backLevelOf(const MannequinSection& section);

/// The section turned about its width axis (tilt) so that its back stands at `level`.
void tiltBackTo(MannequinSection& section, double level);

/// The section's depth spanning from `back` to `front` (mm, on the depth axis), its width
/// changed by what keeps its ellipse's perimeter: the same girth, another shape.
void reshapeKeepingGirth(MannequinSection& section, double back, double front);

/// The section's back moved to `back` (mm, on the depth axis), its front kept.
void moveBack(MannequinSection& section, double back);
/// The section's front moved to `front` (mm, on the depth axis), its back kept.
void moveFront(MannequinSection& section, double front);

/// The upper back straight from the shoulder blades to the back of the neck's base, leaning
/// forward at least 0.3 mm a mm: the backs of the trunk's sections between them moved onto
/// that line. The engine's cervicale is
/// the sharpest bend of the back into the neck, and a section standing out of the line or
/// short of it bends the back there instead. The standard mannequin is built so, and a fit
/// keeps it so after each of its steps. Needs sections named "shoulder_blades" and
/// "neck_base"; a trunk without them is left as it is.
void alignUpperBack(std::vector<MannequinSection>& trunk);

}  // namespace sartor::geom
