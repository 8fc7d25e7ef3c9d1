// Girths on analytic prisms meshed at about 2 × 5 mm: an ellipse (Ramanujan's perimeter), a
// superellipse (a dense numerical perimeter) and two overlapping circles with a notch front
// and back (hull perimeter 2πR + 4d in closed form) — clean, with 1 mm Gaussian noise on the
// vertices, and with a 40 mm hole; the error against the number of type-value points.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/girth.hpp"
#include "sartor/geom/polygon_mesh.hpp"

using namespace sartor::geom;
using sartor::testing::cylinder;
using sartor::testing::ellipsePerimeter;

namespace {

using Outline = std::function<Eigen::Vector2d(double t)>;  // t in [0, 1), counter-clockwise in (x, z)

// A closed prism along Y from 0 to 300 mm with the outline sampled at n points and rings
// every 5 mm; caps fanned from the centre.
TriangleMesh prism(const Outline& outline, int n) {
  const int rings = 61;
  TriangleMesh m;
  m.vertices.resize(rings * n + 2, 3);
  for (int r = 0; r < rings; ++r) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = outline(static_cast<double>(i) / n);
      m.vertices.row(r * n + i) << p.x(), 5.0 * r, p.y();
    }
  }
  m.vertices.row(rings * n) << 0, 0, 0;
  m.vertices.row(rings * n + 1) << 0, 300, 0;
  std::vector<Eigen::Vector3i> f;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int i = 0; i < n; ++i) {
      const int a = r * n + i, b = r * n + (i + 1) % n, c = (r + 1) * n + (i + 1) % n, d = (r + 1) * n + i;
      f.emplace_back(a, c, b), f.emplace_back(a, d, c);
    }
  }
  for (int i = 0; i < n; ++i) {
    f.emplace_back(rings * n, i, (i + 1) % n);
    f.emplace_back(rings * n + 1, (rings - 1) * n + (i + 1) % n, (rings - 1) * n + i);
  }
  m.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t k = 0; k < f.size(); ++k) m.faces.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  return m;
}

double densePerimeter(const Outline& outline) {
  const int n = 2000000;
  double length = 0.0;
  Eigen::Vector2d previous = outline(0.0);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector2d p = outline(static_cast<double>(i % n) / n);
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

const double kA = 160.0, kB = 110.0;
Eigen::Vector2d ellipse(double t) { return {kA * std::cos(2 * std::numbers::pi * t), kB * std::sin(2 * std::numbers::pi * t)}; }

Eigen::Vector2d superellipse(double t) {  // |x/a|^2.5 + |z/b|^2.5 = 1
  const double th = 2 * std::numbers::pi * t, c = std::cos(th), s = std::sin(th);
  const auto sp = [](double v) { return std::copysign(std::pow(std::abs(v), 2.0 / 2.5), v); };
  return {150.0 * sp(c), 120.0 * sp(s)};
}

// Two circles of radius R about (±d, 0): notches at x = 0, front and back. Parameterized by
// the angle about the origin; the outline is the farther of the two circles along each ray.
const double kR = 100.0, kD = 60.0;
Eigen::Vector2d peanut(double t) {
  const double th = 2 * std::numbers::pi * t;
  const Eigen::Vector2d u(std::cos(th), std::sin(th));
  double best = 0.0;
  for (double cx : {-kD, kD}) {
    // |s u − (cx, 0)| = R, the larger root s.
    const double bcoef = -2 * cx * u.x(), c = cx * cx - kR * kR;
    best = std::max(best, (-bcoef + std::sqrt(bcoef * bcoef - 4 * c)) / 2);
  }
  return best * u;
}
const double kPeanutHull = 2 * std::numbers::pi * kR + 4 * kD;
const double kPeanutRaw = 4 * kR * (std::numbers::pi - std::acos(kD / kR));

Girth girthAt(const TriangleMesh& mesh, double y, const GirthOptions& options = {}) {
  const Section s = sectionMesh(mesh, Plane::horizontal(y));
  const auto loop = largestLoop(s);
  if (!loop) throw sartor::InvalidInput("no loop");
  return measureGirth(s.contours[*loop], s.plane, options);
}

void addNoise(TriangleMesh& mesh, double sigma, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) mesh.vertices.row(i) += Eigen::RowVector3d(noise(random), noise(random), noise(random));
}

void print(const char* what, const Girth& g, double truth) {
  std::printf("%-28s raw %8.3f  nurbs %8.3f  convex %8.3f  lsq %8.3f  (%s, rms %.3f)  truth %8.3f  convex error %+.3f mm\n", what,
              g.rawLength, g.nurbsLength, g.convexLength, g.lsqLength.value_or(NAN), std::string(toString(g.fit)).c_str(), g.fitRms,
              truth, g.convexLength - truth);
}

}  // namespace

TEST(Girth, EllipseCleanIsWithinHalfAMillimetre) {
  const TriangleMesh mesh = prism(ellipse, 420);  // edges about 2.0 mm around
  const Girth g = girthAt(mesh, 152.5);
  print("ellipse 160 x 110", g, ellipsePerimeter(kA, kB));
  EXPECT_EQ(g.fit, GirthFit::Interpolation);
  EXPECT_NEAR(g.convexLength, ellipsePerimeter(kA, kB), 0.5);
  EXPECT_NEAR(g.nurbsLength, ellipsePerimeter(kA, kB), 0.5);
  EXPECT_NEAR(g.rawLength, ellipsePerimeter(kA, kB), 0.5);
  ASSERT_TRUE(g.lsqLength.has_value());
  // Split-and-integrate is the coarse method: z = f(x) cannot follow the vertical tangents at
  // the split points, so it reads short; it is reported to be compared, within 4 % here.
  EXPECT_NEAR(*g.lsqLength, ellipsePerimeter(kA, kB), 0.04 * ellipsePerimeter(kA, kB));
  EXPECT_LT(*g.lsqLength, ellipsePerimeter(kA, kB));
}

