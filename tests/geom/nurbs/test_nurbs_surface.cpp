// NURBS surfaces: closed forms (a sphere and a torus of revolution), OpenCASCADE's
// Geom_BSplineSurface as the oracle on random nets, finite differences, bad input.
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sartor/geom/error.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"
#include "sartor/geom/nurbs/skinning.hpp"
#include "sartor/geom/nurbs/surface.hpp"
#include "sartor/geom/nurbs/surface_boundary.hpp"
#include "sartor/geom/nurbs/surface_tessellation.hpp"

using namespace sartor::geom;
using namespace sartor::geom::nurbs;

namespace {

const double kHalfRoot2 = std::sqrt(0.5);

// The full circle as 9 rational-quadratic control points on the unit square (NURBS Book
// Ex. 7.2): knots, 2D points and weights.
struct Circle {
  Knots knots{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  std::vector<Eigen::Vector2d> points{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  std::vector<double> weights{1, kHalfRoot2, 1, kHalfRoot2, 1, kHalfRoot2, 1, kHalfRoot2, 1};
};

// A profile (r(t), y(t)) with weights revolved about the Y axis: P_ij = (r_i x_j, y_i, r_i y_j)
// on the circle's square, w_ij = w_i · w_j. The construction of The NURBS Book §8.5, written
// out here independently of the library.
Surface revolve(const Knots& profileKnots, const std::vector<Eigen::Vector2d>& profile,
                     const std::vector<double>& profileWeights) {
  const Circle c;
  const int n = static_cast<int>(profile.size());
  Vertices net(n * 9, 3);
  Eigen::VectorXd w(n * 9);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 9; ++j) {
      net.row(i * 9 + j) << profile[static_cast<size_t>(i)].x() * c.points[static_cast<size_t>(j)].x(),
          profile[static_cast<size_t>(i)].y(), profile[static_cast<size_t>(i)].x() * c.points[static_cast<size_t>(j)].y();
      w[i * 9 + j] = profileWeights[static_cast<size_t>(i)] * c.weights[static_cast<size_t>(j)];
    }
  }
  return Surface(2, 2, profileKnots, c.knots, n, 9, net, w);
}

// Sphere of radius r about the origin: a semicircle from the south to the north pole.
Surface sphere(double r) {
  return revolve({0, 0, 0, 0.5, 0.5, 1, 1, 1}, {{0, -r}, {r, -r}, {r, 0}, {r, r}, {0, r}},
                 {1, kHalfRoot2, 1, kHalfRoot2, 1});
}

// Torus: a tube of radius a around a circle of radius R in the XZ plane.
Surface torus(double R, double a) {
  const Circle c;
  std::vector<Eigen::Vector2d> profile;
  for (const auto& p : c.points) profile.emplace_back(R + a * p.x(), a * p.y());
  return revolve(c.knots, profile, c.weights);
}

// A random clamped knot vector: n points of degree p, interior knots with multiplicity ≤ p.
Knots randomKnots(int n, int p, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Knots interior;
  while (static_cast<int>(interior.size()) < n - p - 1) {
    const double k = unit(random);
    const int copies = std::min<int>(1 + static_cast<int>(unit(random) * 2), n - p - 1 - static_cast<int>(interior.size()));
    for (int c = 0; c < std::min(copies, p); ++c) interior.push_back(k);
  }
  std::sort(interior.begin(), interior.end());
  Knots knots(static_cast<size_t>(p) + 1, -2.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<size_t>(p) + 1, 3.0);
  for (double& k : knots) k = k < 0 ? 0.0 : (k > 1 ? 1.0 : k);  // ends at 0 and 1
  return knots;
}

Surface randomSurface(int p, int q, int nu, int nv, std::mt19937& random) {
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0), weight(0.3, 3.0);
  Vertices net(nu * nv, 3);
  Eigen::VectorXd w(nu * nv);
  for (int k = 0; k < nu * nv; ++k) {
    net.row(k) << coordinate(random), coordinate(random), coordinate(random);
    w[k] = weight(random);
  }
  return Surface(p, q, randomKnots(nu, p, random), randomKnots(nv, q, random), nu, nv, net, w);
}

