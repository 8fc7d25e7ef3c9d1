// PLY read through CGAL's polygon-soup reader (the only translation unit that includes CGAL's
// PLY I/O) and written by writePly below. CGAL 5.5 reserves memory from the header's element
// counts, so the header is checked against the file's size first.
#include <CGAL/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "polygon_soup.hpp"

namespace sartor::geom {
namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) { throw FileError(path.string() + ": " + what); }

size_t scalarSize(const std::string& type) {
  static const std::map<std::string, size_t> sizes{{"char", 1},   {"uchar", 1},   {"int8", 1},    {"uint8", 1},
                                                   {"short", 2},  {"ushort", 2},  {"int16", 2},   {"uint16", 2},
                                                   {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
                                                   {"float", 4},  {"float32", 4}, {"double", 8},  {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// The fewest bytes the elements the header announces can take, against the file's size.
void checkHeaderAgainstSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail(path, "not a PLY file (it does not start with 'ply')");
  bool binary = false;
  struct Element {
    std::string name;
    unsigned long long count = 0;
    unsigned long long minBytes = 0;  // per item
  };
  std::vector<Element> elements;
  size_t headerLines = 1;
  while (std::getline(in, line)) {
    if (++headerLines > 10000) fail(path, "the PLY header has no end_header within 10,000 lines");
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") fail(path, "unknown PLY format '" + format + "'");
      binary = format != "ascii";
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      try {
        size_t used = 0;
        e.count = std::stoull(count, &used);
        if (used != count.size()) throw std::invalid_argument(count);
      } catch (const std::exception&) {
        fail(path, "element '" + e.name + "' has the count '" + count + "', not a whole number");
      }
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail(path, "a property comes before any element");
      std::string type;
      words >> type;
      unsigned long long bytes = 0;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        // A face lists at least three indices.
        bytes = binary ? scalarSize(countType) + 3 * scalarSize(itemType) : 8;
        if (binary && (scalarSize(countType) == 0 || scalarSize(itemType) == 0)) fail(path, "unknown list type in '" + line + "'");
      } else {
        if (scalarSize(type) == 0) fail(path, "unknown property type '" + type + "'");
        bytes = binary ? scalarSize(type) : 2;  // "0 " at least, in text
      }
      elements.back().minBytes += bytes;
    } else if (keyword == "end_header") {
      break;
    }
  }
  if (line.rfind("end_header", 0) != 0) fail(path, "the PLY header has no end_header");
  const auto headerBytes = static_cast<unsigned long long>(in.tellg());
  const unsigned long long size = std::filesystem::file_size(path);
  unsigned long long needed = headerBytes;
  for (const Element& e : elements) {
    if (e.minBytes > 0 && e.count > (size / e.minBytes) + 1) {
      fail(path, "the header announces " + std::to_string(e.count) + " " + e.name + " elements, more than a file of " +
                     std::to_string(size) + " bytes can hold");
    }
    needed += e.count * e.minBytes;
  }
  // A text file may end without the last separator; allow that one byte.
  if (needed > size + (binary ? 0 : 1)) {
    fail(path, "the header announces more data (at least " + std::to_string(needed) + " bytes) than the file's " +
                   std::to_string(size) + " bytes: it is truncated or its counts are wrong");
  }
}

}  // namespace

TriangleMesh readPly(const std::filesystem::path& path) {
  checkHeaderAgainstSize(path);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<CGAL::IO::Color> colours;
  std::vector<CGAL::IO::Color> faceColours;  // CGAL wants both colour outputs of one type
  std::ifstream in(path, std::ios::binary);
  bool ok = false;
  try {
    ok = CGAL::IO::read_PLY(in, points, polygons,
                            CGAL::parameters::vertex_color_output_iterator(std::back_inserter(colours))
                                .face_color_output_iterator(std::back_inserter(faceColours))
                                .verbose(false));
  } catch (const std::exception& e) {
    fail(path, std::string("malformed PLY (") + e.what() + ")");
  }
  if (!ok) {
    fail(path, "malformed PLY (an element could not be read)");
  }
  TriangleMesh mesh;
  mesh.vertices = verticesOf(points);
  if (colours.size() == points.size() && !colours.empty()) {
    mesh.colours.resize(static_cast<Eigen::Index>(colours.size()), 3);
    for (size_t i = 0; i < colours.size(); ++i) {
      mesh.colours.row(static_cast<Eigen::Index>(i)) << colours[i].red(), colours[i].green(), colours[i].blue();
    }
  }
  mesh.faces = triangulatePolygons(polygons, path);
  checkIndices(mesh, path.string());
  return mesh;
}

// Binary little-endian PLY, written here rather than by CGAL, whose polygon-soup writer has no
// vertex colours (a scan's texture was dropped): the bytes of plyBytes (ply_bytes.cpp).
void writePly(const std::filesystem::path& path, const TriangleMesh& mesh) {
  checkIndices(mesh, path.string());
  const std::string bytes = plyBytes(mesh);
  writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) fail(path, "writing the PLY file failed");
  });
}

}  // namespace sartor::geom
