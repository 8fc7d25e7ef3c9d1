// Point-set processing and Poisson reconstruction (CGAL) against closed forms: a noisy ball
// with scattered outliers, its analytic normals, a lattice, a box with sharp edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/point_set.hpp"

using namespace sartor::geom;

namespace {

const Eigen::Vector3d kCentre(0.0, 1000.0, 0.0);
constexpr double kRadius = 150.0;
constexpr double kNoise = 0.5;  // mm, σ of the radial noise
constexpr int kSpherePoints = 20000;
constexpr int kOutliers = 200;

// The ball's surface sampled uniformly (directions from an isotropic Gaussian), each point
// moved along the radius by Gaussian noise.
struct NoisySphere {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> directions;  // the analytic normal (p − c)/|p − c|
};

const NoisySphere& noisySphere() {
  static const NoisySphere sphere = [] {
    NoisySphere s;
    std::mt19937 rng(20685);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int i = 0; i < kSpherePoints; ++i) {
      const Eigen::Vector3d u = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      s.points.push_back(kCentre + (kRadius + kNoise * gauss(rng)) * u);
      s.directions.push_back(u);
    }
    return s;
  }();
  return sphere;
}

// Uniform in the ball's bounding box scaled by 1.5 about its centre.
std::vector<Eigen::Vector3d> scatter(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.5 * kRadius, 1.5 * kRadius);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(kCentre + Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
  return out;
}

double offSphere(const Eigen::Vector3d& p) { return std::abs((p - kCentre).norm() - kRadius); }

// The q-quantile of the values (nearest rank).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())))];
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

OrientedPoints orientedSphere() {
  const NoisySphere& s = noisySphere();
  return {s.points, s.directions};
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The reconstruction of the oriented ball, made once for the tests that measure it. The
// distance bound is 0.15 × spacing (0.6 mm) rather than the default 0.375 (1.4 mm): the
// default's chords alone cut 1.0 % off the volume, which would hide the reconstruction's own
// error.
const TriangleMesh& poissonSphere() {
  static const TriangleMesh mesh = [] {
    const auto start = std::chrono::steady_clock::now();
    TriangleMesh m = poissonSurface(orientedSphere(), PoissonOptions{.distance = 0.15});
    std::printf("Poisson on %d points: %lld vertices, %lld faces, %.2f s\n", kSpherePoints, static_cast<long long>(m.nVertices()),
                static_cast<long long>(m.nFaces()), seconds(start));
    return m;
  }();
  return mesh;
}

// Distance from q to the surface of the axis-aligned box [lo, hi].
double offBox(const Eigen::Vector3d& q, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d outside = (lo - q).cwiseMax(q - hi).cwiseMax(0.0);
  if (outside.squaredNorm() > 0.0) return outside.norm();
  return (q - lo).cwiseMin(hi - q).minCoeff();
}

}  // namespace

TEST(PointSet, StatisticalOutliersAreTheScatterNotTheSphere) {
  std::vector<Eigen::Vector3d> points = noisySphere().points;
  const std::vector<Eigen::Vector3d> outliers = scatter(kOutliers);
  points.insert(points.end(), outliers.begin(), outliers.end());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::uint8_t> keep = statisticalInliers(points);
  const double time = seconds(start);
  ASSERT_EQ(keep.size(), points.size());
  // An outlier that happens to fall within a neighbourhood's reach of the ball (16 neighbours
  // on its 3.8 mm spacing span about 9 mm) has neighbour distances like the ball's own points
  // and no statistic of them can tell it apart: 4πr²·2h/(450 mm)³ = 12 % of the scatter lies
  // within h = 20 mm of the ball. Those beyond 25 mm must all go.
  constexpr double kReach = 25.0;
  int sphereDropped = 0, outliersDropped = 0, farOutliers = 0, farDropped = 0;
  for (int i = 0; i < kSpherePoints; ++i) sphereDropped += keep[static_cast<std::size_t>(i)] == 0;
  std::vector<double> keptOff;  // the kept outliers' distances to the ball
  for (int i = 0; i < kOutliers; ++i) {
    const bool dropped = keep[static_cast<std::size_t>(kSpherePoints + i)] == 0;
    const double off = offSphere(outliers[static_cast<std::size_t>(i)]);
    outliersDropped += dropped;
    if (!dropped) keptOff.push_back(off);
    if (off > kReach) ++farOutliers, farDropped += dropped;
  }
  std::sort(keptOff.begin(), keptOff.end());
  std::printf("%.2f s; outliers dropped %d of %d (%.1f %%), of those > %.0f mm off the ball %d of %d; ball points dropped %d of %d (%.2f %%)\n", time,
              outliersDropped, kOutliers, 100.0 * outliersDropped / kOutliers, kReach, farDropped, farOutliers, sphereDropped, kSpherePoints,
              100.0 * sphereDropped / kSpherePoints);
  std::printf("kept outliers' distances to the ball (mm):");
  for (const double d : keptOff) std::printf(" %.1f", d);
  std::printf("\n");
  EXPECT_EQ(farDropped, farOutliers);
  EXPECT_GE(outliersDropped, 0.85 * kOutliers);
  EXPECT_LT(sphereDropped, 0.02 * kSpherePoints);
}