// The same surface as an OpenCASCADE Geom_BSplineSurface.
Handle(Geom_BSplineSurface) toOcct(const Surface& s) {
  TColgp_Array2OfPnt poles(1, s.nPointsU(), 1, s.nPointsV());
  TColStd_Array2OfReal weights(1, s.nPointsU(), 1, s.nPointsV());
  for (int i = 0; i < s.nPointsU(); ++i) {
    for (int j = 0; j < s.nPointsV(); ++j) {
      const Eigen::Vector3d p = s.controlPoint(i, j);
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x(), p.y(), p.z()));
      weights.SetValue(i + 1, j + 1, s.weight(i, j));
    }
  }
  const auto distinct = [](const Knots& knots, TColStd_Array1OfReal*& values, TColStd_Array1OfInteger*& mults) {
    std::vector<double> v;
    std::vector<int> m;
    for (double k : knots) {
      if (!v.empty() && k == v.back()) {
        ++m.back();
      } else {
        v.push_back(k), m.push_back(1);
      }
    }
    values = new TColStd_Array1OfReal(1, static_cast<int>(v.size()));
    mults = new TColStd_Array1OfInteger(1, static_cast<int>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) values->SetValue(static_cast<int>(i) + 1, v[i]), mults->SetValue(static_cast<int>(i) + 1, m[i]);
  };
  TColStd_Array1OfReal *uk = nullptr, *vk = nullptr;
  TColStd_Array1OfInteger *um = nullptr, *vm = nullptr;
  distinct(s.knotsU(), uk, um);
  distinct(s.knotsV(), vk, vm);
  Handle(Geom_BSplineSurface) occt = new Geom_BSplineSurface(poles, weights, *uk, *vk, *um, *vm, s.degreeU(), s.degreeV());
  delete uk, delete vk, delete um, delete vm;
  return occt;
}

Eigen::Vector3d eig(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Eigen::Vector3d eig(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

}  // namespace

TEST(NurbsSurface, SphereOfRevolutionIsExact) {
  const double r = 100.0;
  const Surface s = sphere(r);
  double worstRadius = 0.0, worstNormal = 0.0;
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const double u = i / 200.0, v = j / 200.0;
      const Eigen::Vector3d p = s.point(u, v);
      worstRadius = std::max(worstRadius, std::abs(p.norm() - r));
      worstNormal = std::max(worstNormal, (s.normal(u, v) - p / p.norm()).norm());
    }
  }
  std::printf("sphere r=100 mm: max radius error %.2e mm, max normal error %.2e (incl. poles)\n", worstRadius, worstNormal);
  EXPECT_LT(worstRadius, 1e-10);
  EXPECT_LT(worstNormal, 1e-9);
}

TEST(NurbsSurface, TorusOfRevolutionIsExact) {
  const double R = 300.0, a = 80.0;
  const Surface s = torus(R, a);
  double worst = 0.0;
  for (int i = 0; i <= 150; ++i) {
    for (int j = 0; j <= 150; ++j) {
      const Eigen::Vector3d p = s.point(i / 150.0, j / 150.0);
      const double ring = std::hypot(p.x(), p.z());
      worst = std::max(worst, std::abs(std::hypot(ring - R, p.y()) - a));
    }
  }
  std::printf("torus R=300 a=80 mm: max tube radius error %.2e mm\n", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(NurbsSurface, AgreesWithOpenCascadeOnRandomNets) {
  std::mt19937 random(2024);
  double worst[3] = {0, 0, 0};
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 1 + trial % 4, q = 1 + (trial / 4) % 4;
    const Surface s = randomSurface(p, q, p + 3 + trial % 5, q + 2 + trial % 7, random);
    const Handle(Geom_BSplineSurface) occt = toOcct(s);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 50; ++k) {
      const double u = unit(random), v = unit(random);
      gp_Pnt P;
      gp_Vec Du, Dv, Duu, Dvv, Duv;
      occt->D2(u, v, P, Du, Dv, Duu, Dvv, Duv);
      const auto d = s.derivatives(u, v, 2);
      const double size = 100.0;
      worst[0] = std::max(worst[0], (s.point(u, v) - eig(P)).norm() / size);
      worst[0] = std::max(worst[0], (d[0][0] - eig(P)).norm() / size);
      worst[1] = std::max({worst[1], (d[1][0] - eig(Du)).norm() / std::max(size, eig(Du).norm()),
                           (d[0][1] - eig(Dv)).norm() / std::max(size, eig(Dv).norm())});
      worst[2] = std::max({worst[2], (d[2][0] - eig(Duu)).norm() / std::max(size, eig(Duu).norm()),
                           (d[1][1] - eig(Duv)).norm() / std::max(size, eig(Duv).norm()),
                           (d[0][2] - eig(Dvv)).norm() / std::max(size, eig(Dvv).norm())});
    }
  }
  std::printf("vs Geom_BSplineSurface: relative error D0 %.2e, D1 %.2e, D2 %.2e\n", worst[0], worst[1], worst[2]);
  EXPECT_LT(worst[0], 1e-9);
  EXPECT_LT(worst[1], 1e-9);
  EXPECT_LT(worst[2], 1e-9);
}

