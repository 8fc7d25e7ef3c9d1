#include "sartor/scan/multiview_registration.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <thread>

#include "point_tree.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

// Every view's sampled points as they are this round, with the view each came from.
struct Points {
  std::vector<Eigen::Vector3f> at, normal;
  std::vector<int> view;
};

// Up to `n` of the view's points with a normal, evenly spread over its list.
std::vector<std::size_t> sample(const PointCloud& view, std::size_t n) {
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < view.points.size(); ++i) {
    if (view.points[i].allFinite() && view.normals[i].allFinite() && view.normals[i].squaredNorm() > 0.5f) usable.push_back(i);
  }
  if (usable.size() <= n) return usable;
  std::vector<std::size_t> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(usable[k * usable.size() / n]);
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

double ViewRegistration::angleDeg() const { return Eigen::AngleAxisd(correction.linear()).angle() * 180.0 / std::numbers::pi; }

Registration registerViews(const std::vector<PointCloud>& views, const RegistrationOptions& options, const geom::Progress& progress) {
  if (views.size() < 2) throw InvalidInput("registration: " + std::to_string(views.size()) + " view(s); at least two are needed");
  if (options.maxRounds < 1 || options.pointsPerView < 10 || !(options.maxPairDistance > 0.0) || !(options.rejectBeyondRms > 0.0) ||
      !(options.converged > 0.0) || !(options.poorResidual > 1.0) || !(options.minOverlap >= 0.0 && options.minOverlap < 1.0) ||
      !(options.poorOverlap >= 0.0 && options.poorOverlap < 1.0)) {
    throw InvalidInput("registration: options out of range (at least one round and ten points a view, positive distances and limits)");
  }
  const int n = static_cast<int>(views.size());
  // Each view offers every other of its sampled points as a source; all of them are targets.
  std::vector<std::vector<std::size_t>> sampled(views.size());
  for (int v = 0; v < n; ++v) {
    const PointCloud& view = views[static_cast<std::size_t>(v)];
    if (view.normals.size() != view.points.size()) throw InvalidInput("registration: view " + std::to_string(v) + " has no normals");
    sampled[static_cast<std::size_t>(v)] = sample(view, 2 * options.pointsPerView);
  }
  Registration out;
  out.views.resize(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (std::size_t i : sampled[v]) out.views[v].middle += views[v].points[i].cast<double>() / static_cast<double>(sampled[v].size());
  }
  double reach = options.maxPairDistance;
  Points points;
  for (int round = 0; round < options.maxRounds; ++round) {
    progress.report(static_cast<double>(round) / options.maxRounds, "registering the views");
    points.at.clear(), points.normal.clear(), points.view.clear();
    for (int v = 0; v < n; ++v) {
      const Eigen::Isometry3f c = out.views[static_cast<std::size_t>(v)].correction.cast<float>();
      for (std::size_t i : sampled[static_cast<std::size_t>(v)]) {
        points.at.push_back(c * views[static_cast<std::size_t>(v)].points[i]);
        points.normal.push_back(c.linear() * views[static_cast<std::size_t>(v)].normals[i]);
        points.view.push_back(v);
      }
    }
    const PointsAdaptor adaptor{points.at};
    const PointTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    // Each view's points as they are, and its centroid (the views turn about their centroids).
    std::vector<Eigen::Vector3d> centre(views.size(), Eigen::Vector3d::Zero());
    std::vector<std::size_t> first(views.size() + 1, 0);
    for (std::size_t i = 0; i < points.at.size(); ++i) ++first[static_cast<std::size_t>(points.view[i]) + 1];
    for (std::size_t v = 0; v < views.size(); ++v) first[v + 1] += first[v];
    for (std::size_t i = 0; i < points.at.size(); ++i) {
      const auto v = static_cast<std::size_t>(points.view[i]);
      centre[v] += points.at[i].cast<double>() / static_cast<double>(first[v + 1] - first[v]);
    }
    // The normal equations of all the views' small motions at once (6 unknowns a view): each
    // pair of a point p of view v and the nearest point q (normal n) of another view w gives
    // the residual (p − q)·n, moved by v's motion as [(p − c_v) × n, n] and by w's as
    // −[(q − c_w) × n, n].
    const auto size = static_cast<Eigen::Index>(6 * views.size());
    struct Sums {
      Eigen::MatrixXd H;
      Eigen::VectorXd g;
      std::vector<double> squares;
      std::vector<std::size_t> pairs, offered;
    };
    const auto accumulate = [&](int firstView, Sums& sums) {
      sums.H = Eigen::MatrixXd::Zero(size, size), sums.g = Eigen::VectorXd::Zero(size);
      sums.squares.assign(views.size(), 0.0), sums.pairs.assign(views.size(), 0), sums.offered.assign(views.size(), 0);
      constexpr std::size_t kNeighbours = 8;
      std::array<std::size_t, kNeighbours> found{};
      std::array<float, kNeighbours> d2{};
      for (int v = firstView; v < n; v += 2) {
        const auto vi = static_cast<std::size_t>(v);
        for (std::size_t i = first[vi]; i < first[vi + 1]; i += 2) {  // every other point is a source
          ++sums.offered[vi];
          const std::size_t got = tree.knnSearch(points.at[i].data(), kNeighbours, found.data(), d2.data());
          for (std::size_t k = 0; k < got; ++k) {
            const int w = points.view[found[k]];
            if (w == v) continue;  // its own points are no evidence
            if (!(std::sqrt(d2[k]) <= reach)) break;
            const Eigen::Vector3d p = points.at[i].cast<double>(), q = points.at[found[k]].cast<double>();
            const Eigen::Vector3d nq = points.normal[found[k]].cast<double>();
            if (!(points.normal[i].cast<double>().dot(nq) >= options.minNormalCos)) break;
            const double r = (p - q).dot(nq);
            Eigen::Matrix<double, 6, 1> Jv, Jw;
            Jv << (p - centre[vi]).cross(nq), nq;
            Jw << (q - centre[static_cast<std::size_t>(w)]).cross(nq), nq;
            const Eigen::Index a = 6 * v, c = 6 * w;
            sums.H.block<6, 6>(a, a) += Jv * Jv.transpose(), sums.H.block<6, 6>(c, c) += Jw * Jw.transpose();
            sums.H.block<6, 6>(a, c) -= Jv * Jw.transpose(), sums.H.block<6, 6>(c, a) -= Jw * Jv.transpose();
            sums.g.segment<6>(a) -= Jv * r, sums.g.segment<6>(c) += Jw * r;
            sums.squares[vi] += r * r, ++sums.pairs[vi];
            break;
          }
        }
      }
    };
    std::array<Sums, 2> sums;
    std::thread other(accumulate, 1, std::ref(sums[1]));
    accumulate(0, sums[0]);
    other.join();
    const Eigen::MatrixXd H = sums[0].H + sums[1].H;
    const Eigen::VectorXd g = sums[0].g + sums[1].g;
    // The first view holds the frame: its unknowns are left out.
    Eigen::MatrixXd Hf = H.bottomRightCorner(size - 6, size - 6);
    Eigen::VectorXd gf = g.tail(size - 6);
    // A weak pull of each view back to its calibrated pose (a millionth of each unknown's own
    // curvature, on the whole correction so far): where a view sees a symmetric part only (a
    // ball turned about its centre, a cylinder along its axis) its pairs leave a motion free,
    // which noise alone would otherwise choose; elsewhere it is outweighed.
    for (int v = 1; v < n; ++v) {
      const ViewRegistration& view = out.views[static_cast<std::size_t>(v)];
      Eigen::Matrix<double, 6, 1> so_far;
      const Eigen::AngleAxisd turn(view.correction.linear());
      so_far << turn.angle() * turn.axis(), view.correction * view.middle - view.middle;
      for (int d = 0; d < 6; ++d) {
        const Eigen::Index i = 6 * (v - 1) + d;
        const double pull = 1e-6 * Hf(i, i) + 1e-12;
        Hf(i, i) += pull, gf(i) -= pull * so_far(d);
      }
    }
    const Eigen::VectorXd x = Hf.ldlt().solve(gf);
    double largest = 0.0;
    std::vector<double> residuals;
    for (int v = 0; v < n; ++v) {
      const auto vi = static_cast<std::size_t>(v);
      ViewRegistration& view = out.views[vi];
      const std::size_t pairs = sums[0].pairs[vi] + sums[1].pairs[vi], offered = sums[0].offered[vi] + sums[1].offered[vi];
      view.pairs = pairs, view.overlap = offered == 0 ? 0.0 : static_cast<double>(pairs) / static_cast<double>(offered);
      view.rms = pairs == 0 ? 0.0 : std::sqrt((sums[0].squares[vi] + sums[1].squares[vi]) / static_cast<double>(pairs));
      if (pairs >= 30) residuals.push_back(view.rms);
      if (v == 0) continue;
      const Eigen::Matrix<double, 6, 1> step = x.segment<6>(6 * (v - 1));
      const double angle = step.head<3>().norm();
      const Eigen::Matrix3d R = angle > 0.0 ? Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
      view.correction = Eigen::Translation3d(centre[vi] + step.tail<3>()) * Eigen::Isometry3d(R) * Eigen::Translation3d(-centre[vi]) * view.correction;
      largest = std::max({largest, angle * 180.0 / std::numbers::pi, step.tail<3>().norm()});
    }
    out.rounds = round + 1;
    out.medianRms = median(residuals);
    // The pairs' reach narrows as the views close up, but no faster than by a quarter a round:
    // cut to three residuals at once, the pairs of views still 30 mm apart were all dropped.
    reach = std::clamp(std::max(options.rejectBeyondRms * out.medianRms, 0.75 * reach), 2.0, options.maxPairDistance);
    if (largest < options.converged) {
      out.converged = true;
      break;
    }
  }
  std::vector<double> overlaps;
  for (const ViewRegistration& view : out.views) overlaps.push_back(view.overlap);
  out.medianOverlap = median(overlaps);
  for (int v = 0; v < n; ++v) {
    ViewRegistration& view = out.views[static_cast<std::size_t>(v)];
    std::ostringstream why;
    why.precision(0);
    if (view.pairs < 30 || view.overlap < options.minOverlap || view.overlap < options.poorOverlap * out.medianOverlap) {
      why << std::fixed << "only " << 100.0 * view.overlap << " % of its points lie on the other views' surface (the views' median: "
          << 100.0 * out.medianOverlap << " %)";
    } else if (view.rms > options.poorResidual * out.medianRms && view.rms > out.medianRms + 1.0) {
      why.precision(1);
      why << std::fixed << "its points lie " << view.rms << " mm off the other views' surface (the views' median: " << out.medianRms << " mm)";
    } else {
      continue;
    }
    view.registered = false;
    view.problem = why.str();
  }
  progress.report(1.0, "registering the views");
  return out;
}

}  // namespace sartor::scan
