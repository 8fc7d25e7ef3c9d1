// Binary PLY to and from memory, so that the project file (a zip) stores bodies' meshes without
// temporary files. The header is parsed once into elements and properties, every count is
// checked against the bytes left before anything is allocated, and the common layouts (double
// or float x, y, z side by side, uchar colours, triangles as uchar-counted int lists) are
// copied with memcpy and strided loops.
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_io.hpp"

namespace sartor::geom {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY's little-endian records are copied as the machine's bytes");
static_assert(sizeof(int) == 4 && sizeof(float) == 4 && sizeof(double) == 8, "PLY's int, float and double sizes");

[[noreturn]] void fail(std::string_view name, const std::string& what) { throw FileError(std::string(name) + ": " + what); }

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalarOf(std::string_view word) {
  struct Name {
    std::string_view word;
    Scalar type;
  };
  static constexpr Name names[] = {
      {"char", Scalar::Int8},     {"int8", Scalar::Int8},     {"uchar", Scalar::UInt8},    {"uint8", Scalar::UInt8},
      {"short", Scalar::Int16},   {"int16", Scalar::Int16},   {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},
      {"int", Scalar::Int32},     {"int32", Scalar::Int32},   {"uint", Scalar::UInt32},    {"uint32", Scalar::UInt32},
      {"float", Scalar::Float32}, {"float32", Scalar::Float32}, {"double", Scalar::Float64}, {"float64", Scalar::Float64}};
  for (const Name& n : names) {
    if (n.word == word) return n.type;
  }
  return std::nullopt;
}

size_t sizeOf(Scalar type) {
  switch (type) {
    case Scalar::Int8:
    case Scalar::UInt8: return 1;
    case Scalar::Int16:
    case Scalar::UInt16: return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 0;
}

template <class T>
T load(const char* p) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

struct Property {
  std::string_view name;
  Scalar type = Scalar::UInt8;  ///< the items' type for a list
  bool list = false;
  Scalar countType = Scalar::UInt8;  ///< lists only
  size_t offset = 0;                 ///< scalars: bytes before it in the item, lists not counted
};

struct Element {
  std::string_view name;
  unsigned long long count = 0;
  std::vector<Property> properties;
  size_t fixedBytes = 0;  ///< the scalar properties' bytes per item

  [[nodiscard]] const Property* find(std::string_view property) const {
    for (const Property& p : properties) {
      if (p.name == property) return &p;
    }
    return nullptr;
  }
};

struct Header {
  std::vector<Element> elements;
  size_t dataStart = 0;  ///< offset of the first record
};

std::vector<std::string_view> wordsOf(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

Header parseHeader(std::string_view bytes, std::string_view name) {
  if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n") {
    fail(name, "not a PLY file (it does not start with 'ply')");
  }
  Header header;
  size_t pos = bytes[3] == '\n' ? 4 : 5;
  bool format = false;
  for (;;) {
    const size_t end = bytes.find('\n', pos);
    std::string_view line = bytes.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    const size_t lineStart = pos;
    pos = end == std::string_view::npos ? bytes.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    for (size_t i = 0; i < line.size(); ++i) {
      const auto c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 || c > 0x7e) && c != '\t') {
        fail(name, "the PLY header has no end_header line (it reaches binary data at byte " +
                       std::to_string(lineStart + i) + ")");
      }
    }
    const std::vector<std::string_view> words = wordsOf(line);
    const auto quoted = [&] { return "'" + std::string(line) + "'"; };
    if (words.empty()) {
      if (end == std::string_view::npos) fail(name, "the PLY header has no end_header line");
      continue;
    }
    const std::string_view keyword = words[0];
    if (keyword == "end_header" && words.size() == 1) break;
    if (end == std::string_view::npos) fail(name, "the PLY header has no end_header line");
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (words.size() != 3) fail(name, "malformed format line " + quoted());
      if (words[1] == "ascii") fail(name, "a text (ascii) PLY; only binary_little_endian PLY is read from bytes");
      if (words[1] == "binary_big_endian") fail(name, "a big-endian PLY (binary_big_endian); only binary_little_endian is read");
      if (words[1] != "binary_little_endian") fail(name, "unknown PLY format " + quoted());
      if (words[2] != "1.0") fail(name, "PLY version '" + std::string(words[2]) + "', expected 1.0");
      format = true;
    } else if (keyword == "element") {
      if (words.size() != 3) fail(name, "malformed element line " + quoted());
      Element e;
      e.name = words[1];
      const std::string_view count = words[2];
      const auto [rest, error] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (error != std::errc{} || rest != count.data() + count.size()) {
        fail(name, "element '" + std::string(e.name) + "' has the count '" + std::string(count) + "', not a whole number");
      }
      for (const Element& other : header.elements) {
        if (other.name == e.name) fail(name, "two '" + std::string(e.name) + "' elements");
      }
      header.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(name, "a property comes before any element: " + quoted());
      Element& e = header.elements.back();
      Property p;
      if (words.size() == 5 && words[1] == "list") {
        const auto countType = scalarOf(words[2]);
        const auto itemType = scalarOf(words[3]);
        if (!countType || !itemType) fail(name, "unknown list type in " + quoted());
        p = {.name = words[4], .type = *itemType, .list = true, .countType = *countType};
      } else if (words.size() == 3) {
        const auto type = scalarOf(words[1]);
        if (!type) fail(name, "unknown property type in " + quoted());
        p = {.name = words[2], .type = *type, .offset = e.fixedBytes};
        e.fixedBytes += sizeOf(*type);
      } else {
        fail(name, "malformed property line " + quoted());
      }
      if (e.find(p.name) != nullptr) {
        fail(name, "element '" + std::string(e.name) + "' has two properties '" + std::string(p.name) + "'");
      }
      e.properties.push_back(p);
    } else {
      fail(name, "unknown PLY header line " + quoted());
    }
  }
  if (!format) fail(name, "the PLY header has no format line");
  header.dataStart = pos;
  return header;
}