TEST(PointSet, NormalsOfABallFollowTheAnalyticOnesTowardsTheViewpoints) {
  const NoisySphere& s = noisySphere();
  // Six scanners 600 mm from the centre along the axes; each point seen by the one it faces.
  std::vector<Eigen::Vector3d> cameras;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) cameras.push_back(kCentre + side * 600.0 * Eigen::Vector3d::Unit(axis));
  }
  std::vector<Eigen::Vector3d> viewpoints;
  for (const Eigen::Vector3d& u : s.directions) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < cameras.size(); ++c) {
      if ((cameras[c] - kCentre).dot(u) > (cameras[best] - kCentre).dot(u)) best = c;
    }
    viewpoints.push_back(cameras[best]);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector3d> normals = estimateNormals(s.points, viewpoints);
  const double time = seconds(start);
  ASSERT_EQ(normals.size(), s.points.size());
  std::vector<double> degrees;
  int outward = 0;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    EXPECT_NEAR(normals[i].norm(), 1.0, 1e-9);
    const double cos = std::clamp(normals[i].dot(s.directions[i]), -1.0, 1.0);
    outward += cos > 0.0;
    degrees.push_back(std::acos(cos) * 180.0 / std::numbers::pi);
  }
  std::printf("%.2f s; angle to the analytic normal: mean %.2f°, 95th percentile %.2f°, worst %.2f°; outward %d of %zu\n", time, mean(degrees),
              quantile(degrees, 0.95), *std::max_element(degrees.begin(), degrees.end()), outward, normals.size());
  EXPECT_LT(mean(degrees), 3.0);
  EXPECT_EQ(outward, static_cast<int>(normals.size()));
  // Seen from the centre, every normal turns inwards.
  const std::vector<Eigen::Vector3d> centre{kCentre};
  const std::vector<Eigen::Vector3d> inward = estimateNormals(s.points, centre);
  int inwards = 0;
  for (std::size_t i = 0; i < inward.size(); ++i) inwards += inward[i].dot(s.directions[i]) < 0.0;
  EXPECT_EQ(inwards, static_cast<int>(inward.size()));
}

TEST(PointSet, GridSimplifyKeepsOnePointPerCellOfALattice) {
  // The lattice of spacing 1 on [−5, 4]³ in cells of 2 aligned on the origin: per axis the
  // cells ⌊x/2⌋ = −3 … 2, six of them, the end ones holding one lattice plane.
  std::vector<Eigen::Vector3d> lattice;
  for (int x = -5; x <= 4; ++x) {
    for (int y = -5; y <= 4; ++y) {
      for (int z = -5; z <= 4; ++z) lattice.emplace_back(x, y, z);
    }
  }
  const std::vector<std::size_t> kept = gridSimplify(lattice, 2.0);
  std::set<std::tuple<int, int, int>> cells;
  for (const std::size_t i : kept) {
    const Eigen::Vector3d& p = lattice[i];
    cells.emplace(static_cast<int>(std::floor(p.x() / 2)), static_cast<int>(std::floor(p.y() / 2)), static_cast<int>(std::floor(p.z() / 2)));
  }
  std::printf("%zu lattice points to %zu, in %zu distinct cells (expected 216)\n", lattice.size(), kept.size(), cells.size());
  EXPECT_EQ(kept.size(), 216u);
  EXPECT_EQ(cells.size(), kept.size());
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_TRUE(gridSimplify(std::vector<Eigen::Vector3d>{}, 1.0).empty());
}

