// Tensor-product NURBS surfaces after The NURBS Book, §3.4 and §4.4 (A3.5, A3.6, A4.3, A4.4).
#include "sartor/geom/nurbs/surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::geom::nurbs {
namespace {

constexpr int kStackDegree = 15;

// Basis functions for a degree known at compile time (A2.2 unrolled by the compiler): the
// common bicubic case is then a few dozen multiplications and no loop overhead.
template <int P>
inline void fixedBasis(int span, double u, const double* U, double* N) {
  double left[P + 1];
  double right[P + 1];
  N[0] = 1.0;
  for (int j = 1; j <= P; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double denominator = right[r + 1] + left[j - r];
      const double temp = denominator == 0.0 ? 0.0 : N[r] / denominator;
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  // At the end of a clamped knot vector the recursion leaves the last function 1 ulp short of
  // 1; the exact value keeps a closed surface's seam exactly closed.
  if (u == U[span + 1] && U[span + 1] == U[span + P]) {
    for (int k = 0; k < P; ++k) N[k] = 0.0;
    N[P] = 1.0;
  }
}

// A point is Σ_k N_k(u) Σ_l N_l(v) (w·P, w)_kl in homogeneous coordinates, then divided by w:
// first the sum across each of the p + 1 rows of the net (rowSum), then their combination
// (combine). Surface::rowSum() and the point from row sums are these very steps, which is what
// keeps a tessellation's points bit for bit point(u, v)'s.
template <int Q>
inline void fixedRowSum(const double* row, const double* Nv, double* r) {
  double rx = 0.0, ry = 0.0, rz = 0.0, rw = 0.0;
  for (int l = 0; l <= Q; ++l) {
    rx += Nv[l] * row[4 * l];
    ry += Nv[l] * row[4 * l + 1];
    rz += Nv[l] * row[4 * l + 2];
    rw += Nv[l] * row[4 * l + 3];
  }
  r[0] = rx, r[1] = ry, r[2] = rz, r[3] = rw;
}

// The general path's row sum (any degree): Σ_l N_l(v) w_il (P_il, 1) for the net's entries
// from `first` on.
void generalRowSum(const double* P, const double* W, int first, int q, std::span<const double> Nv, double* r) {
  double rx = 0.0, ry = 0.0, rz = 0.0, rw = 0.0;
  for (int l = 0; l <= q; ++l) {
    const double nw = Nv[static_cast<size_t>(l)] * W[first + l];
    const double* c = P + 3 * static_cast<ptrdiff_t>(first + l);
    rx += nw * c[0];
    ry += nw * c[1];
    rz += nw * c[2];
    rw += nw;
  }
  r[0] = rx, r[1] = ry, r[2] = rz, r[3] = rw;
}

// Σ_k N_k(u) r_k over p + 1 row sums (4 values each), divided by the weight; P < 0: p at run time.
template <int P>
inline Eigen::Vector3d combine(const double* Nu, const double* rows, int p = P) {
  double x = 0.0, y = 0.0, z = 0.0, w = 0.0;
  for (int k = 0; k <= (P < 0 ? p : P); ++k) {
    const double nu = Nu[k];
    x += nu * rows[4 * k];
    y += nu * rows[4 * k + 1];
    z += nu * rows[4 * k + 2];
    w += nu * rows[4 * k + 3];
  }
  return {x / w, y / w, z / w};
}

template <int P, int Q>
inline Eigen::Vector3d fixedSum(const double* H, int nV, int spanU, int spanV, const double* Nu, const double* Nv) {
  double rows[4 * (P + 1)];
  for (int k = 0; k <= P; ++k) fixedRowSum<Q>(H + 4 * (static_cast<ptrdiff_t>(spanU - P + k) * nV + (spanV - Q)), Nv, rows + 4 * k);
  return combine<P>(Nu, rows);
}

template <int P, int Q>
inline Eigen::Vector3d fixedPoint(const double* H, int nV, int spanU, int spanV, double u, double v, const double* knotsU,
                                  const double* knotsV) {
  double Nu[P + 1];
  double Nv[Q + 1];
  fixedBasis<P>(spanU, u, knotsU, Nu);
  fixedBasis<Q>(spanV, v, knotsV, Nv);
  return fixedSum<P, Q>(H, nV, spanU, spanV, Nu, Nv);
}

using FixedPoint = Eigen::Vector3d (*)(const double*, int, int, int, double, double, const double*, const double*);
using FixedBasis = void (*)(int, double, const double*, double*);

template <int P>
FixedPoint fixedPointFor(int q) {
  switch (q) {
    case 1: return &fixedPoint<P, 1>;
    case 2: return &fixedPoint<P, 2>;
    case 3: return &fixedPoint<P, 3>;
    default: return nullptr;
  }
}

FixedPoint fixedPointFor(int p, int q) {
  switch (p) {
    case 1: return fixedPointFor<1>(q);
    case 2: return fixedPointFor<2>(q);
    case 3: return fixedPointFor<3>(q);
    default: return nullptr;
  }
}

using FixedRowSum = void (*)(const double*, const double*, double*);
using Combine = Eigen::Vector3d (*)(const double*, const double*, int);

FixedRowSum fixedRowSumFor(int q) {
  switch (q) {
    case 1: return &fixedRowSum<1>;
    case 2: return &fixedRowSum<2>;
    case 3: return &fixedRowSum<3>;
    default: return nullptr;
  }
}

Combine combineFor(int p) {
  switch (p) {
    case 1: return &combine<1>;
    case 2: return &combine<2>;
    case 3: return &combine<3>;
    default: return &combine<-1>;
  }
}

FixedBasis fixedBasisFor(int p) {
  switch (p) {
    case 1: return &fixedBasis<1>;
    case 2: return &fixedBasis<2>;
    case 3: return &fixedBasis<3>;
    default: return nullptr;
  }
}

// The general path's sum (any degree): Σ_k N_k(u) Σ_l N_l(v) w_kl (P_kl, 1).
Eigen::Vector3d generalSum(const double* P, const double* W, int nV, int p, int q, int spanU, int spanV,
                           std::span<const double> Nu, std::span<const double> Nv) {
  std::array<double, 4 * (kStackDegree + 1)> stack{};
  std::vector<double> heap;
  double* rows = stack.data();
  if (p > kStackDegree) heap.resize(4 * (static_cast<size_t>(p) + 1)), rows = heap.data();
  for (int k = 0; k <= p; ++k) generalRowSum(P, W, (spanU - p + k) * nV + (spanV - q), q, Nv, rows + 4 * k);
  return combine<-1>(Nu.data(), rows, p);
}

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

}  // namespace

Surface::Surface(int degreeU, int degreeV, Knots knotsU, Knots knotsV, int nPointsU, int nPointsV,
                           Vertices controlPoints, Eigen::VectorXd weights)
    : degreeU_(degreeU),
      degreeV_(degreeV),
      knotsU_(std::move(knotsU)),
      knotsV_(std::move(knotsV)),
      nPointsU_(nPointsU),
      nPointsV_(nPointsV),
      controlPoints_(std::move(controlPoints)),
      weights_(std::move(weights)) {
  const auto fail = [](const std::string& why) { throw InvalidInput("NURBS surface: " + why); };
  if (nPointsU_ < degreeU_ + 1 || nPointsV_ < degreeV_ + 1) {
    std::ostringstream s;
    s << nPointsU_ << " × " << nPointsV_ << " control points for degrees (" << degreeU_ << ", " << degreeV_
      << "), expected at least " << degreeU_ + 1 << " × " << degreeV_ + 1;
    fail(s.str());
  }
  checkKnots(knotsU_, degreeU_, "NURBS surface, knots in u");
  checkKnots(knotsV_, degreeV_, "NURBS surface, knots in v");
  if (static_cast<int>(knotsU_.size()) != nPointsU_ + degreeU_ + 1) {
    fail(std::to_string(knotsU_.size()) + " knots in u, expected " + std::to_string(nPointsU_ + degreeU_ + 1) +
         " for " + std::to_string(nPointsU_) + " points of degree " + std::to_string(degreeU_));
  }
  if (static_cast<int>(knotsV_.size()) != nPointsV_ + degreeV_ + 1) {
    fail(std::to_string(knotsV_.size()) + " knots in v, expected " + std::to_string(nPointsV_ + degreeV_ + 1) +
         " for " + std::to_string(nPointsV_) + " points of degree " + std::to_string(degreeV_));
  }
  const Eigen::Index count = static_cast<Eigen::Index>(nPointsU_) * nPointsV_;
  if (controlPoints_.rows() != count) {
    fail(std::to_string(controlPoints_.rows()) + " control points given, expected " + std::to_string(count));
  }
  if (!controlPoints_.allFinite()) fail("a control point coordinate is not a finite number");
  if (weights_.size() == 0) weights_ = Eigen::VectorXd::Ones(count);
  if (weights_.size() != count) fail(std::to_string(weights_.size()) + " weights given, expected " + std::to_string(count));
  for (Eigen::Index k = 0; k < count; ++k) {
    if (!(weights_[k] > 0.0) || !std::isfinite(weights_[k])) {
      std::ostringstream s;
      s << "weight " << weights_[k] << " of control point (" << k / nPointsV_ << ", " << k % nPointsV_
        << "), expected a finite number > 0";
      fail(s.str());
    }
  }
  homogeneous_.resize(count, 4);
  homogeneous_.leftCols<3>() = controlPoints_.array().colwise() * weights_.array();
  homogeneous_.col(3) = weights_;
}

std::array<double, 2> Surface::domainU() const {
  return {knotsU_[static_cast<size_t>(degreeU_)], knotsU_[static_cast<size_t>(nPointsU_)]};
}

std::array<double, 2> Surface::domainV() const {
  return {knotsV_[static_cast<size_t>(degreeV_)], knotsV_[static_cast<size_t>(nPointsV_)]};
}

Eigen::Vector3d Surface::point(double u, double v) const {
  const auto [u0, u1] = domainU();
  const auto [v0, v1] = domainV();
  u = std::clamp(u, u0, u1);
  v = std::clamp(v, v0, v1);
  const int p = degreeU_;
  const int q = degreeV_;
  const int spanU = findSpan(nPointsU_ - 1, p, u, knotsU_);
  const int spanV = findSpan(nPointsV_ - 1, q, v, knotsV_);
  if (const FixedPoint fixed = fixedPointFor(p, q)) {
    return fixed(homogeneous_.data(), nPointsV_, spanU, spanV, u, v, knotsU_.data(), knotsV_.data());
  }
  std::array<double, kStackDegree + 1> stackU{};
  std::array<double, kStackDegree + 1> stackV{};
  std::vector<double> heapU;
  std::vector<double> heapV;
  std::span<double> Nu(stackU.data(), static_cast<size_t>(p) + 1);
  std::span<double> Nv(stackV.data(), static_cast<size_t>(q) + 1);
  if (p > kStackDegree) heapU.resize(static_cast<size_t>(p) + 1), Nu = heapU;
  if (q > kStackDegree) heapV.resize(static_cast<size_t>(q) + 1), Nv = heapV;
  basisFunctions(spanU, u, p, knotsU_, Nu);
  basisFunctions(spanV, v, q, knotsV_, Nv);

  return generalSum(controlPoints_.data(), weights_.data(), nPointsV_, p, q, spanU, spanV, Nu, Nv);
}

namespace {

// basisU() and basisV(): the span and basis of point(), which takes the unrolled basis only
// when both degrees are unrolled.
int parameterBasis(double t, int degree, int nPoints, const Knots& knots, std::array<double, 2> domain, bool unrolled,
                   std::span<double> N) {
  t = std::clamp(t, domain[0], domain[1]);
  const int span = findSpan(nPoints - 1, degree, t, knots);
  if (unrolled) {
    fixedBasisFor(degree)(span, t, knots.data(), N.data());
  } else {
    basisFunctions(span, t, degree, knots, N);
  }
  return span;
}

}  // namespace

int Surface::basisU(double u, std::span<double> N) const {
  return parameterBasis(u, degreeU_, nPointsU_, knotsU_, domainU(), fixedPointFor(degreeU_, degreeV_) != nullptr, N);
}

int Surface::basisV(double v, std::span<double> N) const {
  return parameterBasis(v, degreeV_, nPointsV_, knotsV_, domainV(), fixedPointFor(degreeU_, degreeV_) != nullptr, N);
}

void Surface::rowSum(int i, int spanV, std::span<const double> Nv, double* out) const {
  const int first = i * nPointsV_ + (spanV - degreeV_);
  if (fixedPointFor(degreeU_, degreeV_)) {
    fixedRowSumFor(degreeV_)(homogeneous_.data() + 4 * static_cast<ptrdiff_t>(first), Nv.data(), out);
  } else {
    generalRowSum(controlPoints_.data(), weights_.data(), first, degreeV_, Nv, out);
  }
}

Eigen::Vector3d Surface::point(int spanU, std::span<const double> Nu, const double* rowSums) const {
  return combineFor(degreeU_)(Nu.data(), rowSums + 4 * static_cast<ptrdiff_t>(spanU - degreeU_), degreeU_);
}

std::vector<std::vector<Eigen::Vector3d>> Surface::derivatives(double u, double v, int order) const {
  if (order < 0) throw InvalidInput("NURBS surface: derivative order " + std::to_string(order) + ", expected ≥ 0");
  const auto [u0, u1] = domainU();
  const auto [v0, v1] = domainV();
  u = std::clamp(u, u0, u1);
  v = std::clamp(v, v0, v1);
  const int p = degreeU_;
  const int q = degreeV_;
  const int spanU = findSpan(nPointsU_ - 1, p, u, knotsU_);
  const int spanV = findSpan(nPointsV_ - 1, q, v, knotsV_);
  const int du = std::min(order, p);
  const int dv = std::min(order, q);
  const Eigen::MatrixXd Nu = basisFunctionDerivatives(spanU, u, p, du, knotsU_);
  const Eigen::MatrixXd Nv = basisFunctionDerivatives(spanV, v, q, dv, knotsV_);

  // Derivatives of the homogeneous surface (A3.6): A(k,l) for the point part, W(k,l) weight.
  std::vector<std::vector<Eigen::Vector3d>> A(order + 1, std::vector<Eigen::Vector3d>(order + 1, Eigen::Vector3d::Zero()));
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(order + 1, order + 1);
  for (int k = 0; k <= du; ++k) {
    std::vector<Eigen::Vector4d> temp(static_cast<size_t>(q) + 1, Eigen::Vector4d::Zero());
    for (int s = 0; s <= q; ++s) {
      for (int r = 0; r <= p; ++r) {
        const int i = spanU - p + r;
        const int j = spanV - q + s;
        const double w = weight(i, j);
        Eigen::Vector4d pw;
        pw << w * controlPoint(i, j), w;
        temp[static_cast<size_t>(s)] += Nu(k, r) * pw;
      }
    }
    const int dd = std::min(order - k, dv);
    for (int l = 0; l <= dd; ++l) {
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      for (int s = 0; s <= q; ++s) sum += Nv(l, s) * temp[static_cast<size_t>(s)];
      A[static_cast<size_t>(k)][static_cast<size_t>(l)] = sum.head<3>();
      W(k, l) = sum[3];
    }
  }
  // The rational rule (A4.4).
  std::vector<std::vector<Eigen::Vector3d>> S(order + 1, std::vector<Eigen::Vector3d>(order + 1, Eigen::Vector3d::Zero()));
  for (int k = 0; k <= order; ++k) {
    for (int l = 0; l <= order - k; ++l) {
      Eigen::Vector3d value = A[static_cast<size_t>(k)][static_cast<size_t>(l)];
      for (int j = 1; j <= l; ++j) value -= binomial(l, j) * W(0, j) * S[static_cast<size_t>(k)][static_cast<size_t>(l - j)];
      for (int i = 1; i <= k; ++i) {
        value -= binomial(k, i) * W(i, 0) * S[static_cast<size_t>(k - i)][static_cast<size_t>(l)];
        Eigen::Vector3d mixed = Eigen::Vector3d::Zero();
        for (int j = 1; j <= l; ++j) mixed += binomial(l, j) * W(i, j) * S[static_cast<size_t>(k - i)][static_cast<size_t>(l - j)];
        value -= binomial(k, i) * mixed;
      }
      S[static_cast<size_t>(k)][static_cast<size_t>(l)] = value / W(0, 0);
    }
  }
  return S;
}

Eigen::Vector3d Surface::normal(double u, double v) const {
  const auto [u0, u1] = domainU();
  const auto [v0, v1] = domainV();
  const auto d = derivatives(u, v, 1);
  const Eigen::Vector3d n = d[1][0].cross(d[0][1]);
  const double su = d[1][0].norm();
  const double sv = d[0][1].norm();
  // Degenerate where one derivative vanishes (a collapsed edge) or the two are parallel.
  if (std::min(su, sv) > 1e-9 * std::max(su, sv) && n.norm() > 1e-9 * su * sv) return n.normalized();
  // A collapsed edge (a pole): where Sv vanishes along u = u*, Sv ≈ (u − u*)·Suv nearby, so
  // the limit normal from inside the domain is ±Su × Suv; likewise ±Suv × Sv where Su vanishes.
  const double uc = 0.5 * (u0 + u1);
  const double vc = 0.5 * (v0 + v1);
  const auto d2 = derivatives(u, v, 2);
  Eigen::Vector3d limit = Eigen::Vector3d::Zero();
  if (sv <= 1e-9 * su) {
    limit = (uc >= u ? 1.0 : -1.0) * d2[1][0].cross(d2[1][1]);
  } else if (su <= 1e-9 * sv) {
    limit = (vc >= v ? 1.0 : -1.0) * d2[1][1].cross(d2[0][1]);
  }
  if (limit.norm() > 0.0 && limit.allFinite()) return limit.normalized();
  // Otherwise step a little towards the middle of the domain and take the normal there.
  for (double t = 1e-7; t < 0.1; t *= 10.0) {
    const auto e = derivatives(u + t * (uc - u), v + t * (vc - v), 1);
    const Eigen::Vector3d m = e[1][0].cross(e[0][1]);
    if (m.norm() > 0.0 && std::isfinite(m.norm())) return m.normalized();
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace sartor::geom::nurbs