// Refuses a count of items of at least `itemBytes` each that the `left` bytes cannot hold:
// done before anything is allocated from the count.
void checkRoom(std::string_view name, const Element& e, size_t itemBytes, size_t left) {
  if (itemBytes > 0 && e.count > left / itemBytes) {
    fail(name, "the header announces " + std::to_string(e.count) + " " + std::string(e.name) + " elements of " +
                   (e.name == "face" ? "at least " : "") + std::to_string(itemBytes) + " bytes each, more than the " +
                   std::to_string(left) + " bytes left can hold: the data is truncated or the count is wrong");
  }
}

// The layout rules, checked before any record is read.
void checkLayout(std::string_view name, const Header& header) {
  bool vertices = false;
  for (const Element& e : header.elements) {
    if (e.name == "vertex") {
      vertices = true;
      for (const char* axis : {"x", "y", "z"}) {
        const Property* p = e.find(axis);
        if (p == nullptr) fail(name, std::string("the vertex element has no ") + axis + " property");
        if (p->list || (p->type != Scalar::Float32 && p->type != Scalar::Float64)) {
          fail(name, std::string("the vertex property ") + axis + " is not a float or a double");
        }
      }
    }
    if (e.name == "face") {
      if (!vertices) fail(name, "the face element comes before the vertex element");
      int lists = 0;
      for (const Property& p : e.properties) {
        if (!p.list) continue;
        ++lists;
        if (p.name != "vertex_indices" && p.name != "vertex_index") {
          fail(name, "the face element's list is '" + std::string(p.name) + "', not vertex_indices");
        }
        if (p.countType != Scalar::UInt8 && p.countType != Scalar::Int32) {
          fail(name, "the face lists' count is not a uchar or an int");
        }
        if (p.type != Scalar::Int32 && p.type != Scalar::UInt32) fail(name, "the face lists' indices are not int or uint");
      }
      if (lists != 1) fail(name, "the face element has " + std::to_string(lists) + " list properties, not one vertex_indices");
    } else {
      for (const Property& p : e.properties) {
        if (p.list) {
          fail(name, "element '" + std::string(e.name) + "' has the list property '" + std::string(p.name) +
                         "'; only faces may have lists");
        }
      }
    }
  }
  if (!vertices) fail(name, "the PLY has no vertex element");
}

double loadReal(Scalar type, const char* p) {
  return type == Scalar::Float64 ? load<double>(p) : static_cast<double>(load<float>(p));
}