TEST(PointSet, ThinToBudgetKeepsAtMostTheBudgetAndNearly) {
  const std::vector<Eigen::Vector3d>& points = noisySphere().points;
  for (const std::size_t budget : {500u, 2000u, 5000u, 12345u}) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<std::size_t> kept = thinToBudget(points, budget);
    std::printf("budget %zu: %zu kept (%.1f %%), %.3f s\n", budget, kept.size(), 100.0 * static_cast<double>(kept.size()) / static_cast<double>(budget),
                seconds(start));
    EXPECT_LE(kept.size(), budget);
    EXPECT_GE(static_cast<double>(kept.size()), 0.8 * static_cast<double>(budget));
    EXPECT_TRUE(std::adjacent_find(kept.begin(), kept.end(), std::greater_equal<>()) == kept.end());  // ascending, distinct
  }
  EXPECT_EQ(thinToBudget(points, points.size()).size(), points.size());
  EXPECT_EQ(thinToBudget(points, 1).size(), 1u);
}

TEST(PointSet, BadInputThrows) {
  const std::vector<Eigen::Vector3d> none;
  const std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d(1, 2, 3));
  std::vector<Eigen::Vector3d> nan = noisySphere().points;
  nan.resize(100);
  nan[42].y() = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> eye{kCentre};
  const std::vector<Eigen::Vector3d> twoEyes{kCentre, kCentre};
  std::vector<Eigen::Vector3d> good = noisySphere().points;
  good.resize(100);
  EXPECT_THROW((void)statisticalInliers(none), sartor::InvalidInput);
  EXPECT_THROW((void)statisticalInliers(few, 16), sartor::InvalidInput);
  EXPECT_THROW((void)statisticalInliers(good, 0), sartor::InvalidInput);
  EXPECT_THROW((void)statisticalInliers(good, 16, 0.0), sartor::InvalidInput);
  EXPECT_THROW((void)statisticalInliers(nan), sartor::InvalidInput);
  EXPECT_THROW((void)estimateNormals(none, eye), sartor::InvalidInput);
  EXPECT_THROW((void)estimateNormals(good, none), sartor::InvalidInput);
  EXPECT_THROW((void)estimateNormals(good, twoEyes), sartor::InvalidInput);
  EXPECT_THROW((void)estimateNormals(good, eye, 2), sartor::InvalidInput);
  EXPECT_THROW((void)estimateNormals(nan, eye), sartor::InvalidInput);
  EXPECT_THROW((void)gridSimplify(good, 0.0), sartor::InvalidInput);
  EXPECT_THROW((void)gridSimplify(good, -1.0), sartor::InvalidInput);
  EXPECT_THROW((void)gridSimplify(nan, 1.0), sartor::InvalidInput);
  EXPECT_THROW((void)thinToBudget(good, 0), sartor::InvalidInput);
  EXPECT_THROW((void)thinToBudget(nan, 10), sartor::InvalidInput);
  const TriangleMesh ball = sartor::testing::icosphere(kCentre, kRadius, 1);
  EXPECT_THROW((void)trimFarFromPoints(ball, none, 1.0), sartor::InvalidInput);
  EXPECT_THROW((void)trimFarFromPoints(ball, good, 0.0), sartor::InvalidInput);
  EXPECT_THROW((void)trimFarFromPoints(ball, nan, 1.0), sartor::InvalidInput);
  TriangleMesh broken = ball;
  broken.faces(0, 0) = 1000;
  EXPECT_THROW((void)trimFarFromPoints(broken, good, 1.0), sartor::InvalidInput);
}