TEST(NurbsSurface, DerivativesMatchFiniteDifferences) {
  std::mt19937 random(99);
  const Surface s = randomSurface(3, 3, 8, 7, random);
  const double h = 1e-6;
  for (double u : {0.13, 0.5, 0.77}) {
    for (double v : {0.21, 0.64}) {
      const auto d = s.derivatives(u, v, 1);
      const Eigen::Vector3d fu = (s.point(u + h, v) - s.point(u - h, v)) / (2 * h);
      const Eigen::Vector3d fv = (s.point(u, v + h) - s.point(u, v - h)) / (2 * h);
      EXPECT_LT((d[1][0] - fu).norm(), 1e-5 * std::max(1.0, fu.norm()));
      EXPECT_LT((d[0][1] - fv).norm(), 1e-5 * std::max(1.0, fv.norm()));
    }
  }
}

TEST(NurbsSurface, TessellationMeetsTheChordalTolerance) {
  const double r = 100.0;
  for (double tolerance : {1.0, 0.1, 0.01}) {
    const SurfaceTessellation t = tessellate(sphere(r), {.chordalTolerance = tolerance});
    double worstEdge = 0.0, worstVertex = 0.0, worstNormal = 0.0;
    for (Eigen::Index f = 0; f < t.mesh.nFaces(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d a = t.mesh.vertices.row(t.mesh.faces(f, k));
        const Eigen::Vector3d b = t.mesh.vertices.row(t.mesh.faces(f, (k + 1) % 3));
        worstEdge = std::max(worstEdge, r - (0.5 * (a + b)).norm());
      }
    }
    for (Eigen::Index i = 0; i < t.mesh.nVertices(); ++i) {
      const Eigen::Vector3d p = t.mesh.vertices.row(i);
      worstVertex = std::max(worstVertex, std::abs(p.norm() - r));
      worstNormal = std::max(worstNormal, (Eigen::Vector3d(t.normals.row(i)) - p.normalized()).norm());
    }
    std::printf("sphere at tolerance %.2f mm: %dx%d grid, max edge sag %.4f mm, vertex error %.1e, normal error %.1e\n",
                tolerance, t.segmentsU, t.segmentsV, worstEdge, worstVertex, worstNormal);
    EXPECT_LE(worstEdge, tolerance);
    EXPECT_LT(worstVertex, 1e-10);
    EXPECT_LT(worstNormal, 1e-9);
    // Outward: the triangles' winding agrees with the normals.
    const Eigen::Vector3d a = t.mesh.vertices.row(t.mesh.faces(t.mesh.nFaces() / 2, 0));
    const Eigen::Vector3d b = t.mesh.vertices.row(t.mesh.faces(t.mesh.nFaces() / 2, 1));
    const Eigen::Vector3d c = t.mesh.vertices.row(t.mesh.faces(t.mesh.nFaces() / 2, 2));
    EXPECT_GT((b - a).cross(c - a).dot(a), 0.0);
  }
}