// Reads the vertex records at `data` (checked to hold them) into mesh.vertices and mesh.colours.
void readVertices(std::string_view name, const Element& e, const char* data, TriangleMesh& mesh) {
  const auto n = static_cast<Eigen::Index>(e.count);
  const size_t stride = e.fixedBytes;
  const Property& x = *e.find("x");
  const Property& y = *e.find("y");
  const Property& z = *e.find("z");
  mesh.vertices.resize(n, 3);
  double* out = mesh.vertices.data();
  const bool together = y.offset == x.offset + sizeOf(x.type) && z.offset == y.offset + sizeOf(x.type) && x.type == y.type &&
                        y.type == z.type;
  if (together && x.type == Scalar::Float64 && stride == 24) {
    std::memcpy(out, data, static_cast<size_t>(n) * 24);
  } else if (together && x.type == Scalar::Float64) {
    for (Eigen::Index i = 0; i < n; ++i) std::memcpy(out + 3 * i, data + static_cast<size_t>(i) * stride + x.offset, 24);
  } else if (together) {
    for (Eigen::Index i = 0; i < n; ++i) {
      float xyz[3];
      std::memcpy(xyz, data + static_cast<size_t>(i) * stride + x.offset, sizeof xyz);
      out[3 * i] = xyz[0];
      out[3 * i + 1] = xyz[1];
      out[3 * i + 2] = xyz[2];
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      const char* record = data + static_cast<size_t>(i) * stride;
      out[3 * i] = loadReal(x.type, record + x.offset);
      out[3 * i + 1] = loadReal(y.type, record + y.offset);
      out[3 * i + 2] = loadReal(z.type, record + z.offset);
    }
  }
  // x − x is 0 for a finite x and NaN otherwise (as in checkIndices): one vectorised pass.
  if (!((mesh.vertices.array() - mesh.vertices.array()).sum() == 0.0)) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!mesh.vertices.row(i).allFinite()) {
        fail(name, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
      }
    }
  }
  const Property* red = e.find("red");
  const Property* green = e.find("green");
  const Property* blue = e.find("blue");
  if (red == nullptr || green == nullptr || blue == nullptr || red->type != Scalar::UInt8 || green->type != Scalar::UInt8 ||
      blue->type != Scalar::UInt8 || n == 0) {
    return;
  }
  mesh.colours.resize(n, 3);
  std::uint8_t* rgb = mesh.colours.data();
  for (Eigen::Index i = 0; i < n; ++i) {
    const char* record = data + static_cast<size_t>(i) * stride;
    rgb[3 * i] = static_cast<std::uint8_t>(record[red->offset]);
    rgb[3 * i + 1] = static_cast<std::uint8_t>(record[green->offset]);
    rgb[3 * i + 2] = static_cast<std::uint8_t>(record[blue->offset]);
  }
}

[[noreturn]] void failIndex(std::string_view name, unsigned long long face, std::uint32_t index, Scalar type,
                            Eigen::Index nVertices) {
  const std::string shown = type == Scalar::UInt32 ? std::to_string(index) : std::to_string(static_cast<std::int32_t>(index));
  fail(name, "face " + std::to_string(face) + " refers to vertex " + shown + ", but there are " +
                 std::to_string(nVertices) + " vertices");
}

// Reads the face records at `data`, of which `left` bytes remain, into mesh.faces; returns
// their bytes. Indices are checked against the vertices already read.
size_t readFaces(std::string_view name, const Element& e, const char* data, size_t left, TriangleMesh& mesh) {
  size_t prefix = 0;  // scalar bytes before the list, then after it
  size_t suffix = 0;
  const Property* list = nullptr;
  for (const Property& p : e.properties) {
    if (p.list) {
      list = &p;
    } else {
      (list == nullptr ? prefix : suffix) += sizeOf(p.type);
    }
  }
  const size_t countBytes = sizeOf(list->countType);
  checkRoom(name, e, prefix + countBytes + 3 * 4 + suffix, left);
  const auto nVertices = static_cast<std::uint32_t>(mesh.nVertices());  // checked to fit an int
  const auto isIndex = [&](std::int32_t v) { return static_cast<std::uint32_t>(v) < nVertices; };

  // The common layout: uchar counts, no other property, all triangles.
  if (countBytes == 1 && prefix == 0 && suffix == 0) {
    const auto n = static_cast<Eigen::Index>(e.count);
    Eigen::Index f = 0;
    while (f < n && data[static_cast<size_t>(f) * 13] == 3) ++f;
    if (f == n) {
      mesh.faces.resize(n, 3);
      int* out = mesh.faces.data();
      for (f = 0; f < n; ++f) std::memcpy(out + 3 * f, data + static_cast<size_t>(f) * 13 + 1, 12);
      if (n > 0 && !(mesh.faces.minCoeff() >= 0 && mesh.faces.maxCoeff() < mesh.nVertices())) {
        for (f = 0; f < n; ++f) {
          for (int k = 0; k < 3; ++k) {
            const int v = out[3 * f + k];
            if (!isIndex(v)) {
              failIndex(name, static_cast<unsigned long long>(f), static_cast<std::uint32_t>(v), list->type,
                        mesh.nVertices());
            }
          }
        }
      }
      return static_cast<size_t>(n) * 13;
    }
  }

  // Any polygons: a first pass finds the records' ends and counts the triangles of the fans
  // (at most one per index, so bounded by the bytes), a second fills them.
  const auto cornersAt = [&](const char* p) -> long long {
    if (countBytes == 1) return static_cast<long long>(static_cast<unsigned char>(*p));
    return static_cast<long long>(load<std::int32_t>(p));
  };
  size_t at = 0;
  unsigned long long triangles = 0;
  for (unsigned long long f = 0; f < e.count; ++f) {
    const auto cutOff = [&] { fail(name, "face " + std::to_string(f) + " is cut off by the end of the data (truncated)"); };
    if (left - at < prefix + countBytes) cutOff();
    at += prefix;
    const long long corners = cornersAt(data + at);
    at += countBytes;
    if (corners < 3) {
      fail(name, "face " + std::to_string(f) + " has " + std::to_string(corners) + " corners; a face needs at least three");
    }
    const auto indexBytes = static_cast<unsigned long long>(corners) * 4;
    if (indexBytes + suffix > left - at) cutOff();
    at += static_cast<size_t>(indexBytes) + suffix;
    triangles += static_cast<unsigned long long>(corners) - 2;
  }
  mesh.faces.resize(static_cast<Eigen::Index>(triangles), 3);
  int* out = mesh.faces.data();
  at = 0;
  for (unsigned long long f = 0; f < e.count; ++f) {
    at += prefix;
    const long long corners = cornersAt(data + at);
    at += countBytes;
    const char* indices = data + at;
    for (long long k = 0; k < corners; ++k) {
      const auto v = load<std::int32_t>(indices + 4 * k);
      if (!isIndex(v)) failIndex(name, f, static_cast<std::uint32_t>(v), list->type, mesh.nVertices());
    }
    const auto first = load<std::int32_t>(indices);
    for (long long k = 1; k + 1 < corners; ++k) {
      out[0] = first;
      std::memcpy(out + 1, indices + 4 * k, 8);
      out += 3;
    }
    at += static_cast<size_t>(corners) * 4 + suffix;
  }
  return at;
}

}  // namespace

