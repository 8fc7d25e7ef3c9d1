#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sartor/geom/input_frame.hpp"
#include "sartor/geom/mesh.hpp"

namespace sartor::geom {

/// A mesh read from a file, in the project frame, with what the reader noticed.
struct MeshFile {
  TriangleMesh mesh;
  std::vector<std::string> warnings;
};

/// How to read a mesh file.
struct MeshReadOptions {
  InputFrame frame;                 ///< the file's units and axes (not for glTF)
  std::vector<std::string> groups;  ///< OBJ groups to keep (all when empty)
};

/// Reads a triangle mesh, choosing the format by the file's extension:
///  - .gltf / .glb (glTF 2.0, through tinygltf): the format's own frame (metres, +Y up,
///    +Z front) is used and `frame` is ignored (a warning says so if it is not the default);
///  - .off, .ply (text or binary, with vertex colours), .stl (text or binary) through CGAL,
///    .obj through tinyobjloader (with `groups`): `frame` gives the file's units and axes.
/// Polygons are split into triangles. Throws sartor::FileError naming the file and what is
/// wrong (missing, unreadable, malformed, counts that do not fit the file's size, a group
/// that is not there).
[[nodiscard]] MeshFile readMesh(const std::filesystem::path& path, const MeshReadOptions& options);
[[nodiscard]] MeshFile readMesh(const std::filesystem::path& path, const InputFrame& frame = {});

/// Writes a mesh atomically, by extension: .gltf / .glb in metres (glTF's frame); .off, .ply
/// (binary), .stl (binary) and .obj in millimetres in the project frame.
void writeMesh(const std::filesystem::path& path, const TriangleMesh& mesh);

/// The extensions readMesh and writeMesh know, e.g. for a file dialog's filter.
[[nodiscard]] const std::vector<std::string>& meshExtensions();

// The format-specific readers and writers behind readMesh / writeMesh.
[[nodiscard]] TriangleMesh readGltf(const std::filesystem::path& path, std::vector<std::string>& warnings);
void writeGltf(const std::filesystem::path& path, const TriangleMesh& mesh);
[[nodiscard]] TriangleMesh readOff(const std::filesystem::path& path);
void writeOff(const std::filesystem::path& path, const TriangleMesh& mesh);
[[nodiscard]] TriangleMesh readPly(const std::filesystem::path& path);
void writePly(const std::filesystem::path& path, const TriangleMesh& mesh);

/// The mesh as the bytes of a binary PLY file (what writePly writes). O(#V + #F).
/// Throws sartor::InvalidInput (checkIndices) for a face index out of range or a non-finite vertex.
[[nodiscard]] std::string plyBytes(const TriangleMesh& mesh);
/// A mesh from the bytes of a binary little-endian PLY: vertices with x, y, z as float or double
/// (other fixed-size scalar properties skipped, uchar red/green/blue kept as colours), faces as a
/// list with a uchar or int count and int or uint indices (polygons split into a fan of
/// triangles); other elements after the faces (fixed-size only) ignored. `name` names the data
/// in messages. Throws sartor::FileError ("<name>: ...") for anything else (text PLY,
/// big-endian, a count the bytes cannot hold, truncated data, an index out of range, a
/// non-finite coordinate) — never reads past the end, never allocates from a header count
/// before checking it against the byte count. O(#V + #F); bytes after the last element are
/// ignored.
[[nodiscard]] TriangleMesh meshFromPlyBytes(std::string_view bytes, std::string_view name);

[[nodiscard]] TriangleMesh readStl(const std::filesystem::path& path);
void writeStl(const std::filesystem::path& path, const TriangleMesh& mesh);
[[nodiscard]] TriangleMesh readObj(const std::filesystem::path& path, const std::vector<std::string>& groups,
                                   std::vector<std::string>& warnings);
void writeObj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace sartor::geom