namespace {

namespace reference {

// The tessellation as it was before its points were shared between the checks, with
// Surface::point(u, v) for every point: the oracle that the faster one gives the same grids
// and the same vertices, bit for bit.
std::vector<double> initialGrid(const Knots& knots, double lo, double hi, int perSpan) {
  std::vector<double> distinct;
  for (double k : knots) {
    if (k >= lo && k <= hi && (distinct.empty() || k > distinct.back())) distinct.push_back(k);
  }
  std::vector<double> grid;
  for (size_t i = 0; i + 1 < distinct.size(); ++i) {
    for (int s = 0; s < perSpan; ++s) grid.push_back(distinct[i] + (distinct[i + 1] - distinct[i]) * s / perSpan);
  }
  grid.push_back(distinct.back());
  return grid;
}

bool refine(const Surface& s, std::vector<double>& grid, const std::vector<double>& other, bool alongU,
            double tolerance, double maxEdge, int maxSegments) {
  std::vector<double> next{grid.front()};
  bool split = false;
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    const double a = grid[i];
    const double b = grid[i + 1];
    const double mid = 0.5 * (a + b);
    double sag = 0.0;
    bool tooLong = false;
    for (size_t j = 0; j < other.size() && sag <= tolerance && !tooLong; ++j) {
      const double t = other[j];
      const auto at = [&](double x) { return alongU ? s.point(x, t) : s.point(t, x); };
      sag = std::max(sag, (at(mid) - 0.5 * (at(a) + at(b))).norm());
      tooLong = maxEdge > 0.0 && (at(b) - at(a)).norm() > maxEdge;
      if (j + 1 < other.size()) {
        const double tm = 0.5 * (other[j] + other[j + 1]);
        const auto atm = [&](double x) { return alongU ? s.point(x, tm) : s.point(tm, x); };
        sag = std::max(sag, (atm(mid) - 0.5 * (atm(a) + atm(b))).norm());
      }
    }
    if ((sag > tolerance || tooLong) && static_cast<int>(grid.size()) + static_cast<int>(i) < maxSegments) {
      next.push_back(mid);
      split = true;
    }
    next.push_back(b);
  }
  grid = std::move(next);
  return split;
}

bool refineDiagonals(const Surface& s, std::vector<double>& us, std::vector<double>& vs, double tolerance,
                     int maxSegments) {
  std::vector<char> splitU(us.size(), 0);
  std::vector<char> splitV(vs.size(), 0);
  bool any = false;
  for (size_t i = 0; i + 1 < us.size(); ++i) {
    for (size_t j = 0; j + 1 < vs.size(); ++j) {
      const Eigen::Vector3d mid = s.point(0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1]));
      const Eigen::Vector3d chord = 0.5 * (s.point(us[i], vs[j]) + s.point(us[i + 1], vs[j + 1]));
      if ((mid - chord).norm() > tolerance) splitU[i] = splitV[j] = 1, any = true;
    }
  }
  const auto apply = [maxSegments](std::vector<double>& grid, const std::vector<char>& split) {
    std::vector<double> next{grid.front()};
    for (size_t i = 0; i + 1 < grid.size(); ++i) {
      if (split[i] && static_cast<int>(grid.size() + next.size()) < 2 * maxSegments) next.push_back(0.5 * (grid[i] + grid[i + 1]));
      next.push_back(grid[i + 1]);
    }
    grid = std::move(next);
  };
  apply(us, splitU);
  apply(vs, splitV);
  return any;
}

struct Grid {
  std::vector<double> us, vs;
  Vertices vertices;
};

Grid tessellate(const Surface& surface, const TessellationOptions& options) {
  const auto [u0, u1] = surface.domainU();
  const auto [v0, v1] = surface.domainV();
  Grid g;
  g.us = initialGrid(surface.knotsU(), u0, u1, surface.degreeU() > 1 ? 2 : 1);
  g.vs = initialGrid(surface.knotsV(), v0, v1, surface.degreeV() > 1 ? 2 : 1);
  for (int pass = 0; pass < 32; ++pass) {
    const bool splitU = refine(surface, g.us, g.vs, true, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    const bool splitV = refine(surface, g.vs, g.us, false, options.chordalTolerance, options.maxEdgeLength, options.maxSegmentsPerDirection);
    if (splitU || splitV) continue;
    if (!refineDiagonals(surface, g.us, g.vs, options.chordalTolerance, options.maxSegmentsPerDirection)) break;
  }
  const size_t nv = g.vs.size();
  g.vertices.resize(static_cast<Eigen::Index>(g.us.size() * nv), 3);
  for (size_t i = 0; i < g.us.size(); ++i) {
    for (size_t j = 0; j < nv; ++j) g.vertices.row(static_cast<Eigen::Index>(i * nv + j)) = surface.point(g.us[i], g.vs[j]);
  }
  return g;
}

}  // namespace reference

// A closed loft of ellipse-like sections (a wobbly tube), each interpolated with centripetal
// parameters so the sections' knots differ and the merged u knots are uneven, as are the
// centripetal v knots across the unevenly spaced sections.
Surface wobblyTube() {
  std::vector<Curve> sections;
  const std::vector<double> heights{0.0, 35.0, 60.0, 130.0, 150.0, 260.0};
  for (size_t k = 0; k < heights.size(); ++k) {
    const int n = 14 + static_cast<int>(k % 3) * 3;
    Eigen::MatrixXd points(n, 3);
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * (i + 0.3 * std::sin(i * 1.7 + k)) / n;
      const double a = 80.0 + 15.0 * std::sin(0.02 * heights[k]);
      const double b = 45.0 + 10.0 * std::cos(0.03 * heights[k]);
      points.row(i) << a * std::cos(t) * (1.0 + 0.08 * std::cos(3 * t)), heights[k], b * std::sin(t) + 4.0 * k;
    }
    sections.push_back(interpolateClosed(points, 3, Parameterization::Centripetal).curve);
  }
  return skin(sections).surface;
}

