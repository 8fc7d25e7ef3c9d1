// Point-set processing on CGAL's k-d tree and Point_set_processing_3: outliers, normals,
// thinning, trimming a reconstruction to its samples (the CGAL templates stay here).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <thread>
#include <utility>

#include "sartor/geom/error.hpp"
#include "sartor/geom/point_set.hpp"

namespace sartor::geom {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using SearchTraits = CGAL::Search_traits_3<Kernel>;
using NeighbourSearch = CGAL::Orthogonal_k_neighbor_search<SearchTraits>;
using Tree = NeighbourSearch::Tree;

// The points as CGAL's, each checked finite; `what` names the function in the message.
std::vector<Point> toCgal(std::span<const Eigen::Vector3d> points, const char* what) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!p.allFinite()) throw InvalidInput(std::string(what) + ": point " + std::to_string(i) + " is not finite");
    out.emplace_back(p.x(), p.y(), p.z());
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> statisticalInliers(std::span<const Eigen::Vector3d> points, int neighbours, double sigmas) {
  constexpr const char* what = "statistical outlier removal";
  if (points.empty()) throw InvalidInput(std::string(what) + ": no points");
  if (neighbours < 1) throw InvalidInput(std::string(what) + ": " + std::to_string(neighbours) + " neighbours, expected at least 1");
  if (static_cast<std::size_t>(neighbours) >= points.size()) {
    throw InvalidInput(std::string(what) + ": " + std::to_string(neighbours) + " neighbours among " + std::to_string(points.size()) +
                       " points, expected fewer neighbours than points");
  }
  if (!(sigmas > 0.0) || !std::isfinite(sigmas)) throw InvalidInput(std::string(what) + ": " + std::to_string(sigmas) + " standard deviations, expected a positive number");
  const std::vector<Point> cgal = toCgal(points, what);
  Tree tree(cgal.begin(), cgal.end());
  tree.build();
  // Each point's mean distance to its k nearest other points: the query returns the point
  // itself (or a duplicate of it, at the same distance 0) among k + 1, which is skipped.
  // Two threads, each every other point: the tree, built, is only read.
  std::vector<double> mean(cgal.size());
  const auto some = [&](std::size_t first) {
    for (std::size_t i = first; i < cgal.size(); i += 2) {
      const NeighbourSearch search(tree, cgal[i], static_cast<unsigned int>(neighbours + 1));
      double sum = 0.0;
      bool selfSkipped = false;
      int n = 0;
      for (const auto& [q, squared] : search) {
        if (!selfSkipped && squared == 0.0) {
          selfSkipped = true;
          continue;
        }
        if (n == neighbours) break;
        sum += std::sqrt(squared);
        ++n;
      }
      mean[i] = sum / n;
    }
  };
  std::thread other(some, 1);
  some(0);
  other.join();
  // The statistics over all points, the sample standard deviation as PCL and Open3D take it.
  const double mu = std::accumulate(mean.begin(), mean.end(), 0.0) / static_cast<double>(mean.size());
  double squares = 0.0;
  for (const double d : mean) squares += (d - mu) * (d - mu);
  const double sigma = mean.size() > 1 ? std::sqrt(squares / static_cast<double>(mean.size() - 1)) : 0.0;
  const double threshold = mu + sigmas * sigma;
  std::vector<std::uint8_t> keep(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i) keep[i] = mean[i] <= threshold ? 1 : 0;
  return keep;
}

