#pragma once
// Private to libscan: a nanoflann k-d tree over a list of float points.

#include <nanoflann.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace sartor::scan {

/// nanoflann's view of a list of points (which must outlive the tree).
struct PointsAdaptor {
  const std::vector<Eigen::Vector3f>& points;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
  [[nodiscard]] float kdtree_get_pt(std::size_t i, std::size_t d) const { return points[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

/// A k-d tree of the points (L2), built on construction.
using PointTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>, PointsAdaptor, 3, std::size_t>;

}  // namespace sartor::scan