TEST(PointSet, TrimFarFromPointsCutsAwayTheUnsampledHalf) {
  // The upper half of the ball's samples against the whole ball's mesh (edges of about 5 mm).
  std::vector<Eigen::Vector3d> upper;
  for (const Eigen::Vector3d& p : noisySphere().points) {
    if (p.y() >= kCentre.y()) upper.push_back(p);
  }
  const TriangleMesh ball = sartor::testing::icosphere(kCentre, kRadius, 5);
  constexpr double kMax = 10.0;
  const auto start = std::chrono::steady_clock::now();
  const TriangleMesh trimmed = trimFarFromPoints(ball, upper, kMax);
  const double time = seconds(start);
  const auto centroid = [](const TriangleMesh& m, Eigen::Index f) {
    return Eigen::Vector3d((m.vertices.row(m.faces(f, 0)) + m.vertices.row(m.faces(f, 1)) + m.vertices.row(m.faces(f, 2))).transpose() / 3.0);
  };
  // The faces that should stay, by brute force over the samples; and, as a closed form, the
  // ball's part within kMax of the upper half: below the equator a centroid at depth y is at
  // least y from every sample, so none deeper than kMax stays, and about (r + kMax)/2r of
  // the faces do.
  std::multiset<std::tuple<double, double, double>> expected, kept;
  int deeper = 0;
  for (Eigen::Index f = 0; f < ball.nFaces(); ++f) {
    const Eigen::Vector3d c = centroid(ball, f);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : upper) nearest = std::min(nearest, (p - c).squaredNorm());
    if (nearest <= kMax * kMax) expected.emplace(c.x(), c.y(), c.z());
  }
  std::vector<char> used(static_cast<std::size_t>(trimmed.nVertices()), 0);
  for (Eigen::Index f = 0; f < trimmed.nFaces(); ++f) {
    const Eigen::Vector3d c = centroid(trimmed, f);
    kept.emplace(c.x(), c.y(), c.z());
    deeper += c.y() < kCentre.y() - kMax;
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(trimmed.faces(f, k))] = 1;
  }
  const double fraction = static_cast<double>(trimmed.nFaces()) / static_cast<double>(ball.nFaces());
  std::printf("%.3f s; %lld of %lld faces kept (%.3f, closed form %.3f), %zu by brute force; kept deeper than %.0f mm below the equator: %d\n", time,
              static_cast<long long>(trimmed.nFaces()), static_cast<long long>(ball.nFaces()), fraction, 0.5 + kMax / (2.0 * kRadius), expected.size(),
              kMax, deeper);
  EXPECT_TRUE(kept == expected);
  EXPECT_EQ(deeper, 0);
  EXPECT_NEAR(fraction, 0.5 + kMax / (2.0 * kRadius), 0.02);
  EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](char u) { return u != 0; }));
  EXPECT_GT(countEdges(trimmed).boundary, 0);
}

TEST(Poisson, ANoisyBallIsReconstructedClosedOnTheBall) {
  const TriangleMesh& mesh = poissonSphere();
  ASSERT_GT(mesh.nFaces(), 1000);
  const EdgeCounts edges = countEdges(mesh);
  std::vector<double> off;
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) off.push_back(offSphere(mesh.vertices.row(v).transpose()));
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double volume = enclosedVolume(mesh);
  std::printf("boundary edges %lld, non-manifold %lld; vertices off the ball: mean %.3f mm, 95th percentile %.3f mm, worst %.3f mm; volume %+.3f %% of "
              "the ball's\n",
              static_cast<long long>(edges.boundary), static_cast<long long>(edges.nonManifold), mean(off), quantile(off, 0.95),
              *std::max_element(off.begin(), off.end()), 100.0 * (volume / ball - 1.0));
  EXPECT_EQ(edges.boundary, 0);
  EXPECT_EQ(edges.nonManifold, 0);
  EXPECT_LT(mean(off), 0.5);
  EXPECT_LT(quantile(off, 0.95), 1.5);
  EXPECT_NEAR(volume / ball, 1.0, 0.01);  // positive: the faces face outwards, the normals' side
}

