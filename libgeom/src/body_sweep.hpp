#pragma once
// Private to libgeom's body measurement: a body cut every few millimetres, with each loop
// labelled as trunk, leg or arm from where it lies.

#include <future>
#include <optional>
#include <utility>
#include <vector>

#include "sartor/geom/section.hpp"

namespace sartor::geom {

/// A loop of a level, in the body's (x, z).
struct LoopInfo {
  size_t contour = 0;
  double area = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> points;
  bool bridged = false;  ///< closed only by bridging a hole of the mesh
  [[nodiscard]] bool spansMidline() const { return min.x() < 0.0 && max.x() > 0.0; }
};

struct Level {
  double y = 0.0;
  Section section;
  std::vector<LoopInfo> loops;
};

/// The least-squares line value = intercept + slope·y through (y, value) samples, and the
/// share of the values' variation it leaves unexplained (residual over total, 0–1).
struct StraightLine {
  double slope = 0.0;
  double intercept = 0.0;
  double unexplained = 1.0;
  [[nodiscard]] double at(double y) const { return intercept + slope * y; }
};
/// At least two samples at different y.
[[nodiscard]] StraightLine fitStraightLine(const std::vector<std::pair<double, double>>& samples);

/// The level of least value between the sweep's levels: a parabola fitted by least squares to
/// the (level, value) samples within ±window mm of y0, its vertex kept inside that window (the
/// sweep's spacing would otherwise step the level by 5 mm; noise moves a fitted vertex less).
/// y0 where the window is cut short by the samples' range or the values do not bend upwards.
[[nodiscard]] double leastOfParabola(const std::vector<std::pair<double, double>>& samples, double y0, double window = 20.0);

class BodySweep {
 public:
  /// `mesh` with its floor at y = 0. The sections and the slicer's grid are made on two
  /// threads.
  BodySweep(const TriangleMesh& mesh, double stature, double spacing);

  [[nodiscard]] const std::vector<Level>& levels() const { return levels_; }
  [[nodiscard]] double stature() const { return stature_; }
  /// Cuts of the same mesh by any plane, without checking it again.
  [[nodiscard]] const MeshSlicer& slicer() const { return slicer_; }
  /// One level at any height (not from the sweep).
  [[nodiscard]] Level levelAt(double y) const;

  /// The trunk's loop: the largest loop that spans the midline x = 0.
  [[nodiscard]] std::optional<size_t> trunk(const Level& level) const;
  /// Loops of the legs: below the crotch, the two large loops near the midline on either side.
  [[nodiscard]] std::optional<size_t> leg(const Level& level, int side) const;
  /// The arm's loop on one side (+1 the body's left, x > 0; −1 its right), separate from the
  /// trunk.
  [[nodiscard]] std::optional<size_t> arm(const Level& level, int side) const;

 private:
  BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys);
  BodySweep(const TriangleMesh& mesh, double stature, std::vector<double> ys, std::future<std::vector<Level>> upper);
  /// How many of the sweep's levels, the lowest, this thread cuts.
  [[nodiscard]] static size_t lowerLevels(size_t nLevels);
  [[nodiscard]] static std::vector<Level> levelsAt(const TriangleMesh& mesh, const std::vector<double>& ys);
  [[nodiscard]] static Level makeLevel(double y, Section section);

  const TriangleMesh& mesh_;
  MeshSlicer slicer_;
  double stature_;
  std::vector<Level> levels_;
};

}  // namespace sartor::geom
