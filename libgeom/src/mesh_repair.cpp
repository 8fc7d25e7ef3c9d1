// Hole filling and isotropic remeshing on CGAL's Surface_mesh: the CGAL templates stay here.
#include "sartor/geom/mesh_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <array>
#include <iterator>
#include <string>
#include <vector>

#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The mesh as a consistently oriented manifold Surface_mesh: the soup repaired (degenerate
// and duplicate faces dropped), oriented, its non-manifold vertices duplicated.
Surface toSurface(const TriangleMesh& mesh) {
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(mesh.nVertices()));
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) points.emplace_back(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(static_cast<size_t>(mesh.nFaces()));
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    faces.push_back({static_cast<std::size_t>(mesh.faces(f, 0)), static_cast<std::size_t>(mesh.faces(f, 1)), static_cast<std::size_t>(mesh.faces(f, 2))});
  }
  PMP::repair_polygon_soup(points, faces);
  PMP::orient_polygon_soup(points, faces);
  Surface surface;
  PMP::polygon_soup_to_polygon_mesh(points, faces, surface);
  return surface;
}

TriangleMesh fromSurface(const Surface& surface) {
  TriangleMesh mesh;
  std::vector<Eigen::Index> index(surface.num_vertices() + surface.number_of_removed_vertices(), -1);
  mesh.vertices.resize(static_cast<Eigen::Index>(surface.number_of_vertices()), 3);
  Eigen::Index n = 0;
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    mesh.vertices.row(n) << p.x(), p.y(), p.z();
    index[static_cast<size_t>(v.idx())] = n++;
  }
  mesh.faces.resize(static_cast<Eigen::Index>(surface.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (const auto face : surface.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(face), surface)) {
      if (k < 3) mesh.faces(f, k) = static_cast<int>(index[static_cast<size_t>(v.idx())]);
      ++k;
    }
    if (k != 3) throw InvalidInput("mesh repair: a face of " + std::to_string(k) + " vertices in a triangle mesh");
    ++f;
  }
  return mesh;
}

}  // namespace

HoleFilling fillHoles(const TriangleMesh& mesh, int largestHole, const Progress& progress) {
  Surface surface = toSurface(mesh);
  std::vector<Surface::Halfedge_index> loops;
  PMP::extract_boundary_cycles(surface, std::back_inserter(loops));
  HoleFilling out;
  out.holes = static_cast<int>(loops.size());
  const auto before = static_cast<Eigen::Index>(surface.number_of_faces());
  for (size_t k = 0; k < loops.size(); ++k) {
    progress.report(static_cast<double>(k) / static_cast<double>(loops.size()), "filling the holes");
    int edges = 0;
    for (auto h : CGAL::halfedges_around_face(loops[k], surface)) (void)h, ++edges;
    if (edges > largestHole) continue;
    std::vector<Surface::Face_index> patch;
    std::vector<Surface::Vertex_index> added;
    const auto result = PMP::triangulate_refine_and_fair_hole(surface, loops[k], std::back_inserter(patch), std::back_inserter(added));
    if (std::get<0>(result)) ++out.filled;
  }
  // A non-manifold edge split apart by the repair leaves two borders along one line (a slit of
  // two edges, which no triangle fills): sewn back together.
  PMP::stitch_borders(surface);
  surface.collect_garbage();
  progress.report(1.0, "filling the holes");
  out.added = static_cast<Eigen::Index>(surface.number_of_faces()) - before;
  out.mesh = fromSurface(surface);
  return out;
}

TriangleMesh remeshIsotropic(const TriangleMesh& mesh, double edgeLength, int iterations, const Progress& progress) {
  if (!(edgeLength > 0.0)) throw InvalidInput("remeshing: an edge length of " + std::to_string(edgeLength) + " mm, expected a positive one");
  Surface surface = toSurface(mesh);
  progress.report(0.0, "remeshing");
  // Edges much shorter than the target (a fine scan's, or the fusion's slivers) collapsed
  // first, shortest first to their midpoints, down to half the target: the remeshing's own
  // collapses on a million small faces took 40 s, these a few.
  namespace SMS = CGAL::Surface_mesh_simplification;
  SMS::edge_collapse(surface, SMS::Edge_length_stop_predicate<double>(0.5 * edgeLength),
                     CGAL::parameters::get_cost(SMS::Edge_length_cost<Surface>()).get_placement(SMS::Midpoint_placement<Surface>()));
  surface.collect_garbage();
  progress.report(0.3, "remeshing");
  PMP::isotropic_remeshing(faces(surface), edgeLength, surface, PMP::parameters::number_of_iterations(iterations).protect_constraints(false));
  surface.collect_garbage();
  progress.report(1.0, "remeshing");
  return fromSurface(surface);
}

}  // namespace sartor::geom
