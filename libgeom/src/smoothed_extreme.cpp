#include "smoothed_extreme.hpp"

#include <algorithm>
#include <vector>

namespace sartor::geom {

SmoothedExtreme smoothedExtreme(const TriangleMesh& mesh, int direction) {
  constexpr double kBand = 25.0, kTop = 1.0;  // mm
  const auto height = [&](Eigen::Index v) { return direction * mesh.vertices(v, 1); };
  const double extreme = direction > 0 ? mesh.vertices.col(1).maxCoeff() : -mesh.vertices.col(1).minCoeff();
  std::vector<int> band;
  std::vector<int> index(static_cast<size_t>(mesh.nVertices()), -1);
  for (Eigen::Index v = 0; v < mesh.nVertices(); ++v) {
    if (height(v) > extreme - kBand) index[static_cast<size_t>(v)] = static_cast<int>(band.size()), band.push_back(static_cast<int>(v));
  }
  std::vector<std::vector<int>> neighbours(band.size());
  std::vector<char> inner(band.size(), 1);  // all its neighbours in the band
  for (Eigen::Index f = 0; f < mesh.nFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = index[static_cast<size_t>(mesh.faces(f, k))];
      if (i < 0) continue;
      for (int j = 1; j < 3; ++j) {
        // (Only its neighbours in the band: a coarse mesh's long edges reach far from it.)
        if (const int n = index[static_cast<size_t>(mesh.faces(f, (k + j) % 3))]; n >= 0) {
          neighbours[static_cast<size_t>(i)].push_back(n);
        } else {
          inner[static_cast<size_t>(i)] = 0;
        }
      }
    }
  }
  std::vector<double> raw(band.size());
  for (size_t i = 0; i < band.size(); ++i) {
    std::sort(neighbours[i].begin(), neighbours[i].end());
    neighbours[i].erase(std::unique(neighbours[i].begin(), neighbours[i].end()), neighbours[i].end());
    raw[i] = height(band[i]);
  }
  // One pass of the neighbours' means over `y`.
  const auto smoothed = [&](const std::vector<double>& y) {
    std::vector<double> out(band.size());
    for (size_t i = 0; i < band.size(); ++i) {
      double sum = y[i];
      for (int n : neighbours[i]) sum += y[static_cast<size_t>(n)];
      out[i] = sum / static_cast<double>(neighbours[i].size() + 1);
    }
    return out;
  };
  const std::vector<double> once = smoothed(raw), twice = smoothed(once);
  std::vector<double> second;  // |r - the neighbours' mean r|, r = raw - once
  for (size_t i = 0; i < band.size(); ++i) {
    // (Away from the band's edge, whose vertices lack the neighbours below it.)
    double sum = 0.0;
    int m = 0;
    bool inside = inner[i] != 0;
    for (int n : neighbours[i]) sum += raw[static_cast<size_t>(n)] - once[static_cast<size_t>(n)], ++m, inside = inside && inner[static_cast<size_t>(n)];
    if (inside && m >= 3) second.push_back(std::abs(raw[i] - once[i] - sum / m));
  }
  double noise = 0.0;
  if (second.size() >= 50) {  // (a coarse synthetic mesh is not a scan)
    std::nth_element(second.begin(), second.begin() + static_cast<std::ptrdiff_t>(second.size() / 2), second.end());
    noise = second[second.size() / 2];
  }
  const double w = std::clamp((noise - 0.45) / 0.2, 0.0, 1.0);
  std::vector<double> y(band.size());
  for (size_t i = 0; i < band.size(); ++i) y[i] = (1.0 - w) * raw[i] + w * twice[i];
  const double top = *std::max_element(y.begin(), y.end());
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  int n = 0;
  for (size_t i = 0; i < band.size(); ++i) {
    if (y[i] > top - kTop) middle += Eigen::Vector2d(mesh.vertices(band[i], 0), mesh.vertices(band[i], 2)), ++n;
  }
  return {direction * top, middle / n, w};
}

}  // namespace sartor::geom
