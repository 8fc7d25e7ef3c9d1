// Poisson surface reconstruction on CGAL's Poisson_reconstruction_function and surface mesher
// (the CGAL templates stay here).
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Poisson_reconstruction_function.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/property_map.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sartor/geom/error.hpp"
#include "sartor/geom/point_set.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Sphere = Kernel::Sphere_3;
using PointWithNormal = std::pair<Point, Vector>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using Function = CGAL::Poisson_reconstruction_function<Kernel>;
using MesherTriangulation = CGAL::Surface_mesh_default_triangulation_3;
using Complex = CGAL::Surface_mesh_complex_2_in_triangulation_3<MesherTriangulation>;
using ImplicitSurface = CGAL::Implicit_surface_3<Kernel, Function>;
using Surface = CGAL::Surface_mesh<Point>;

constexpr const char* kWhat = "Poisson reconstruction";
constexpr std::size_t kFewestPoints = 100;

// Called by the reconstruction's triangulation before each input point is inserted (in the
// construction and between the rounds of Delaunay refinement): progress through the points,
// and a chance to cancel.
struct InsertionVisitor {
  const Progress* progress;
  double from, to;
  std::size_t total;
  std::size_t* inserted;
  void before_insertion() const {
    if ((++*inserted & 0xfff) == 0) {
      progress->report(from + (to - from) * static_cast<double>(std::min(*inserted, total)) / static_cast<double>(total), "Poisson: inserting the points");
    }
  }
};

// The Poisson system's solver, a model of CGAL's SparseLinearAlgebraTraits_d: the same
// Jacobi-preconditioned conjugate gradients as CGAL's default (Eigen's ConjugateGradient on the
// lower triangle, Eigen's default tolerance and at most 2n iterations), its loop written out so
// that a solve of 15 s (300,000 points) reports progress and can be cancelled.
class ConjugateGradient {
 public:
  using NT = double;
  using Matrix = CGAL::Eigen_sparse_symmetric_matrix<double>;
  using Vector = CGAL::Eigen_vector<double>;

  ConjugateGradient(const Progress* progress, double from, double to) : progress_(progress), from_(from), to_(to) {}

  bool linear_solver(const Matrix& a, const Vector& b, Vector& x, NT& d) const {
    d = 1.0;  // no homogeneous coordinate
    const auto& m = a.eigen_object();
    const auto sym = m.selfadjointView<Eigen::Lower>();
    const Eigen::Index n = m.rows();
    x.setZero(n);
    const double rhs2 = b.squaredNorm();
    if (rhs2 == 0.0) return true;
    Eigen::VectorXd inverseDiagonal = m.diagonal();
    for (Eigen::Index i = 0; i < n; ++i) inverseDiagonal[i] = inverseDiagonal[i] != 0.0 ? 1.0 / inverseDiagonal[i] : 1.0;
    const double tolerance = Eigen::NumTraits<double>::epsilon();
    const double threshold = std::max(tolerance * tolerance * rhs2, std::numeric_limits<double>::min());
    Eigen::VectorXd r = b;
    double r2 = r.squaredNorm();
    Eigen::VectorXd p = inverseDiagonal.cwiseProduct(r);
    Eigen::VectorXd z(n), ap(n);
    double rz = r.dot(p);
    // Progress as the residual's fall on a log scale, from |b|² to the threshold.
    const double span = std::log(threshold / rhs2);
    double done = 0.0;
    for (Eigen::Index k = 0; k < 2 * n && r2 >= threshold; ++k) {
      ap.noalias() = sym * p;
      const double alpha = rz / p.dot(ap);
      x += alpha * p;
      r -= alpha * ap;
      r2 = r.squaredNorm();
      if (r2 < threshold) break;
      z = inverseDiagonal.cwiseProduct(r);
      const double previous = rz;
      rz = r.dot(z);
      p = z + (rz / previous) * p;
      if ((k & 0x3f) == 0) {
        done = std::max(done, std::clamp(std::log(r2 / rhs2) / span, 0.0, 1.0));
        progress_->report(from_ + (to_ - from_) * done, "Poisson: solving");
      }
    }
    return std::isfinite(r2) && std::sqrt(r2 / rhs2) <= tolerance;
  }

