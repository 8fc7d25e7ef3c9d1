#include "sartor/geom/mesh_union.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_shapes.hpp"
#include "mesh_union_near.hpp"
#include "sartor/geom/error.hpp"

using namespace sartor::geom;
using sartor::testing::box;
using sartor::testing::cylinder;

namespace {

TriangleMesh concatenated(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m;
  m.vertices.resize(a.nVertices() + b.nVertices(), 3);
  m.vertices << a.vertices, b.vertices;
  m.faces.resize(a.nFaces() + b.nFaces(), 3);
  m.faces << a.faces, (b.faces.array() + static_cast<int>(a.nVertices())).matrix();
  return m;
}

// The ring of a tube at height y, as (x, z) points counter-clockwise.
std::vector<Eigen::Vector2d> ringAt(const TriangleMesh& tube, double y) {
  std::vector<Eigen::Vector2d> ring;
  for (Eigen::Index i = 0; i < tube.nVertices(); ++i) {
    if (std::abs(tube.vertices(i, 1) - y) < 1e-9) ring.emplace_back(tube.vertices(i, 0), tube.vertices(i, 2));
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : ring) c += p / static_cast<double>(ring.size());
  std::sort(ring.begin(), ring.end(), [&](const auto& p, const auto& q) { return std::atan2(p.y() - c.y(), p.x() - c.x()) < std::atan2(q.y() - c.y(), q.x() - c.x()); });
  return ring;
}

double polygonArea(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

// Sutherland–Hodgman: the convex polygon `subject` clipped by the convex polygon `clip`.
std::vector<Eigen::Vector2d> clipped(std::vector<Eigen::Vector2d> subject, const std::vector<Eigen::Vector2d>& clip) {
  for (size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const Eigen::Vector2d a = clip[i], b = clip[(i + 1) % clip.size()];
    const auto side = [&](const Eigen::Vector2d& p) { return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()); };
    std::vector<Eigen::Vector2d> out;
    for (size_t k = 0; k < subject.size(); ++k) {
      const Eigen::Vector2d p = subject[k], q = subject[(k + 1) % subject.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    subject = std::move(out);
  }
  return subject;
}

}  // namespace

TEST(MeshUnion, TwoOverlappingBoxesGiveTheVolumeOfTheirUnion) {
  // A 2 m cube and a 2 × 1 × 1 bar half inside it: 8 + 2 − 1 = 9 m³ (in mm).
  const TriangleMesh cube = box({0, 0, 0}, {2000, 2000, 2000}), bar = box({1000, 500, 500}, {3000, 1500, 1500});
  ASSERT_GT(enclosedVolume(cube), 0.0);
  for (const auto check : {SelfIntersectionCheck::WholeInputs, SelfIntersectionCheck::NearTheIntersection}) {
    const TriangleMesh u = meshUnion({cube, bar}, check);
    const EdgeCounts edges = countEdges(u);
    EXPECT_EQ(edges.boundary, 0);
    EXPECT_EQ(edges.nonManifold, 0);
    EXPECT_NEAR(enclosedVolume(u), 9e9, 1e-3);
    // The cube's 24 m², less the bar's 1 m² opening, plus the bar's four sides and end outside.
    EXPECT_NEAR(surfaceArea(u), 24e6 - 1e6 + 4 * 1e6 + 1e6, 1e-3);
  }
}

TEST(MeshUnion, SeveralShellsInOneInputAreJoinedAtOnce) {
  // Two bars through a cube, given as one input of two shells that do not touch each other.
  const TriangleMesh cube = box({0, 0, 0}, {2000, 2000, 2000});
  const TriangleMesh bars = concatenated(box({1000, 200, 200}, {3000, 800, 800}), box({-1000, 1200, 1200}, {1000, 1800, 1800}));
  const TriangleMesh u = meshUnion({cube, bars}, SelfIntersectionCheck::NearTheIntersection);
  EXPECT_NEAR(enclosedVolume(u), 8e9 + 2 * 0.6 * 0.6 * 1e9, 1e-3);
  EXPECT_EQ(countEdges(u).boundary, 0);
}

TEST(MeshUnion, BadInputsAreNamed) {
  const TriangleMesh cube = box({0, 0, 0}, {2000, 2000, 2000});
  // Two overlapping boxes in one input: it intersects itself.
  const TriangleMesh crossed = concatenated(box({1000, 500, 500}, {3000, 1500, 1500}), box({1500, 0, 800}, {2500, 2000, 1200}));
  try {
    (void)meshUnion({cube, crossed});
    FAIL() << "a self-intersecting input was accepted";
  } catch (const sartor::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("input 1 intersects itself"), std::string::npos) << e.what();
  }
  // Checked near the intersection only, it is still found where it meets the cube.
  EXPECT_THROW((void)meshUnion({cube, crossed}, SelfIntersectionCheck::NearTheIntersection), sartor::InvalidInput);

  TriangleMesh open = box({1000, 500, 500}, {3000, 1500, 1500});
  open.faces.conservativeResize(10, 3);
  try {
    (void)meshUnion({cube, open});
    FAIL() << "an open input was accepted";
  } catch (const sartor::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("input 1 is not closed"), std::string::npos) << e.what();
  }
  TriangleMesh inwards = cube;
  inwards.faces.col(1).swap(inwards.faces.col(2));
  EXPECT_THROW((void)meshUnion({inwards, box({1000, 500, 500}, {3000, 1500, 1500})}), sartor::InvalidInput);
}