std::vector<Eigen::Vector3d> estimateNormals(std::span<const Eigen::Vector3d> points, std::span<const Eigen::Vector3d> viewpoints, int neighbours) {
  constexpr const char* what = "normal estimation";
  if (points.size() < 3) throw InvalidInput(std::string(what) + ": " + std::to_string(points.size()) + " points, expected at least 3");
  if (viewpoints.size() != 1 && viewpoints.size() != points.size()) {
    throw InvalidInput(std::string(what) + ": " + std::to_string(viewpoints.size()) + " viewpoints for " + std::to_string(points.size()) +
                       " points, expected one or one per point");
  }
  for (std::size_t i = 0; i < viewpoints.size(); ++i) {
    if (!viewpoints[i].allFinite()) throw InvalidInput(std::string(what) + ": viewpoint " + std::to_string(i) + " is not finite");
  }
  if (neighbours < 3 || static_cast<std::size_t>(neighbours) >= points.size()) {
    throw InvalidInput(std::string(what) + ": " + std::to_string(neighbours) + " neighbours among " + std::to_string(points.size()) +
                       " points, expected at least 3 and fewer than the points");
  }
  const std::vector<Point> cgal = toCgal(points, what);
  std::vector<std::pair<Point, Vector>> oriented;
  oriented.reserve(cgal.size());
  for (const Point& p : cgal) oriented.emplace_back(p, Vector(0.0, 0.0, 0.0));
  // pca_estimate_normals keeps the neighbourhoods in its own k-d tree; it fits the plane to
  // the point and its k nearest others.
  CGAL::pca_estimate_normals<CGAL::Sequential_tag>(oriented, static_cast<unsigned int>(neighbours),
                                                   CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector>>())
                                                       .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point, Vector>>()));
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(points.size());
  for (std::size_t i = 0; i < oriented.size(); ++i) {
    const Vector& v = oriented[i].second;
    Eigen::Vector3d n(v.x(), v.y(), v.z());
    const double length = n.norm();
    n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d& eye = viewpoints.size() == 1 ? viewpoints[0] : viewpoints[i];
    if (n.dot(eye - points[i]) < 0.0) n = -n;
    normals.push_back(n);
  }
  return normals;
}

std::vector<std::size_t> gridSimplify(std::span<const Eigen::Vector3d> points, double cell) {
  constexpr const char* what = "grid simplification";
  if (!(cell > 0.0) || !std::isfinite(cell)) throw InvalidInput(std::string(what) + ": a cell of " + std::to_string(cell) + " mm, expected a positive size");
  const std::vector<Point> cgal = toCgal(points, what);
  std::vector<std::size_t> indices(cgal.size());
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  if (indices.empty()) return indices;
  const auto removed = CGAL::grid_simplify_point_set(indices, cell, CGAL::parameters::point_map(CGAL::make_property_map(cgal)));
  indices.erase(removed, indices.end());
  std::sort(indices.begin(), indices.end());
  return indices;
}

std::vector<std::size_t> thinToBudget(std::span<const Eigen::Vector3d> points, std::size_t budget) {
  constexpr const char* what = "thinning to a budget";
  if (budget == 0) throw InvalidInput(std::string(what) + ": a budget of 0 points, expected at least 1");
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput(std::string(what) + ": point " + std::to_string(i) + " is not finite");
    box.extend(points[i]);
  }
  std::vector<std::size_t> all(points.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (points.size() <= budget) return all;
  const double diagonal = box.diagonal().norm();
  if (!(diagonal > 0.0)) return {0};  // all points coincide: one cell whatever its size
  // The count falls with the cell size roughly as a power (−2 on a surface, −3 in a volume),
  // though not strictly monotonically (the grid's phase): bracket [fine, coarse] with fine
  // keeping more than the budget and coarse not, then bisect the logarithm, keeping the
  // best count seen that fits.
  std::vector<std::size_t> best;
  const auto fits = [&](double cell) {
    std::vector<std::size_t> kept = gridSimplify(points, cell);
    const bool ok = kept.size() <= budget;
    if (ok && kept.size() > best.size()) best = std::move(kept);
    return ok;
  };
  const auto closeEnough = [&] { return static_cast<double>(best.size()) >= 0.98 * static_cast<double>(budget); };
  double fine = diagonal / std::sqrt(static_cast<double>(budget));  // the estimate for a surface
  double coarse = fine;
  if (fits(fine)) {
    // Halved until too many are kept: each halving multiplies the count by 4 to 8.
    for (int round = 0;; ++round) {
      if (round == 40) return best;  // more points than the budget that no grid tells apart
      coarse = fine;
      fine *= 0.5;
      if (!fits(fine)) break;
    }
  } else {
    // Doubled until few enough are kept. A grid aligned on the origin keeps up to 8 cells
    // however coarse when the points straddle its planes: a smaller budget takes the
    // coarsest grid's first points.
    for (int round = 0;; ++round) {
      if (round == 60) {
        std::vector<std::size_t> kept = gridSimplify(points, coarse);
        kept.resize(std::min(kept.size(), budget));
        return kept;
      }
      fine = coarse;
      coarse *= 2.0;
      if (fits(coarse)) break;
    }
  }
  for (int round = 0; round < 24 && !closeEnough() && coarse / fine > 1.0 + 1e-9; ++round) {
    const double middle = std::sqrt(fine * coarse);
    (fits(middle) ? coarse : fine) = middle;
  }
  return best;
}