 private:
  const Progress* progress_;
  double from_, to_;
};

// The surface mesher draws its first points on the level set with CGAL's default random
// generator, which is seeded from the clock: seeded here so that a run does not depend on the
// time of day, and its state given back afterwards. (The mesher still orders some of its work
// by the memory addresses of its cells, so a mesh can differ slightly from one process state
// to another.)
class SeededDefaultRandom {
 public:
  SeededDefaultRandom() {
    CGAL::get_default_random().save_state(saved_);
    CGAL::get_default_random() = CGAL::Random(0);
  }
  ~SeededDefaultRandom() { CGAL::get_default_random().restore_state(saved_); }
  SeededDefaultRandom(const SeededDefaultRandom&) = delete;
  SeededDefaultRandom& operator=(const SeededDefaultRandom&) = delete;

 private:
  CGAL::Random::State saved_;
};

std::vector<PointWithNormal> checkedInput(const OrientedPoints& input) {
  const std::size_t n = input.points.size();
  if (n < kFewestPoints) throw InvalidInput(std::string(kWhat) + ": " + std::to_string(n) + " points, expected at least " + std::to_string(kFewestPoints));
  if (input.normals.size() != n) {
    throw InvalidInput(std::string(kWhat) + ": " + std::to_string(input.normals.size()) + " normals for " + std::to_string(n) +
                       " points, expected one per point (estimateNormals gives them)");
  }
  std::vector<PointWithNormal> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = input.points[i];
    const Eigen::Vector3d& v = input.normals[i];
    if (!p.allFinite()) throw InvalidInput(std::string(kWhat) + ": point " + std::to_string(i) + " is not finite");
    const double length = v.norm();
    if (!std::isfinite(length) || !(length > 0.0)) throw InvalidInput(std::string(kWhat) + ": the normal of point " + std::to_string(i) + " is not finite or zero");
    out.emplace_back(Point(p.x(), p.y(), p.z()), Vector(v.x() / length, v.y() / length, v.z() / length));
  }
  return out;
}

void checkOptions(const PoissonOptions& o) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!std::isfinite(o.spacing) || o.spacing < 0.0) throw InvalidInput(std::string(kWhat) + ": a spacing of " + std::to_string(o.spacing) + " mm, expected 0 (computed) or positive");
  if (!positive(o.angle) || o.angle > 30.0) {
    // The surface mesher terminates for angle bounds up to 30° only (Boissonnat and Oudot).
    throw InvalidInput(std::string(kWhat) + ": an angle bound of " + std::to_string(o.angle) + "°, expected one in (0, 30]");
  }
  if (!positive(o.radius)) throw InvalidInput(std::string(kWhat) + ": a radius bound of " + std::to_string(o.radius) + " × spacing, expected a positive one");
  if (!positive(o.distance)) throw InvalidInput(std::string(kWhat) + ": a distance bound of " + std::to_string(o.distance) + " × spacing, expected a positive one");
}

TriangleMesh fromSurface(const Surface& surface) {
  TriangleMesh mesh;
  std::vector<int> index(surface.num_vertices() + surface.number_of_removed_vertices(), -1);
  mesh.vertices.resize(static_cast<Eigen::Index>(surface.number_of_vertices()), 3);
  int n = 0;
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    mesh.vertices.row(n) << p.x(), p.y(), p.z();
    index[static_cast<std::size_t>(v.idx())] = n++;
  }
  mesh.faces.resize(static_cast<Eigen::Index>(surface.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (const auto face : surface.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(face), surface)) {
      if (k < 3) mesh.faces(f, k) = index[static_cast<std::size_t>(v.idx())];
      ++k;
    }
    if (k != 3) throw InvalidInput(std::string(kWhat) + ": the mesher gave a face of " + std::to_string(k) + " vertices");
    ++f;
  }
  return mesh;
}

}  // namespace

