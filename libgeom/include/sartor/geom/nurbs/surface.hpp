#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "sartor/geom/mesh.hpp"
#include "sartor/geom/nurbs/basis.hpp"

namespace sartor::geom::nurbs {

/// A tensor-product NURBS surface S(u, v) of degrees (p, q) (The NURBS Book, §4.4): a net of
/// (n + 1) × (m + 1) control points P_ij (mm) with weights w_ij > 0, over knot vectors U
/// (n + p + 2 knots) and V (m + q + 2 knots). The mannequin and every garment piece is one.
class Surface {
 public:
  /// `controlPoints` holds P_ij at row i·(m + 1) + j (i along u, j along v); `weights` the
  /// same order, or empty for a non-rational surface (all weights 1).
  /// Throws sartor::InvalidInput naming the field and value for an invalid definition.
  Surface(int degreeU, int degreeV, Knots knotsU, Knots knotsV, int nPointsU, int nPointsV,
               Vertices controlPoints, Eigen::VectorXd weights = {});

  [[nodiscard]] int degreeU() const { return degreeU_; }
  [[nodiscard]] int degreeV() const { return degreeV_; }
  [[nodiscard]] const Knots& knotsU() const { return knotsU_; }
  [[nodiscard]] const Knots& knotsV() const { return knotsV_; }
  [[nodiscard]] int nPointsU() const { return nPointsU_; }
  [[nodiscard]] int nPointsV() const { return nPointsV_; }
  [[nodiscard]] const Vertices& controlPoints() const { return controlPoints_; }
  [[nodiscard]] const Eigen::VectorXd& weights() const { return weights_; }
  [[nodiscard]] Eigen::Vector3d controlPoint(int i, int j) const { return controlPoints_.row(i * nPointsV_ + j); }
  [[nodiscard]] double weight(int i, int j) const { return weights_[i * nPointsV_ + j]; }

  /// The parameter domain [u_p, u_{n+1}] × [v_q, v_{m+1}].
  [[nodiscard]] std::array<double, 2> domainU() const;
  [[nodiscard]] std::array<double, 2> domainV() const;

  /// S(u, v), parameters clamped to the domain. Allocates nothing for degrees ≤ 15 (A4.3).
  [[nodiscard]] Eigen::Vector3d point(double u, double v) const;

  /// The knot span of u (clamped to the domain) and, into N (p + 1 values), the non-zero basis
  /// functions there, exactly as point(u, v) computes them; basisV() likewise for v (q + 1
  /// values). With rowSum() and point(spanU, Nu, rowSums) a grid of points costs one basis per
  /// parameter value and one sum across the net's rows per v, instead of both per point.
  [[nodiscard]] int basisU(double u, std::span<double> N) const;
  [[nodiscard]] int basisV(double v, std::span<double> N) const;

  /// Σ_l N_l(v) (w_il P_il, w_il) across row i of the net (its q + 1 entries from spanV − q)
  /// into out[0..3], from basisV(v)'s results: the first half of point(u, v)'s sum.
  void rowSum(int i, int spanV, std::span<const double> Nv, double* out) const;

  /// S(u, v) from basisU(u)'s results and the rowSum()s at v of rows spanU − p .. spanU (row i's
  /// at rowSums[4 i]): bit for bit point(u, v).
  [[nodiscard]] Eigen::Vector3d point(int spanU, std::span<const double> Nu, const double* rowSums) const;

  /// All partial derivatives ∂^(k+l)S/∂u^k∂v^l for k + l ≤ order: result(k, l), zero where
  /// k + l > order (A3.6 on the homogeneous net, then the rational rule A4.4).
  [[nodiscard]] std::vector<std::vector<Eigen::Vector3d>> derivatives(double u, double v, int order) const;

  /// The unit normal Su × Sv. At a degenerate point (a pole of a surface of revolution,
  /// where Su × Sv vanishes) the limit normal from a point just inside the domain.
  [[nodiscard]] Eigen::Vector3d normal(double u, double v) const;

 private:
  int degreeU_;
  int degreeV_;
  Knots knotsU_;
  Knots knotsV_;
  int nPointsU_;
  int nPointsV_;
  Vertices controlPoints_;
  Eigen::VectorXd weights_;
  /// (w·P, w) of each control point, in the net's order: what evaluation sums.
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> homogeneous_;
};

}  // namespace sartor::geom::nurbs
