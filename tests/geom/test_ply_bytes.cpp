// Binary PLY in memory (plyBytes / meshFromPlyBytes): exact round trips, the same bytes as
// writePly, agreement with the CGAL reader, hand-written layouts, refusals, and the time for a
// body of a million triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/placeholder_body.hpp"

using namespace sartor::geom;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SARTOR_TEST_OUTPUT_DIR) / "ply_bytes";
  fs::create_directories(dir);
  return dir / name;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TriangleMesh colouredBody() {
  TriangleMesh body = makePlaceholderBody();
  body.colours.resize(body.nVertices(), 3);
  for (Eigen::Index i = 0; i < body.nVertices(); ++i) body.colours.row(i) << i % 256, (7 * i) % 256, (13 * i + 5) % 256;
  return body;
}

TriangleMesh plainBody() {
  TriangleMesh body = makePlaceholderBody();
  body.colours.resize(0, 3);
  return body;
}

// Bit for bit: == on doubles would let 0.0 equal −0.0.
void expectSameMesh(const TriangleMesh& back, const TriangleMesh& mesh, const std::string& what) {
  ASSERT_EQ(back.nVertices(), mesh.nVertices()) << what;
  ASSERT_EQ(back.nFaces(), mesh.nFaces()) << what;
  EXPECT_EQ(std::memcmp(back.vertices.data(), mesh.vertices.data(), sizeof(double) * static_cast<size_t>(mesh.vertices.size())), 0)
      << what;
  EXPECT_TRUE(back.faces == mesh.faces) << what;
  const bool colours = mesh.colours.rows() == mesh.nVertices() && mesh.nVertices() > 0;
  ASSERT_EQ(back.colours.rows(), colours ? mesh.nVertices() : 0) << what;
  if (colours) {
    EXPECT_TRUE(back.colours == mesh.colours) << what;
  }
}

template <class T>
void put(std::string& bytes, T value) {
  char raw[sizeof value];
  std::memcpy(raw, &value, sizeof value);
  bytes.append(raw, sizeof value);
}

// The writer as it was before plyBytes (an ostream, record by record), kept as the reference
// for "the same bytes as before".
std::string formerWriterBytes(const TriangleMesh& mesh) {
  std::ostringstream out(std::ios::binary);
  const bool colours = mesh.colours.rows() == mesh.nVertices() && mesh.nVertices() > 0;
  out << "ply\nformat binary_little_endian 1.0\ncomment Sartor\nelement vertex " << mesh.nVertices()
      << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (colours) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "element face " << mesh.nFaces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) {
    const double xyz[3] = {mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)};
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    if (colours) {
      const unsigned char rgb[3] = {mesh.colours(i, 0), mesh.colours(i, 1), mesh.colours(i, 2)};
      out.write(reinterpret_cast<const char*>(rgb), sizeof rgb);
    }
  }
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const unsigned char three = 3;
    const std::int32_t corners[3] = {mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2)};
    out.write(reinterpret_cast<const char*>(&three), 1);
    out.write(reinterpret_cast<const char*>(corners), sizeof corners);
  }
  return out.str();
}

// A tetrahedron, the small mesh the refusals spoil.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.faces.resize(4, 3);
  mesh.faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return mesh;
}

// A grid of nx × ny vertices, 2 (nx − 1)(ny − 1) triangles, coloured when asked.
TriangleMesh grid(int nx, int ny, bool colours) {
  TriangleMesh mesh;
  mesh.vertices.resize(Eigen::Index{nx} * ny, 3);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) mesh.vertices.row(Eigen::Index{j} * nx + i) << 0.1 * i, 0.1 * j, std::sin(0.01 * i) * std::cos(0.01 * j);
  }
  mesh.faces.resize(2 * Eigen::Index{nx - 1} * (ny - 1), 3);
  Eigen::Index f = 0;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int v = j * nx + i;
      mesh.faces.row(f++) << v, v + 1, v + nx + 1;
      mesh.faces.row(f++) << v, v + nx + 1, v + nx;
    }
  }
  if (colours) {
    mesh.colours.resize(mesh.nVertices(), 3);
    for (Eigen::Index i = 0; i < mesh.nVertices(); ++i) mesh.colours.row(i) << i % 256, (3 * i) % 256, (5 * i) % 256;
  }
  return mesh;
}

}  // namespace

TEST(PlyBytes, RoundTripIsExactWithAndWithoutColours) {
  TriangleMesh signedZero = tetrahedron();
  signedZero.vertices(0, 0) = -0.0;
  signedZero.vertices(1, 1) = std::numeric_limits<double>::denorm_min();
  signedZero.vertices(2, 2) = 1.0 / 3.0;
  const struct {
    const char* what;
    TriangleMesh mesh;
  } cases[] = {{"coloured body", colouredBody()}, {"plain body", plainBody()}, {"tetrahedron with −0 and a denormal", signedZero},
               {"empty mesh", TriangleMesh{}}};
  for (const auto& c : cases) {
    const std::string bytes = plyBytes(c.mesh);
    expectSameMesh(meshFromPlyBytes(bytes, c.what), c.mesh, c.what);
  }
}