TriangleMesh poissonSurface(const OrientedPoints& input, const PoissonOptions& options, const Progress& progress) {
  checkOptions(options);
  const std::vector<PointWithNormal> points = checkedInput(input);

  // The stages' shares of the progress as timed on 300,000 points: spacing 1 s, inserting
  // the points 10 s, further Delaunay refinement and the system's assembly 14 s (no report
  // inside), the solve 15 s, the meshing 1 s.
  progress.report(0.0, "Poisson: spacing");
  double spacing = options.spacing;
  if (spacing == 0.0) spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6, CGAL::parameters::point_map(PointMap()));
  if (!(spacing > 0.0)) throw InvalidInput(std::string(kWhat) + ": the points' average spacing is 0 (all points coincide?)");
  progress.report(0.03, "Poisson: spacing");

  // The indicator function: the points inserted in a 3D Delaunay triangulation, refined, and
  // the Poisson equation solved on it; then shifted to 0 at the points' median and negative
  // inside.
  progress.report(0.03, "Poisson: implicit function");
  std::size_t inserted = 0;
  const InsertionVisitor visitor{&progress, 0.03, 0.3, points.size(), &inserted};
  Function function(points.begin(), points.end(), PointMap(), NormalMap(), visitor);
  if (!function.compute_implicit_function(ConjugateGradient(&progress, 0.6, 0.97), visitor)) {
    throw InvalidInput(std::string(kWhat) + ": the conjugate gradients did not converge on the Poisson equation (normals not consistently oriented, or degenerate points?)");
  }
  progress.report(0.97, "Poisson: implicit function");

  // Its zero level set meshed within a sphere well beyond the points (as CGAL's
  // poisson_surface_reconstruction_delaunay does), the bisection along Delaunay edges to a
  // thousandth of the distance bound.
  progress.report(0.97, "Poisson: meshing");
  const Point inner = function.get_inner_point();
  const double radius = std::sqrt(function.bounding_sphere().squared_radius());
  const double meshingRadius = 5.0 * radius;
  const double bisectionError = options.distance * spacing / 1000.0;
  const ImplicitSurface surface(function, Sphere(inner, meshingRadius * meshingRadius), bisectionError / meshingRadius);
  const CGAL::Surface_mesh_default_criteria_3<MesherTriangulation> criteria(options.angle, options.radius * spacing, options.distance * spacing);
  MesherTriangulation triangulation;
  Complex complex(triangulation);
  const SeededDefaultRandom seeded;
  CGAL::make_surface_mesh(complex, surface, criteria, CGAL::Manifold_with_boundary_tag());
  if (complex.number_of_facets() == 0) throw InvalidInput(std::string(kWhat) + ": the mesher found no surface in the implicit function");
  progress.report(0.99, "Poisson: meshing");

  Surface out;
  CGAL::facets_in_complex_2_to_triangle_mesh(complex, out);
  TriangleMesh mesh = fromSurface(out);
  // The facets come out consistently oriented, but which way round depends on the
  // triangulation: turned so that they face the side the normals point to (positive volume).
  if (enclosedVolume(mesh) < 0.0) mesh.faces.col(1).swap(mesh.faces.col(2));
  // The facets come out in the order of the mesher's cells in memory: each rotated to start at
  // its least vertex (its orientation kept) and sorted, so that the same triangles always come
  // in the same order.
  std::vector<std::array<int, 3>> faces(static_cast<std::size_t>(mesh.nFaces()));
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto row = static_cast<Eigen::Index>(f);
    faces[f] = {mesh.faces(row, 0), mesh.faces(row, 1), mesh.faces(row, 2)};
    std::rotate(faces[f].begin(), std::min_element(faces[f].begin(), faces[f].end()), faces[f].end());
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  progress.report(1.0, "Poisson: meshing");
  return mesh;
}

}  // namespace sartor::geom