TEST(Poisson, ABoxKeepsItsFacesNearItsSharpEdges) {
  // A torso-sized box sampled on its six faces in proportion to their areas, with the faces'
  // normals and the ball's noise across them.
  const Eigen::Vector3d lo(-100.0, 900.0, -60.0), hi(100.0, 1200.0, 60.0);
  const Eigen::Vector3d size = hi - lo;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, kNoise);
  const double areas[3] = {size.y() * size.z(), size.x() * size.z(), size.x() * size.y()};  // faces normal to x, y, z
  const double total = 2.0 * (areas[0] + areas[1] + areas[2]);
  OrientedPoints input;
  constexpr int kBoxPoints = 12000;
  for (int i = 0; i < kBoxPoints; ++i) {
    double pick = unit(rng) * total;
    int axis = 0;
    while (axis < 2 && pick >= 2.0 * areas[axis]) pick -= 2.0 * areas[axis++];
    const bool high = pick >= areas[axis];
    Eigen::Vector3d p = lo + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct(size);
    p[axis] = (high ? hi : lo)[axis] + gauss(rng);
    input.points.push_back(p);
    input.normals.push_back((high ? 1.0 : -1.0) * Eigen::Vector3d::Unit(axis));
  }
  const auto start = std::chrono::steady_clock::now();
  const TriangleMesh mesh = poissonSurface(input);
  const double time = seconds(start);
  std::vector<double> off;
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) off.push_back(offBox(mesh.vertices.row(v).transpose(), lo, hi));
  const double volume = size.prod();
  std::printf("%.2f s; %lld vertices; off the box: mean %.3f mm, 95th percentile %.3f mm, worst %.3f mm; boundary edges %lld; volume %+.2f %% of the box's\n",
              time, static_cast<long long>(mesh.nVertices()), mean(off), quantile(off, 0.95), *std::max_element(off.begin(), off.end()),
              static_cast<long long>(countEdges(mesh).boundary), 100.0 * (enclosedVolume(mesh) / volume - 1.0));
  EXPECT_LT(mean(off), 1.0);
  EXPECT_EQ(countEdges(mesh).boundary, 0);
  EXPECT_GT(enclosedVolume(mesh), 0.0);
}

TEST(Poisson, BadInputThrowsAndCancelStops) {
  const OrientedPoints sphere = orientedSphere();
  OrientedPoints few = sphere;
  few.points.resize(50);
  few.normals.resize(50);
  EXPECT_THROW((void)poissonSurface(few), sartor::InvalidInput);
  OrientedPoints bare = sphere;
  bare.normals.clear();
  EXPECT_THROW((void)poissonSurface(bare), sartor::InvalidInput);
  OrientedPoints short_ = sphere;
  short_.normals.pop_back();
  EXPECT_THROW((void)poissonSurface(short_), sartor::InvalidInput);
  OrientedPoints nan = sphere;
  nan.points[7].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)poissonSurface(nan), sartor::InvalidInput);
  OrientedPoints zero = sphere;
  zero.normals[7].setZero();
  EXPECT_THROW((void)poissonSurface(zero), sartor::InvalidInput);
  EXPECT_THROW((void)poissonSurface(sphere, PoissonOptions{.spacing = -1.0}), sartor::InvalidInput);
  EXPECT_THROW((void)poissonSurface(sphere, PoissonOptions{.angle = 0.0}), sartor::InvalidInput);
  EXPECT_THROW((void)poissonSurface(sphere, PoissonOptions{.radius = 0.0}), sartor::InvalidInput);
  EXPECT_THROW((void)poissonSurface(sphere, PoissonOptions{.distance = -0.1}), sartor::InvalidInput);
  // Cancelled at the first report, and in the middle of the point insertion.
  const Progress cancelAtOnce([](double, std::string_view) { return false; });
  EXPECT_THROW((void)poissonSurface(sphere, {}, cancelAtOnce), sartor::Cancelled);
  int reports = 0;
  const Progress cancelLater([&](double, std::string_view) { return ++reports < 4; });
  EXPECT_THROW((void)poissonSurface(sphere, {}, cancelLater), sartor::Cancelled);
  EXPECT_EQ(reports, 4);
}
