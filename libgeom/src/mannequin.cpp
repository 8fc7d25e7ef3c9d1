// The mannequin's geometry: each part lofted through its sections, tessellated, closed with
// caps, and the parts joined by a boolean union into one watertight body.
#include "sartor/geom/mannequin.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <numeric>
#include <string>
#include <tuple>

#include "mannequin_sections.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/mesh_union.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"
#include "sartor/geom/nurbs/skinning.hpp"
#include "sartor/geom/nurbs/surface_tessellation.hpp"

namespace sartor::geom {
namespace {

// Points per section: enough for the superellipses' corners, few enough for a small loft.
constexpr int kSectionPoints = 32;

const MannequinLimb& trunkFrame() {
  static const MannequinLimb frame;  // horizontal sections, height = y
  return frame;
}

nurbs::Curve sectionCurve(const MannequinLimb& frame, MannequinSection s) {
  s.kneecap = 0.0;  // displaced onto the lofted part (kneecaps)
  const Eigen::MatrixX2d outline = sectionOutline(s, kSectionPoints);
  Eigen::MatrixXd points(kSectionPoints, 3);
  for (int k = 0; k < kSectionPoints; ++k) {
    const double across = (outline(k, 0) - s.centreX) / s.halfWidth;
    const double along = s.height - std::tan(s.tilt) * (outline(k, 1) - s.centreZ) - s.sag * across * across;
    const Eigen::Vector3d p = frame.origin + along * frame.axis + outline(k, 0) * frame.widthAxis + outline(k, 1) * frame.depthAxis;
    points.row(k) = p.transpose();
  }
  // Uniform parameters: every section then has the same knots, and the loft no more spans
  // than one section has (centripetal ones would differ per section and multiply the spans).
  return nurbs::interpolateClosed(points, 3, nurbs::Parameterization::Uniform).curve;
}

// A closed tube from a tessellated closed loft: the seam's two copies of each vertex welded,
// each end closed by a fan to the mean of its rim, all faces turned outwards.
TriangleMesh closedTube(const nurbs::SurfaceTessellation& t) {
  const int nu = t.segmentsU + 1, nv = t.segmentsV + 1, ring = nu - 1;
  const auto id = [&](int i, int j) { return (i % ring) * nv + j; };
  TriangleMesh m;
  m.vertices.resize(ring * nv + 2, 3);
  for (int i = 0; i < ring; ++i) {
    for (int j = 0; j < nv; ++j) m.vertices.row(id(i, j)) = t.mesh.vertices.row(i * nv + j);
  }
  const int bottom = ring * nv, top = bottom + 1;
  m.vertices.row(bottom).setZero(), m.vertices.row(top).setZero();
  for (int i = 0; i < ring; ++i) m.vertices.row(bottom) += m.vertices.row(id(i, 0)) / ring, m.vertices.row(top) += m.vertices.row(id(i, nv - 1)) / ring;
  m.faces.resize(2 * ring * (nv - 1) + 2 * ring, 3);
  Eigen::Index f = 0;
  for (int i = 0; i < ring; ++i) {
    for (int j = 0; j + 1 < nv; ++j) {
      m.faces.row(f++) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      m.faces.row(f++) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
    }
    m.faces.row(f++) << id(i + 1, 0), id(i, 0), bottom;
    m.faces.row(f++) << id(i, nv - 1), id(i + 1, nv - 1), top;
  }
  if (enclosedVolume(m) < 0.0) m.faces.col(1).swap(m.faces.col(2));
  return m;
}

// The sections' kneecaps displaced onto the part's mesh, forward along the depth axis, each
// a bump in angle about its section's front and in height about its level. Lofted with the
// sections, a kneecap would need sections of its own round it (the next ones are a tenth of
// the stature away) and a finer grid for the whole part; displaced, the part keeps the grid
// it has without one, so that its vertices and their order are those of the body without it
// (the scan-defect tests draw their noise vertex by vertex).
void kneecaps(TriangleMesh& part, const MannequinLimb& frame, const std::vector<MannequinSection>& sections) {
  for (const MannequinSection& s : sections) {
    if (!(s.kneecap > 0.0)) continue;
    const double front = s.halfDepth * (1.0 + s.asymmetry);
    for (Eigen::Index v = 0; v < part.nVertices(); ++v) {
      const Eigen::Vector3d p = part.vertices.row(v).transpose() - frame.origin;
      const double along = p.dot(frame.axis) - s.height;
      const double w = (p.dot(frame.widthAxis) - s.centreX) / s.halfWidth, d = (p.dot(frame.depthAxis) - s.centreZ) / front;
      if (d <= 0.0 || std::abs(along) > 4.0 * kKneecapHeight * s.halfDepth) continue;
      part.vertices.row(v) += kneecapBump(s, std::atan2(w, d), along) * frame.depthAxis.transpose();
    }
  }
}

TriangleMesh partMesh(const MannequinLimb& frame, const std::vector<MannequinSection>& sections, double tolerance, double maxEdge,
                      const char* name) {
  if (sections.size() < 4) throw InvalidInput(std::string("mannequin: the ") + name + " needs at least 4 sections");
  std::vector<nurbs::Curve> curves;
  curves.reserve(sections.size());
  for (const MannequinSection& s : sections) {
    if (!(s.halfWidth > 0.0 && s.halfDepth > 0.0)) throw InvalidInput(std::string("mannequin: a section of the ") + name + " has no width or depth");
    curves.push_back(sectionCurve(frame, s));
  }
  const nurbs::Skinning skinning = nurbs::skin(curves);
  TriangleMesh part = closedTube(nurbs::tessellate(skinning.surface, {.chordalTolerance = tolerance, .maxEdgeLength = maxEdge, .normals = false}));
  kneecaps(part, frame, sections);
  return part;
}

TriangleMesh concatenated(const std::vector<TriangleMesh>& meshes) {
  TriangleMesh out;
  Eigen::Index nv = 0, nf = 0;
  for (const TriangleMesh& m : meshes) nv += m.nVertices(), nf += m.nFaces();
  out.vertices.resize(nv, 3), out.faces.resize(nf, 3);
  nv = 0, nf = 0;
  for (const TriangleMesh& m : meshes) {
    out.vertices.middleRows(nv, m.nVertices()) = m.vertices;
    out.faces.middleRows(nf, m.nFaces()) = m.faces.array() + static_cast<int>(nv);
    nv += m.nVertices(), nf += m.nFaces();
  }
  return out;
}

TriangleMesh mirrored(TriangleMesh m) {
  m.vertices.col(0) *= -1.0;
  m.faces.col(1).swap(m.faces.col(2));
  return m;
}

}  // namespace

// The mesh with its vertices sorted by position and its faces by their vertices (each face
// turned to start at its smallest index, keeping its orientation). The union's output order
// follows its internal containers and changed from run to run for the same body, so per-vertex
// data (a test's noise, seeded per vertex) did too. O(#V log #V + #F log #F).
static TriangleMesh canonicalOrder(const TriangleMesh& mesh) {
  std::vector<Eigen::Index> order(static_cast<size_t>(mesh.nVertices()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  const auto& v = mesh.vertices;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::tie(v(a, 1), v(a, 0), v(a, 2)) < std::tie(v(b, 1), v(b, 0), v(b, 2));
  });
  TriangleMesh out = mesh;
  std::vector<int> newIndex(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    newIndex[static_cast<size_t>(order[i])] = static_cast<int>(i);
    out.vertices.row(static_cast<Eigen::Index>(i)) = mesh.vertices.row(order[i]);
    if (mesh.normals.rows() == mesh.nVertices()) out.normals.row(static_cast<Eigen::Index>(i)) = mesh.normals.row(order[i]);
    if (mesh.colours.rows() == mesh.nVertices()) out.colours.row(static_cast<Eigen::Index>(i)) = mesh.colours.row(order[i]);
  }
  std::vector<std::array<int, 3>> faces(static_cast<size_t>(mesh.nFaces()));
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    std::array<int, 3> t{newIndex[static_cast<size_t>(mesh.faces(f, 0))], newIndex[static_cast<size_t>(mesh.faces(f, 1))], newIndex[static_cast<size_t>(mesh.faces(f, 2))]};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    faces[static_cast<size_t>(f)] = t;
  }
  std::sort(faces.begin(), faces.end());
  for (size_t f = 0; f < faces.size(); ++f) out.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return out;
}

