#pragma once
// What a scan does to a body, for the robustness tests: surface noise, holes where a depth
// camera cannot see, and another frame and unit in the file.
#include <filesystem>
#include <random>
#include <vector>

#include "sartor/geom/mesh_io.hpp"

namespace sartor::testing {

/// Every vertex moved by Gaussian noise of σ = 1 mm in each axis (a fixed seed).
inline geom::TriangleMesh withNoise(geom::TriangleMesh mesh, unsigned seed = 8559) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) mesh.vertices.row(i) += Eigen::RowVector3d(noise(random), noise(random), noise(random));
  return mesh;
}

/// The mesh without the faces whose centroid `hole` takes; every vertex kept, as the scan's
/// extent is.
template <class Hole>
geom::TriangleMesh withHoles(geom::TriangleMesh mesh, Hole hole) {
  std::vector<int> keep;
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += mesh.vertices.row(mesh.faces(f, k)).transpose() / 3.0;
    if (!hole(c)) keep.push_back(static_cast<int>(f));
  }
  geom::Triangles faces(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) faces.row(static_cast<Eigen::Index>(i)) = mesh.faces.row(keep[i]);
  mesh.faces = faces;
  return mesh;
}

/// The body turned Z up and written in metres to `file`, then read back with --up z --front -y.
inline geom::TriangleMesh throughAZUpFileInMetres(const geom::TriangleMesh& body, const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  geom::TriangleMesh turned = body;
  turned.vertices.col(0) = body.vertices.col(0) / 1000.0;
  turned.vertices.col(1) = -body.vertices.col(2) / 1000.0;
  turned.vertices.col(2) = body.vertices.col(1) / 1000.0;
  geom::writeMesh(file, turned);
  return geom::readMesh(file, {.units = geom::LengthUnit::Metre, .up = geom::Axis::PosZ, .front = geom::Axis::NegY}).mesh;
}

}  // namespace sartor::testing