TriangleMesh trimFarFromPoints(const TriangleMesh& mesh, std::span<const Eigen::Vector3d> points, double maxDistance) {
  constexpr const char* what = "trimming to the samples";
  if (points.empty()) throw InvalidInput(std::string(what) + ": no points");
  if (!(maxDistance > 0.0) || !std::isfinite(maxDistance)) throw InvalidInput(std::string(what) + ": a distance of " + std::to_string(maxDistance) + " mm, expected a positive one");
  checkIndices(mesh, "the mesh to trim");
  const std::vector<Point> cgal = toCgal(points, what);
  Tree tree(cgal.begin(), cgal.end());
  tree.build();
  const double limit = maxDistance * maxDistance;
  std::vector<Eigen::Index> keptFaces;
  keptFaces.reserve(static_cast<std::size_t>(mesh.nFaces()));
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d c = (mesh.vertices.row(mesh.faces(f, 0)) + mesh.vertices.row(mesh.faces(f, 1)) + mesh.vertices.row(mesh.faces(f, 2))).transpose() / 3.0;
    const NeighbourSearch search(tree, Point(c.x(), c.y(), c.z()), 1);
    if (search.begin()->second <= limit) keptFaces.push_back(f);
  }
  // New indices in the old order for the vertices that a kept face uses, −1 for the others.
  std::vector<int> index(static_cast<std::size_t>(mesh.nVertices()), -1);
  for (const Eigen::Index f : keptFaces) {
    for (int k = 0; k < 3; ++k) index[static_cast<std::size_t>(mesh.faces(f, k))] = 1;
  }
  int n = 0;
  for (int& i : index) {
    if (i > 0) i = n++;
  }
  TriangleMesh out;
  out.vertices.resize(n, 3);
  const bool withNormals = mesh.normals.rows() == mesh.nVertices();
  const bool withColours = mesh.colours.rows() == mesh.nVertices();
  if (withNormals) out.normals.resize(n, 3);
  if (withColours) out.colours.resize(n, 3);
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) {
    const int to = index[static_cast<std::size_t>(v)];
    if (to < 0) continue;
    out.vertices.row(to) = mesh.vertices.row(v);
    if (withNormals) out.normals.row(to) = mesh.normals.row(v);
    if (withColours) out.colours.row(to) = mesh.colours.row(v);
  }
  out.faces.resize(static_cast<Eigen::Index>(keptFaces.size()), 3);
  for (std::size_t k = 0; k < keptFaces.size(); ++k) {
    for (int j = 0; j < 3; ++j) out.faces(static_cast<Eigen::Index>(k), j) = index[static_cast<std::size_t>(mesh.faces(keptFaces[k], j))];
  }
  return out;
}

}  // namespace sartor::geom
