#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/pattern/segment.hpp"

namespace sartor::geom::pattern {

/// The shape of a notch cut into the seam allowance. Stored values in files: see
/// toString(); don't change them.
enum class NotchKind {
  Slit,        ///< one short cut across the allowance
  DoubleSlit,  ///< two parallel cuts (the back of a sleeve, by custom)
  TripleSlit,  ///< three parallel cuts
  T,           ///< a cut with a bar along the seam line
  V,           ///< a small wedge cut out of the allowance
};
/// "slit", "double_slit", "triple_slit", "t", "v".
[[nodiscard]] std::string_view toString(NotchKind kind);
/// The inverse of toString; empty for an unknown name.
[[nodiscard]] std::optional<NotchKind> parseNotchKind(std::string_view name);

/// A notch: a mark at the edge of a piece where it is matched to its neighbour when sewn.
struct Notch {
  int edge = 0;             ///< the outline edge it is on
  double positionMm = 0.0;  ///< arc length from the edge's start, 0 ≤ position ≤ edge length
  NotchKind kind = NotchKind::Slit;
};

/// The grainline: the direction of the cloth's lengthwise (warp) threads on the piece, drawn
/// from start to end (mm).
struct Grainline {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
};

/// A dart inside the piece: a wedge sewn shut to shape the cloth. Its legs run from the two
/// points where it opens (on a seam line or inside the piece) to its apex (mm).
struct Dart {
  Eigen::Vector2d firstLeg = Eigen::Vector2d::Zero();
  Eigen::Vector2d secondLeg = Eigen::Vector2d::Zero();
  Eigen::Vector2d apex = Eigen::Vector2d::Zero();
};

/// A drill hole: a small hole punched through the stack of cloth to mark a point inside the
/// piece (a dart's apex, a pocket corner).
struct DrillHole {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double diameterMm = 3.0;  ///< > 0
};

/// A line marked inside the piece (a pocket placement, a pleat's fold): a chain of segments,
/// each starting where the previous one ends.
struct InternalLine {
  std::string name;
  std::vector<Segment> segments;
};

/// Text printed on the piece (its name, size, "cut 2").
struct Label {
  std::string text;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< the text's anchor (mm)
  double rotationDeg = 0.0;                            ///< counter-clockwise from +x
};

}  // namespace sartor::geom::pattern
