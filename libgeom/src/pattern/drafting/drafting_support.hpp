// What the four blocks share: the measurements and ease a draft reads (checked together, so
// that one message names everything missing), the construction curves as NURBS segments,
// and the pattern's metadata.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sartor/geom/nurbs/interpolation.hpp"
#include "sartor/geom/pattern/drafting.hpp"
#include "sartor/geom/pattern/edge.hpp"
#include "sartor/geom/pattern/markings.hpp"
#include "sartor/geom/pattern/segment.hpp"

namespace sartor::geom::pattern::drafting {

using V = Eigen::Vector2d;

/// The published system every block follows, as the metadata names it.
inline constexpr const char* kDraftingSystem =
    "Winifred Aldrich, Metric Pattern Cutting for Women's Wear (Blackwell): the close-fitting bodice block, "
    "the one-piece sleeve block, the skirt block, the trouser block";

/// The measurements and ease of one draft. Construction checks the set against the block's
/// needs and the options, and throws one InvalidInput naming every problem.
class DraftInputs {
 public:
  DraftInputs(Block block, const MeasurementSet& measurements, const DraftingOptions& options);

  /// The measurement (mm), recorded for the metadata. The key must be one of the block's.
  [[nodiscard]] double mm(const std::string& key);
  /// The ease of a girth (mm): the options' or the block's default, recorded.
  [[nodiscard]] double ease(const std::string& key);
  /// Records a derived construction length (mm) under "derived.<name>".
  void derived(const std::string& name, double valueMm);

  [[nodiscard]] Block block() const { return block_; }
  [[nodiscard]] const DraftingOptions& options() const { return options_; }

  /// block, drafting_system, allowances and every recorded measurement, ease and derived value.
  void writeMetadata(std::map<std::string, std::string>& metadata) const;

 private:
  Block block_;
  const MeasurementSet& measurements_;
  const DraftingOptions& options_;
  std::map<std::string, double> defaults_;
  std::map<std::string, double> used_;
  std::map<std::string, double> easeUsed_;
  std::map<std::string, double> derived_;
};

/// Throws InvalidInput "cannot draft the <block> block: <what>".
[[noreturn]] void impossible(Block block, const std::string& what);

/// A length as text, shortest round-trip form ("12.5").
[[nodiscard]] std::string number(double v);
/// A length as text with one decimal and its unit ("12.5 mm").
[[nodiscard]] std::string mmText(double v);

/// The rational quadratic arc (a conic) from a to b whose tangents at a and b meet at
/// `corner`; weight √½ gives an ellipse's quarter in the parallelogram a, corner, b.
[[nodiscard]] Segment conicArc(const V& a, const V& corner, const V& b, double weight);

/// A curve through construction points: the NURBS Book's global interpolation (A9.1;
/// centripetal parameters, averaging knots), cubic where there are points enough, with the
/// directions of travel at its ends where given. With `lengths`, also the arc length from
/// the start to each point.
/// The interpolating curve of curveThrough(), as the kernel gives it (for a solver that needs
/// only the curve, many times).
[[nodiscard]] nurbs::Interpolation interpolateThrough(const std::vector<V>& points, const std::optional<V>& startDirection = {},
                                                      const std::optional<V>& endDirection = {});
struct CurveThrough {
  Segment segment;
  std::vector<double> lengthToPoint;
};
[[nodiscard]] CurveThrough curveThrough(const std::vector<V>& points, const std::optional<V>& startDirection = {},
                                        const std::optional<V>& endDirection = {}, bool lengths = false);

/// An edge of one or more segments with its allowance and name.
[[nodiscard]] Edge makeEdge(std::vector<Segment> segments, double allowanceMm, std::string name);
/// A straight edge on the fold (no allowance).
[[nodiscard]] Edge foldEdge(const V& a, const V& b, std::string name);

/// A dart across `segment` (of a counter-clockwise outline) centred `centreMm` along it from
/// its start: its legs `widthMm` apart along the segment, its apex `depthMm` inside, square
/// to the segment at the centre.
[[nodiscard]] Dart dartAcross(const Segment& segment, double centreMm, double widthMm, double depthMm);

/// The x where `segment` first crosses the level y (its chords within 5 µm), if it does.
[[nodiscard]] std::optional<double> xAtLevel(const Segment& segment, double y);

/// The unit vector of b − a.
[[nodiscard]] inline V direction(const V& a, const V& b) { return (b - a).normalized(); }
/// v turned a quarter counter-clockwise.
[[nodiscard]] inline V left(const V& v) { return {-v.y(), v.x()}; }
/// v turned a quarter clockwise.
[[nodiscard]] inline V right(const V& v) { return {v.y(), -v.x()}; }

/// Where the horizontal line y = lineY meets the circle about `centre` of `radius`, on the
/// side of `centre` that `towardsPositiveX` names; throws the block's InvalidInput naming
/// `what` if they do not meet.
[[nodiscard]] V onLevelAtDistance(Block block, const V& centre, double radius, double lineY, bool towardsPositiveX,
                                  const std::string& what);

}  // namespace sartor::geom::pattern::drafting