TEST(PlyBytes, AreWhatWritePlyWritesAndWhatTheFormerWriterWrote) {
  for (const TriangleMesh& mesh : {colouredBody(), plainBody()}) {
    const fs::path path = scratch("written.ply");
    writePly(path, mesh);
    const std::string bytes = plyBytes(mesh);
    EXPECT_EQ(readBytes(path), bytes);
    EXPECT_EQ(formerWriterBytes(mesh), bytes);
  }
}

TEST(PlyBytes, DecodingAgreesWithTheCgalReader) {
  for (const TriangleMesh& mesh : {colouredBody(), plainBody()}) {
    const fs::path path = scratch("agree.ply");
    writePly(path, mesh);
    const TriangleMesh cgal = readPly(path);
    const TriangleMesh ours = meshFromPlyBytes(readBytes(path), path.string());
    expectSameMesh(ours, cgal, "against readPly");
  }
}

TEST(PlyBytes, HandWrittenFloatsWithAConfidenceAQuadAndATrailingElement) {
  std::string bytes =
      "ply\r\nformat binary_little_endian 1.0\ncomment by hand, a float property between z and the colours\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float confidence\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 2\nproperty list uchar int vertex_indices\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.25f}};
  for (int i = 0; i < 4; ++i) {
    for (float c : xyz[i]) put(bytes, c);
    put(bytes, 0.5f * static_cast<float>(i));
    for (int k = 0; k < 3; ++k) put(bytes, static_cast<unsigned char>(10 * i + k));
  }
  put(bytes, static_cast<unsigned char>(4));
  for (int v : {0, 1, 2, 3}) put(bytes, v);
  put(bytes, static_cast<unsigned char>(3));
  for (int v : {3, 2, 1}) put(bytes, v);
  for (int v : {0, 2}) put(bytes, v);  // the edge, ignored

  const TriangleMesh mesh = meshFromPlyBytes(bytes, "quad.ply");
  ASSERT_EQ(mesh.nVertices(), 4);
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.vertices(i, k), static_cast<double>(xyz[i][k])) << i << "," << k;
  }
  ASSERT_EQ(mesh.nFaces(), 3);  // the quad as a fan of two, then the triangle
  Triangles expected(3, 3);
  expected << 0, 1, 2, 0, 2, 3, 3, 2, 1;
  EXPECT_TRUE(mesh.faces == expected) << mesh.faces;
  ASSERT_EQ(mesh.colours.rows(), 4);
  EXPECT_EQ(mesh.colours(2, 0), 20);
  EXPECT_EQ(mesh.colours(3, 2), 32);
}

TEST(PlyBytes, IntCountsUintIndicesAndFacePropertiesAroundTheList) {
  // Coordinates out of order and of mixed types, a face property before and after the list.
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty double z\nproperty uchar alpha\n"
      "property float x\nproperty double y\nelement face 2\nproperty uchar flags\n"
      "property list int uint vertex_index\nproperty float quality\nend_header\n";
  for (int i = 0; i < 5; ++i) {
    put(bytes, 100.0 + i);
    put(bytes, static_cast<unsigned char>(255));
    put(bytes, static_cast<float>(i));
    put(bytes, -1.5 * i);
  }
  put(bytes, static_cast<unsigned char>(7));
  put(bytes, std::int32_t{5});
  for (std::uint32_t v : {0u, 1u, 2u, 3u, 4u}) put(bytes, v);
  put(bytes, 0.5f);
  put(bytes, static_cast<unsigned char>(8));
  put(bytes, std::int32_t{3});
  for (std::uint32_t v : {4u, 3u, 2u}) put(bytes, v);
  put(bytes, 0.25f);

  const TriangleMesh mesh = meshFromPlyBytes(bytes, "pentagon.ply");
  ASSERT_EQ(mesh.nVertices(), 5);
  EXPECT_EQ(mesh.vertices(3, 0), 3.0);
  EXPECT_EQ(mesh.vertices(3, 1), -4.5);
  EXPECT_EQ(mesh.vertices(3, 2), 103.0);
  EXPECT_EQ(mesh.colours.rows(), 0);
  Triangles expected(4, 3);
  expected << 0, 1, 2, 0, 2, 3, 0, 3, 4, 4, 3, 2;
  EXPECT_TRUE(mesh.faces == expected) << mesh.faces;
}