TEST(MeshUnion, OnlyTheFacesNearTheOverlapAreCorefined) {
  // Two upright prisms, 300 mm tall, side by side and overlapping in a lens, the second one
  // 102.5 mm higher and turned a little: the union's volume follows from their polygons.
  const TriangleMesh a = cylinder(40.0, 64, 5.0);
  TriangleMesh b = cylinder(35.0, 48, 5.0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (Eigen::Index i = 0; i < b.nVertices(); ++i) {
    b.vertices.row(i) = (turn * b.vertices.row(i).transpose() + Eigen::Vector3d(45.0, 102.5, 10.0)).transpose();
  }
  const std::vector<Eigen::Vector2d> ringA = ringAt(a, 0.0), ringB = ringAt(b, 102.5);
  ASSERT_EQ(ringA.size(), 64u);
  ASSERT_EQ(ringB.size(), 48u);
  const double lens = polygonArea(clipped(ringB, ringA));
  ASSERT_GT(lens, 500.0);
  const double expected = 300.0 * (polygonArea(ringA) + polygonArea(ringB)) - (300.0 - 102.5) * lens;

  const std::optional<TriangleMesh> u = unionNearTheOverlap(a, b, 1);
  ASSERT_TRUE(u.has_value()) << "the patches' sides could not be told";
  const EdgeCounts edges = countEdges(*u);
  EXPECT_EQ(edges.boundary, 0);
  EXPECT_EQ(edges.nonManifold, 0);
  std::printf("union of two prisms: volume %.3f mm³, expected %.3f (error %.2e relative)\n", enclosedVolume(*u), expected,
              enclosedVolume(*u) / expected - 1.0);
  EXPECT_NEAR(enclosedVolume(*u) / expected, 1.0, 1e-9);
  // Every face of either prism away from the lens is in the union as it was.
  const auto untouched = [&](const TriangleMesh& m, double x0) {
    int far = 0, found = 0;
    for (Eigen::Index f = 0; f < m.nFaces(); ++f) {
      const Eigen::Vector3d c = (m.vertices.row(m.faces(f, 0)) + m.vertices.row(m.faces(f, 1)) + m.vertices.row(m.faces(f, 2))) / 3.0;
      if (std::abs(c.x() - x0) < 30.0) continue;  // by the lens or on a cap
      ++far;
      for (Eigen::Index g = 0; g < u->nFaces(); ++g) {
        const Eigen::Vector3d d = (u->vertices.row(u->faces(g, 0)) + u->vertices.row(u->faces(g, 1)) + u->vertices.row(u->faces(g, 2))) / 3.0;
        if ((c - d).norm() < 1e-9) {
          ++found;
          break;
        }
      }
    }
    return std::pair{far, found};
  };
  const auto [farA, foundA] = untouched(a, 40.0);
  EXPECT_GT(farA, 1000);
  EXPECT_EQ(foundA, farA);
  // And meshUnion gives the same body.
  EXPECT_NEAR(enclosedVolume(meshUnion({a, b}, SelfIntersectionCheck::NearTheIntersection)) / expected, 1.0, 1e-9);
}

TEST(MeshUnion, OneMeshInsideTheOtherLeavesTheOuterOne) {
  // No face of the small prism meets the large one: it is dropped whole.
  const TriangleMesh outer = cylinder(80.0, 32, 10.0);
  TriangleMesh inner = cylinder(20.0, 16, 10.0);
  inner.vertices.col(1) = inner.vertices.col(1).array() * 0.5 + 50.0;
  const TriangleMesh u = meshUnion({outer, inner});
  EXPECT_EQ(u.nFaces(), outer.nFaces());
  EXPECT_NEAR(enclosedVolume(u), enclosedVolume(outer), 1e-6 * enclosedVolume(outer));
}

TEST(MeshUnion, BoxesSharingFacePlanesAreJoined) {
  // Faces lying on each other: two 2 m cubes side by side, overlapping by half, their tops,
  // bottoms and backs in common planes: 2 × 8 − 4 = 12 m³.
  const TriangleMesh u = meshUnion({box({0, 0, 0}, {2000, 2000, 2000}), box({1000, 0, 0}, {3000, 2000, 2000})});
  EXPECT_EQ(countEdges(u).boundary, 0);
  EXPECT_EQ(countEdges(u).nonManifold, 0);
  EXPECT_NEAR(enclosedVolume(u), 12e9, 1e-3);
  EXPECT_NEAR(surfaceArea(u), 2 * 3 * 2e6 * 2 + 2 * 4e6, 1e-3);
}
