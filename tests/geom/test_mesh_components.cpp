// Components of a mesh: faces joined through shared vertices, and the small ones dropped.
#include <gtest/gtest.h>

#include "sartor/geom/mesh_components.hpp"

using namespace sartor::geom;

namespace {

// A closed tetrahedron of edge `size` at `at`, appended to `mesh`.
void addTetrahedron(TriangleMesh& mesh, const Eigen::Vector3d& at, double size) {
  const Eigen::Index v0 = mesh.nVertices(), f0 = mesh.nFaces();
  mesh.vertices.conservativeResize(v0 + 4, 3);
  mesh.vertices.row(v0) = at.transpose();
  mesh.vertices.row(v0 + 1) = (at + Eigen::Vector3d(size, 0, 0)).transpose();
  mesh.vertices.row(v0 + 2) = (at + Eigen::Vector3d(0, size, 0)).transpose();
  mesh.vertices.row(v0 + 3) = (at + Eigen::Vector3d(0, 0, size)).transpose();
  mesh.faces.conservativeResize(f0 + 4, 3);
  const int b = static_cast<int>(v0);
  mesh.faces.row(f0) << b, b + 2, b + 1;
  mesh.faces.row(f0 + 1) << b, b + 1, b + 3;
  mesh.faces.row(f0 + 2) << b, b + 3, b + 2;
  mesh.faces.row(f0 + 3) << b + 1, b + 2, b + 3;
}

}  // namespace

TEST(MeshComponents, AreNumberedByTheirSizeAndTheSmallOnesDropped) {
  TriangleMesh mesh;
  addTetrahedron(mesh, {100, 0, 0}, 1.0);  // 4 faces
  // A larger component: two tetrahedra sharing a vertex (8 faces, 7 vertices).
  addTetrahedron(mesh, {0, 0, 0}, 10.0);
  addTetrahedron(mesh, {10, 0, 0}, 10.0);
  mesh.faces = (mesh.faces.array() == 8).select(5, mesh.faces);  // the third's first vertex is the second's second
  const std::vector<int> component = faceComponents(mesh);
  ASSERT_EQ(component.size(), 12u);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(component[static_cast<size_t>(f)], 1) << f;
  for (int f = 4; f < 12; ++f) EXPECT_EQ(component[static_cast<size_t>(f)], 0) << f;

  mesh.colours = Colours::Zero(mesh.nVertices(), 3);
  mesh.colours(9, 0) = 200;
  const TriangleMesh kept = withoutSmallComponents(mesh, 0.6);  // 4 < 0.6 × 8
  EXPECT_EQ(kept.nFaces(), 8);
  EXPECT_EQ(kept.nVertices(), 7);  // the small one's 4 and the merged-away vertex 8 are gone
  EXPECT_EQ(countEdges(kept).boundary, 0);
  EXPECT_NEAR(enclosedVolume(kept), 2.0 * 1000.0 / 6.0, 1e-9);
  ASSERT_EQ(kept.colours.rows(), 7);
  EXPECT_EQ(kept.colours(4, 0), 200);  // vertex 9 is the fifth kept (4, 5, 6, 7, 9, 10, 11)
  EXPECT_EQ(withoutSmallComponents(mesh, 0.4).nFaces(), 12);
  EXPECT_EQ(withoutSmallComponents(TriangleMesh{}).nFaces(), 0);
}