TEST(PlyBytes, MalformedDataIsRefusedWithTheProblemNamed) {
  const std::string good = plyBytes(tetrahedron());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string bytes = good;
    bytes.replace(bytes.find(from), from.size(), to);
    return bytes;
  };
  const size_t body = good.find("end_header\n") + 11;
  std::string outOfRange = good;
  const std::int32_t ninetyNine = 99;
  std::memcpy(outOfRange.data() + outOfRange.size() - 4, &ninetyNine, 4);  // the last face's last corner
  std::string negative = good;
  const std::int32_t minusOne = -1;
  std::memcpy(negative.data() + negative.size() - 8, &minusOne, 4);
  std::string notANumber = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(notANumber.data() + body + 24 + 8, &nan, 8);  // vertex 1's y
  std::string infinite = good;
  const double inf = std::numeric_limits<double>::infinity();
  std::memcpy(infinite.data() + body, &inf, 8);
  std::string twoCorners = good;
  twoCorners[body + 4 * 24 + 13] = 2;  // face 1's count
  std::string quadCut = good;
  quadCut[body + 4 * 24 + 3 * 13] = 4;  // the last face claims a fourth corner the data lacks
  const std::string huge =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
      std::string(64, '\0');
  const std::string hugeFaces = replaced("element face 4", "element face 1000000000000");

  const struct {
    const char* what;
    std::string bytes;
    const char* expected;  // in the message
  } cases[] = {
      {"ascii", replaced("binary_little_endian", "ascii"), "ascii"},
      {"big-endian", replaced("binary_little_endian", "binary_big_endian"), "big-endian"},
      {"truncated by one byte", good.substr(0, good.size() - 1), "truncated"},
      {"truncated in the vertices", good.substr(0, body + 50), "truncated"},
      {"1e12 vertices in a few bytes", huge, "1000000000000 vertex elements"},
      {"1e12 faces in a few bytes", hugeFaces, "1000000000000 face elements"},
      {"an index out of range", outOfRange, "face 3 refers to vertex 99, but there are 4 vertices"},
      {"a negative index", negative, "face 3 refers to vertex -1"},
      {"a NaN coordinate", notANumber, "vertex 1 has a coordinate that is not a finite number"},
      {"an infinite coordinate", infinite, "vertex 0 has a coordinate that is not a finite number"},
      {"missing end_header", replaced("end_header\n", ""), "no end_header"},
      {"header only, no end_header", good.substr(0, body - 11), "no end_header"},
      {"not a PLY", "solid cube\n", "not a PLY"},
      {"empty", "", "not a PLY"},
      {"no format line", replaced("format binary_little_endian 1.0\n", ""), "no format line"},
      {"a count in scientific notation", replaced("element vertex 4", "element vertex 1e12"), "not a whole number"},
      {"a face of two corners", twoCorners, "face 1 has 2 corners"},
      {"a quad cut off", quadCut, "face 3 is cut off"},
      {"integer coordinates", replaced("property double x", "property int32  x"), "x is not a float or a double"},
      {"no z", replaced("property double z\n", "property double w\n"), "no z property"},
      {"a list in the vertices",
       replaced("property double z\n", "property double z\nproperty list uchar int neighbours\n"), "only faces may have lists"},
      {"short indices", replaced("list uchar int", "list uchar short"), "not int or uint"},
  };
  for (const auto& c : cases) {
    try {
      (void)meshFromPlyBytes(c.bytes, "bad.ply");
      ADD_FAILURE() << c.what << ": not refused";
    } catch (const sartor::FileError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("bad.ply: ", 0), 0u) << c.what << ": " << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << c.what << ": " << message;
    }
  }
}

TEST(PlyBytes, AMillionTrianglesTime) {
  // Prints the times; asserts only the round trip (timings vary with the machine's load).
  for (const bool colours : {false, true}) {
    const TriangleMesh mesh = grid(1001, 501, colours);  // 501,501 vertices, 1,000,000 triangles
    ASSERT_EQ(mesh.nFaces(), 1000000);
    double encodeMs = 1e30;
    double decodeMs = 1e30;
    std::string bytes;
    TriangleMesh back;
    for (int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      bytes = plyBytes(mesh);
      const auto t1 = std::chrono::steady_clock::now();
      back = meshFromPlyBytes(bytes, "grid.ply");
      const auto t2 = std::chrono::steady_clock::now();
      encodeMs = std::min(encodeMs, std::chrono::duration<double, std::milli>(t1 - t0).count());
      decodeMs = std::min(decodeMs, std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    std::printf("[ PLY time ] 1M triangles%s, %.1f MB: plyBytes %.1f ms, meshFromPlyBytes %.1f ms (best of 3)\n",
                colours ? " with colours" : "", static_cast<double>(bytes.size()) / 1e6, encodeMs, decodeMs);
    expectSameMesh(back, mesh, colours ? "coloured grid" : "plain grid");
  }
}
