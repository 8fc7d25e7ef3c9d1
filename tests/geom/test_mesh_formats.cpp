// PLY, STL (CGAL) and OBJ (tinyobjloader): round trips, hand-written files, a real file with
// groups, and files that lie about their size.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/mesh_validation.hpp"
#include "sartor/geom/placeholder_body.hpp"

using namespace sartor::geom;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "mesh_formats";
  fs::create_directories(dir);
  return dir / name;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

}  // namespace

TEST(MeshFormats, PlyStlAndObjRoundTripTheBody) {
  const TriangleMesh body = makePlaceholderBody();
  for (const char* name : {"body.ply", "body.stl", "body.obj"}) {
    writeMesh(scratch(name), body);
    const MeshFile back = readMesh(scratch(name));
    EXPECT_EQ(back.mesh.nFaces(), body.nFaces()) << name;
    // STL stores float triangles and merges equal corners: compare geometry, not indices.
    EXPECT_NEAR(surfaceArea(back.mesh), surfaceArea(body), 1e-6 * surfaceArea(body)) << name;
    EXPECT_NEAR(enclosedVolume(back.mesh), enclosedVolume(body), 1e-6 * enclosedVolume(body)) << name;
    EXPECT_TRUE(validateMesh(back.mesh).watertight()) << name;
  }
}

TEST(MeshFormats, HandWrittenTextPlyWithColoursAndAQuad) {
  const fs::path path = scratch("quad.ply");
  writeText(path,
            "ply\nformat ascii 1.0\ncomment a unit square in metres\nelement vertex 4\n"
            "property float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 10 20 30\n4 0 1 2 3\n");
  const MeshFile read = readMesh(path, InputFrame{.units = LengthUnit::Metre});
  ASSERT_EQ(read.mesh.nFaces(), 2);
  EXPECT_NEAR(surfaceArea(read.mesh), 1e6, 1e-6);
  ASSERT_EQ(read.mesh.colours.rows(), 4);
  EXPECT_EQ(read.mesh.colours(3, 2), 30);
  EXPECT_EQ(read.mesh.colours(1, 1), 255);
}

TEST(MeshFormats, PlyKeepsVertexColoursAndExactCoordinates) {
  // A scan's texture, one colour a vertex, written and read back with the coordinates bit for bit.
  TriangleMesh body = makePlaceholderBody();
  body.colours.resize(body.nVertices(), 3);
  for (Eigen::Index i = 0; i < body.nVertices(); ++i) body.colours.row(i) << i % 256, (7 * i) % 256, (13 * i + 5) % 256;
  writeMesh(scratch("coloured.ply"), body);
  const TriangleMesh back = readMesh(scratch("coloured.ply")).mesh;
  ASSERT_EQ(back.nVertices(), body.nVertices());
  EXPECT_TRUE(back.vertices == body.vertices);
  EXPECT_TRUE(back.faces == body.faces);
  ASSERT_EQ(back.colours.rows(), body.nVertices());
  EXPECT_TRUE(back.colours == body.colours);
  // Without colours, none are written.
  body.colours.resize(0, 3);
  writeMesh(scratch("plain.ply"), body);
  EXPECT_EQ(readMesh(scratch("plain.ply")).mesh.colours.rows(), 0);
}

TEST(MeshFormats, APlyWhoseHeaderLiesIsRefusedBeforeReading) {
  const fs::path path = scratch("liar.ply");
  writeText(path,
            "ply\nformat binary_little_endian 1.0\nelement vertex 900000000\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
  try {
    (void)readMesh(path);
    FAIL() << "a PLY announcing 9e8 vertices in a tiny file was read";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("900000000"), std::string::npos) << e.what();
  }
}

TEST(MeshFormats, ATruncatedBinaryStlIsRefused) {
  const TriangleMesh body = makePlaceholderBody();
  writeMesh(scratch("whole.stl"), body);
  const auto size = fs::file_size(scratch("whole.stl"));
  fs::copy_file(scratch("whole.stl"), scratch("cut.stl"), fs::copy_options::overwrite_existing);
  fs::resize_file(scratch("cut.stl"), size - 120);
  try {
    (void)readMesh(scratch("cut.stl"));
    FAIL() << "a truncated binary STL was read";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(MeshFormats, HandWrittenTextStl) {
  const fs::path path = scratch("tetra.stl");
  writeText(path,
            "solid tetra\n"
            "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 10 0\nvertex 10 0 0\nendloop\nendfacet\n"
            "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 10 0 0\nvertex 0 0 10\nendloop\nendfacet\n"
            "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 10\nvertex 0 10 0\nendloop\nendfacet\n"
            "facet normal 1 1 1\nouter loop\nvertex 10 0 0\nvertex 0 10 0\nvertex 0 0 10\nendloop\nendfacet\n"
            "endsolid tetra\n");
  const MeshFile read = readMesh(path);
  EXPECT_EQ(read.mesh.nVertices(), 4);  // corners merged
  EXPECT_NEAR(enclosedVolume(read.mesh), 1000.0 / 6.0, 1e-9);
  EXPECT_TRUE(validateMesh(read.mesh).watertight());
}

TEST(MeshFormats, ObjGroupsArePickedByName) {
  const fs::path path = scratch("groups.obj");
  writeText(path,
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\n"
            "g body\nf 1 2 3 4\ng helper-ruler\nf 5 6 7\n");
  const MeshFile all = readMesh(path);
  EXPECT_EQ(all.mesh.nFaces(), 3);
  MeshReadOptions options;
  options.groups = {"body"};
  const MeshFile body = readMesh(path, options);
  EXPECT_EQ(body.mesh.nFaces(), 2);
  EXPECT_EQ(body.mesh.nVertices(), 4);  // the helper's vertices are not carried along
  options.groups = {"torso"};
  try {
    (void)readMesh(path, options);
    FAIL() << "a missing group was accepted";
  } catch (const sartor::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("helper-ruler"), std::string::npos) << "the message should list the groups: " << e.what();
  }
}

TEST(MeshFormats, TheMakeHumanBaseMeshBodyGroupInDecimetres) {
  const fs::path path = fs::path(SARTOR_SHARED_DATA_DIR) / "makehuman" / "base.obj";
  if (!fs::exists(path)) GTEST_SKIP() << "the MakeHuman base mesh is not available at " << path;
  MeshReadOptions options;
  options.frame.units = LengthUnit::Decimetre;
  options.groups = {"body"};
  const MeshFile read = readMesh(path, options);
  // Its provenance: 13,380 body vertices, 13,378 quads, about 166.6 cm tall, y −8.17..8.49 dm.
  EXPECT_EQ(read.mesh.nVertices(), 13380);
  EXPECT_EQ(read.mesh.nFaces(), 2 * 13378);
  const Eigen::AlignedBox3d box = boundingBox(read.mesh);
  std::printf("MakeHuman body: %.1f mm tall, %.1f wide, %.1f deep\n", box.sizes().y(), box.sizes().x(), box.sizes().z());
  EXPECT_NEAR(box.sizes().y(), 1666.0, 2.0);
  EXPECT_TRUE(bodyFrameWarnings(read.mesh, options.frame).empty());
}
