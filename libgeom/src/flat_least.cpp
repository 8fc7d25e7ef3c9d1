#include "flat_least.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>

namespace sartor::geom {

double leastOfFlatProfile(const std::vector<double>& ys, const std::function<double(size_t)>& value, double y0, double bandwidth) {
  std::vector<std::optional<double>> values(ys.size());
  const auto at = [&](size_t i) {
    if (!values[i]) values[i] = value(i);
    return *values[i];
  };
  double centre = y0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    double lo = centre, hi = centre;
    for (size_t i = 0; i < ys.size(); ++i) {
      const double u = ys[i] - centre, t = std::abs(u) / bandwidth;
      if (t >= 1.0) continue;
      const double w = std::pow(1.0 - t * t * t, 3);
      const Eigen::Vector3d row(1.0, u, u * u);
      normal += w * row * row.transpose(), rhs += w * at(i) * row;
      lo = std::min(lo, ys[i]), hi = std::max(hi, ys[i]);
    }
    if (lo > centre - 0.5 * bandwidth || hi < centre + 0.5 * bandwidth) return iteration == 0 ? y0 : centre;
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);
    // (A straight profile's curvature comes out as rounding, of either sign.)
    if (!(c(2) * bandwidth * bandwidth > 1e-9 * (1.0 + std::abs(c(0))))) return centre;
    const double step = std::clamp(-c(1) / (2.0 * c(2)), lo - centre, hi - centre);  // (within the samples)
    centre += step;
    if (std::abs(step) < 0.01) break;
  }
  return centre;
}

}  // namespace sartor::geom
