#include "sartor/geom/mesh_union.hpp"

#include <gtest/gtest.h>

#include "analytic_shapes.hpp"
#include "sartor/geom/error.hpp"

using namespace sartor::geom;
using sartor::testing::box;

namespace {

TriangleMesh concatenated(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m;
  m.vertices.resize(a.nVertices() + b.nVertices(), 3);
  m.vertices << a.vertices, b.vertices;
  m.faces.resize(a.nFaces() + b.nFaces(), 3);
  m.faces << a.faces, (b.faces.array() + static_cast<int>(a.nVertices())).matrix();
  return m;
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