std::string plyBytes(const TriangleMesh& mesh) {
  checkIndices(mesh, "the mesh written as PLY");
  const bool colours = mesh.colours.rows() == mesh.nVertices() && mesh.nVertices() > 0;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment Sartor\nelement vertex " + std::to_string(mesh.nVertices()) +
                       "\nproperty double x\nproperty double y\nproperty double z\n";
  if (colours) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "element face " + std::to_string(mesh.nFaces()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const auto nV = static_cast<size_t>(mesh.nVertices());
  const auto nF = static_cast<size_t>(mesh.nFaces());
  const size_t stride = colours ? 27 : 24;
  std::string bytes(header.size() + nV * stride + nF * 13, '\0');
  char* out = bytes.data();
  std::memcpy(out, header.data(), header.size());
  out += header.size();
  const double* xyz = mesh.vertices.data();
  if (colours) {
    const std::uint8_t* rgb = mesh.colours.data();
    for (size_t i = 0; i < nV; ++i, out += 27) {
      std::memcpy(out, xyz + 3 * i, 24);
      std::memcpy(out + 24, rgb + 3 * i, 3);
    }
  } else if (nV > 0) {
    std::memcpy(out, xyz, nV * 24);
    out += nV * 24;
  }
  const int* corners = mesh.faces.data();
  for (size_t f = 0; f < nF; ++f, out += 13) {
    out[0] = 3;
    std::memcpy(out + 1, corners + 3 * f, 12);
  }
  return bytes;
}

TriangleMesh meshFromPlyBytes(std::string_view bytes, std::string_view name) {
  const Header header = parseHeader(bytes, name);
  checkLayout(name, header);
  TriangleMesh mesh;
  size_t pos = header.dataStart;
  for (const Element& e : header.elements) {
    const size_t left = bytes.size() - pos;
    if (e.name == "vertex") {
      checkRoom(name, e, e.fixedBytes, left);
      if (e.count > static_cast<unsigned long long>(std::numeric_limits<int>::max())) {
        fail(name, std::to_string(e.count) + " vertices, more than an int index reaches");
      }
      readVertices(name, e, bytes.data() + pos, mesh);
      pos += static_cast<size_t>(e.count) * e.fixedBytes;
    } else if (e.name == "face") {
      pos += readFaces(name, e, bytes.data() + pos, left, mesh);
    } else {
      // Fixed-size elements of other kinds (checkLayout refused lists) are skipped.
      checkRoom(name, e, e.fixedBytes, left);
      pos += static_cast<size_t>(e.count) * e.fixedBytes;
    }
  }
  return mesh;
}

}  // namespace sartor::geom
