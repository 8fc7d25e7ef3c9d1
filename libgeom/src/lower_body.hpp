#pragma once
// Private to libgeom's body measurement: the legs and the crotch.

#include "body_record.hpp"
#include "body_sweep.hpp"
#include "upper_body.hpp"  // BodyInputs

namespace sartor::geom {

/// The right ankle: the level of the right leg's smallest girth above the malleoli (0.045–0.10
/// of the stature), at the leg's lateral (outer) side, where ankle_girth is taken.
void findLowerBodyLandmarks(const BodyInputs& body, BodyRecord& record);

/// Throws sartor::InvalidInput, saying so, where no crotch was found and the mesh does not
/// stand on legs: its lowest section is one piece wider than feet across the midline (a scan
/// of the upper body only, a seated body).
void requireLegs(const BodyInputs& body, const BodyRecord& record);

/// thigh_girth: the right thigh just below the gluteal fold, where the leg's girth, going up,
/// starts to grow faster than a thigh's taper (it turns into the buttock and the crotch).
void measureThighGirth(const BodyInputs& body, BodyRecord& record);

/// outside_leg_length and total_crotch_length from the sweep's levels (no further pass over
/// the mesh): the right side's outline seen from the front, and the midline's profile, each
/// spanned like a tape.
void measureLowerBody(const BodyInputs& body, BodyRecord& record);

/// The length of a tape pulled taut along `profile` (an open polyline in a plane, from its
/// first point to its last) on its outer side: the side away from the region that the profile
/// and the chord between its ends enclose. The tape runs straight across hollows and along the
/// profile where it is convex (a one-sided Graham scan of the ordered points). Exposed for tests.
[[nodiscard]] double tautLength(const std::vector<Eigen::Vector2d>& profile);

}  // namespace sartor::geom