TriangleMesh buildMannequin(const MannequinParameters& p, double chordalTolerance, double maxEdgeLength) {
  if (!(p.stature > 0.0)) throw InvalidInput("mannequin: the stature must be positive");
  if (!(chordalTolerance > 0.0)) throw InvalidInput("mannequin: the chordal tolerance must be positive");
  // The trunk, the biggest part, lofted on a second thread while the limbs are lofted here.
  auto trunk = std::async(std::launch::async, [&] { return partMesh(trunkFrame(), p.trunk, chordalTolerance, maxEdgeLength, "trunk"); });
  // Each leg meets only its own foot, and the right side is the left mirrored: the leg and
  // foot are joined once and mirrored, so the one corefinement with the trunk is the only
  // one over the whole body (a second one over the whole body, for the feet, cost as much).
  const TriangleMesh leg = meshUnion({partMesh(p.leg, p.leg.sections, chordalTolerance, maxEdgeLength, "leg"),
                                      partMesh(p.foot, p.foot.sections, chordalTolerance, maxEdgeLength, "foot")},
                                     SelfIntersectionCheck::NearTheIntersection);
  const TriangleMesh arm = partMesh(p.arm, p.arm.sections, chordalTolerance, maxEdgeLength, "arm");
  // Parts that do not touch each other go into the union as one mesh of several shells. The
  // lofts are checked for self-intersections only where they meet: each is a tube of
  // star-shaped sections along a smooth path, sound away from the joins.
  TriangleMesh body = meshUnion({trunk.get(), concatenated({leg, mirrored(leg), arm, mirrored(arm)})}, SelfIntersectionCheck::NearTheIntersection);
  // Soles exactly on the floor and the crown exactly at the stature (the loft between the
  // sections may stray a little from their nominal heights).
  const Eigen::AlignedBox3d box = boundingBox(body);
  const double k = p.stature / box.sizes().y();
  body.vertices.col(1) = (body.vertices.col(1).array() - box.min().y()) * k;
  return canonicalOrder(body);
}

}  // namespace sartor::geom