// A twisted bilinear patch (a hyperbolic paraboloid), 300 mm × 200 mm.
Surface bilinearPatch() {
  Vertices net(4, 3);
  net << 0, 0, 0, 0, 200, 40, 300, 0, 60, 300, 200, -20;
  return Surface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, net);
}

}  // namespace

TEST(NurbsSurface, TessellationIsTheSameAsPointByPoint) {
  std::mt19937 random(7);
  const std::vector<std::pair<const char*, Surface>> surfaces{
      {"sphere", sphere(100.0)},
      {"wobbly tube", wobblyTube()},
      {"bilinear patch", bilinearPatch()},
      {"random (2, 3)", randomSurface(2, 3, 7, 9, random)},
      {"random (3, 1)", randomSurface(3, 1, 6, 4, random)},
      {"random (4, 2)", randomSurface(4, 2, 8, 5, random)}};  // beyond the unrolled degrees
  for (const auto& [name, surface] : surfaces) {
    for (double tolerance : {0.5, 1.0, 2.0}) {
      for (double maxEdge : {0.0, 15.0}) {
        for (int maxSegments : {4096, 40}) {  // 40: where the cap on the segments stops a split
          if (maxSegments == 40 && tolerance != 1.0) continue;
          const TessellationOptions options{.chordalTolerance = tolerance, .maxSegmentsPerDirection = maxSegments,
                                            .maxEdgeLength = maxEdge, .normals = false};
          const SurfaceTessellation t = tessellate(surface, options);
          const reference::Grid r = reference::tessellate(surface, options);
          SCOPED_TRACE(std::string(name) + " at " + std::to_string(tolerance) + " mm, longest edge " + std::to_string(maxEdge) +
                       " mm, " + std::to_string(maxSegments) + " segments");
          ASSERT_EQ(t.segmentsU, static_cast<int>(r.us.size()) - 1);
          ASSERT_EQ(t.segmentsV, static_cast<int>(r.vs.size()) - 1);
          ASSERT_EQ(t.mesh.vertices.rows(), r.vertices.rows());
          Eigen::Index differing = 0;
          for (Eigen::Index k = 0; k < r.vertices.rows(); ++k) {
            for (int c = 0; c < 3; ++c) differing += t.mesh.vertices(k, c) != r.vertices(k, c);
          }
          EXPECT_EQ(differing, 0);
          const Eigen::Index nv = static_cast<Eigen::Index>(r.vs.size());
          ASSERT_EQ(t.mesh.faces.rows(), 2 * (t.segmentsU) * (t.segmentsV));
          EXPECT_EQ(t.mesh.faces.row(0), Eigen::RowVector3i(0, static_cast<int>(nv), static_cast<int>(nv) + 1));
        }
      }
    }
  }
  // With normals: the same vertices, and the normal of each grid point.
  const Surface s = sphere(100.0);
  const SurfaceTessellation t = tessellate(s, {.chordalTolerance = 0.5});
  const reference::Grid r = reference::tessellate(s, {.chordalTolerance = 0.5});
  EXPECT_TRUE(t.mesh.vertices == r.vertices);
  for (size_t i = 0; i < r.us.size(); ++i) {
    for (size_t j = 0; j < r.vs.size(); ++j) {
      EXPECT_TRUE(Eigen::Vector3d(t.normals.row(static_cast<Eigen::Index>(i * r.vs.size() + j))) == s.normal(r.us[i], r.vs[j]));
    }
  }
}

TEST(NurbsSurface, PointFromBasisIsBitForBitPoint) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);  // past the ends too: clamped
  for (const auto& [p, q] : std::vector<std::pair<int, int>>{{1, 1}, {2, 3}, {3, 3}, {3, 2}, {4, 2}, {2, 5}}) {
    const Surface s = randomSurface(p, q, p + 5, q + 4, random);
    std::vector<double> Nu(static_cast<size_t>(p) + 1), Nv(static_cast<size_t>(q) + 1);
    for (int k = 0; k < 200; ++k) {
      const double u = k == 0 ? 1.0 : unit(random);
      const double v = k == 0 ? 1.0 : unit(random);
      const int spanU = s.basisU(u, Nu);
      const int spanV = s.basisV(v, Nv);
      std::vector<double> rows(4 * static_cast<size_t>(s.nPointsU()));
      for (int i = 0; i < s.nPointsU(); ++i) s.rowSum(i, spanV, Nv, &rows[4 * static_cast<size_t>(i)]);
      EXPECT_TRUE(s.point(spanU, Nu, rows.data()) == s.point(u, v)) << "degrees (" << p << ", " << q << ") at " << u << ", " << v;
    }
  }
}