TEST(Girth, SuperellipseCleanIsWithinHalfAMillimetre) {
  const TriangleMesh mesh = prism(superellipse, 400);
  const double truth = densePerimeter(superellipse);
  const Girth g = girthAt(mesh, 100.0);
  print("superellipse n=2.5", g, truth);
  EXPECT_NEAR(g.convexLength, truth, 0.5);
}

TEST(Girth, TheNotchIsSpannedLikeATape) {
  const TriangleMesh mesh = prism(peanut, 480);
  const Girth g = girthAt(mesh, 150.0);
  print("two circles, notched", g, kPeanutHull);
  EXPECT_NEAR(g.convexLength, kPeanutHull, 0.5);
  EXPECT_NEAR(g.rawLength - g.convexLength, kPeanutRaw - kPeanutHull, 1.0);
  EXPECT_NEAR(g.rawConvexLength, kPeanutHull, 0.5);
}

TEST(Girth, OneMillimetreOfNoiseIsSmoothedToWithinTwo) {
  for (auto [name, outline, truth] : {std::tuple{"ellipse + noise", Outline(ellipse), ellipsePerimeter(kA, kB)},
                                      std::tuple{"notched + noise", Outline(peanut), kPeanutHull}}) {
    TriangleMesh mesh = prism(outline, 420);
    addNoise(mesh, 1.0, 17);
    const Girth g = girthAt(mesh, 152.5);
    print(name, g, truth);
    EXPECT_EQ(g.fit, GirthFit::Approximation) << name;
    EXPECT_NEAR(g.convexLength, truth, 2.0) << name;
    std::printf("%-28s the plain hull of the noisy polyline is %+.3f mm off\n", name, g.rawConvexLength - truth);
  }
}

// A noisy loop with points repeated next to themselves (two vertices at one place) measures as
// the loop without the repeats: the fits see one point where there are two.
TEST(Girth, PointsRepeatedInTheLoopCountOnce) {
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Eigen::Vector2d> loop;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d p = ellipse(k / 400.0);
    loop.push_back(p + Eigen::Vector2d(noise(random), noise(random)));
  }
  std::vector<Eigen::Vector2d> repeated;
  for (size_t k = 0; k < loop.size(); ++k) {
    repeated.push_back(loop[k]);
    if (k % 37 == 0) repeated.push_back(loop[k]);
  }
  repeated.push_back(loop.front());  // closed by repeating the first
  const Girth once = measureGirth2d(loop), twice = measureGirth2d(repeated);
  EXPECT_EQ(once.fit, GirthFit::Approximation);
  EXPECT_NEAR(twice.convexLength, once.convexLength, 1e-9);
  EXPECT_NEAR(once.convexLength, ellipsePerimeter(kA, kB), 2.0);
}

TEST(Girth, AFortyMillimetreHoleIsBridgedToWithinThree) {
  TriangleMesh mesh = prism(ellipse, 420);
  // Take out the faces over 40 mm of the side (x > 0, |z| < 20) around the section's height.
  std::vector<int> keep;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += mesh.vertices.row(mesh.faces(f, k)).transpose() / 3.0;
    if (!(c.x() > 0 && std::abs(c.z()) < 20 && std::abs(c.y() - 152.5) < 30)) keep.push_back(static_cast<int>(f));
  }
  Triangles faces(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) faces.row(static_cast<Eigen::Index>(i)) = mesh.faces.row(keep[i]);
  mesh.faces = faces;
  const Section s = sectionMesh(mesh, Plane::horizontal(152.5));
  ASSERT_EQ(s.contours.size(), 1u);
  EXPECT_EQ(s.contours[0].kind, ContourKind::Bridged);
  const Girth g = measureGirth(s.contours[0], s.plane);
  print("ellipse, 40 mm hole", g, ellipsePerimeter(kA, kB));
  std::printf("bridged %.2f mm\n", s.contours[0].bridgedLength);
  EXPECT_NEAR(g.convexLength, ellipsePerimeter(kA, kB), 3.0);
}

TEST(Girth, ErrorAgainstTheNumberOfTypeValuePoints) {
  const TriangleMesh ellipseMesh = prism(ellipse, 420);
  const TriangleMesh notched = prism(peanut, 480);
  std::printf("type-value points   ellipse nurbs / convex error (mm)    notched convex error (mm)\n");
  double error30 = 0;
  for (int n : {10, 20, 30, 60, 120}) {
    GirthOptions options;
    options.typeValuePoints = n;
    options.approximationControlPoints = std::min(n, 30);
    const Girth e = girthAt(ellipseMesh, 152.5, options);
    const Girth p = girthAt(notched, 150.0, options);
    std::printf("%5d              %+9.4f / %+9.4f                 %+9.4f\n", n, e.nurbsLength - ellipsePerimeter(kA, kB),
                e.convexLength - ellipsePerimeter(kA, kB), p.convexLength - kPeanutHull);
    if (n == 30) error30 = std::abs(e.convexLength - ellipsePerimeter(kA, kB));
  }
  EXPECT_LT(error30, 0.5);
}

TEST(Girth, AnOpenContourIsRefused) {
  SectionContour open;
  open.kind = ContourKind::Open;
  for (int i = 0; i < 20; ++i) open.points.emplace_back(i, 0, 0);
  EXPECT_THROW((void)measureGirth(open, Plane::horizontal(0)), sartor::InvalidInput);
}