TEST(NurbsSurface, BadDefinitionsAreRejectedWithAReason) {
  const Knots k{0, 0, 1, 1};
  Vertices net = Vertices::Zero(4, 3);
  EXPECT_NO_THROW(Surface(1, 1, k, k, 2, 2, net));
  EXPECT_THROW(Surface(1, 1, k, k, 2, 3, net), sartor::InvalidInput);               // count mismatch
  EXPECT_THROW(Surface(1, 1, {0, 0, 1, 1, 1}, k, 2, 2, net), sartor::InvalidInput);  // knot count
  EXPECT_THROW(Surface(1, 1, {0, 1, 0, 1}, k, 2, 2, net), sartor::InvalidInput);     // decreasing
  EXPECT_THROW(Surface(0, 1, {0, 1}, k, 2, 2, net), sartor::InvalidInput);           // degree 0
  EXPECT_THROW(Surface(2, 1, {0, 0, 0, 1, 1, 1}, k, 2, 2, net), sartor::InvalidInput);  // too few points
  EXPECT_THROW(Surface(1, 1, k, k, 2, 2, net, Eigen::Vector4d(1, 1, 0, 1)), sartor::InvalidInput);
  Vertices bad = net;
  bad(2, 1) = std::nan("");
  EXPECT_THROW(Surface(1, 1, k, k, 2, 2, bad), sartor::InvalidInput);
  try {
    Surface(1, 1, k, k, 2, 2, net, Eigen::Vector4d(1, 1, -2, 1));
  } catch (const sartor::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos) << e.what();
  }
}

namespace {

// A straight profile from (r0, y0) to (r1, y1) as a degree-2 curve, revolved.
Surface revolvedSegment(Eigen::Vector2d from, Eigen::Vector2d to) {
  return revolve({0, 0, 0, 1, 1, 1}, {from, 0.5 * (from + to), to}, {1, 1, 1});
}

}  // namespace

TEST(SurfaceBoundary, HemispheresMeetExactlyAndSmoothlyAtTheEquator) {
  const double r = 100.0;
  const Surface south = revolve({0, 0, 0, 1, 1, 1}, {{0, -r}, {r, -r}, {r, 0}}, {1, kHalfRoot2, 1});
  const Surface north = revolve({0, 0, 0, 1, 1, 1}, {{r, 0}, {r, r}, {0, r}}, {1, kHalfRoot2, 1});
  const auto join = compareBoundaries(south, SurfaceSide::UMax, north, SurfaceSide::UMin);
  std::printf("hemispheres at the equator: max gap %.2e mm, max normal angle %.2e deg\n", join.maxGap, join.maxNormalAngleDeg);
  EXPECT_LT(join.maxGap, 1e-10);
  EXPECT_LT(join.maxNormalAngleDeg, 1e-6);
}

TEST(SurfaceBoundary, AGapAndACreaseAreMeasured) {
  const double r = 100.0, h = 200.0;
  const Surface wall = revolvedSegment({r, 0}, {r, h});
  const Surface lifted = revolvedSegment({r, h + 0.5}, {0, h + 0.5});
  const auto gap = compareBoundaries(wall, SurfaceSide::UMax, lifted, SurfaceSide::UMin);
  EXPECT_NEAR(gap.maxGap, 0.5, 1e-9);
  EXPECT_NEAR(gap.rmsGap, 0.5, 1e-9);
  // A flat lid on a cylinder: a 90° crease all round.
  const Surface lid = revolvedSegment({r, h}, {0, h});
  const auto crease = compareBoundaries(wall, SurfaceSide::UMax, lid, SurfaceSide::UMin);
  std::printf("cylinder and lid: max gap %.2e mm, normal angle %.6f deg (exact 90)\n", crease.maxGap, crease.maxNormalAngleDeg);
  EXPECT_LT(crease.maxGap, 1e-10);
  EXPECT_NEAR(crease.maxNormalAngleDeg, 90.0, 1e-6);
}
