#include "sartor/scan/board_render.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <tuple>
#include <utility>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

/// The layout's black rectangles bucketed by square, so that a sample tests a few only.
class LayoutLookup {
 public:
  explicit LayoutLookup(const CalibrationBoard& board) : layout_(boardLayout(board)), cell_(board.squareMm) {
    const BoardRectangle& p = layout_.paper;
    nx_ = static_cast<int>(std::ceil((p.x1 - p.x0) / cell_)) + 1;
    ny_ = static_cast<int>(std::ceil((p.y1 - p.y0) / cell_)) + 1;
    buckets_.resize(static_cast<size_t>(nx_ * ny_));
    for (size_t k = 0; k < layout_.black.size(); ++k) {
      const BoardRectangle& r = layout_.black[k];
      for (int j = cellOf(r.y0, p.y0); j <= cellOf(r.y1, p.y0); ++j) {
        for (int i = cellOf(r.x0, p.x0); i <= cellOf(r.x1, p.x0); ++i) {
          if (i >= 0 && j >= 0 && i < nx_ && j < ny_) buckets_[static_cast<size_t>(j * nx_ + i)].push_back(k);
        }
      }
    }
  }

  /// 0 black, 1 white paper, 2 beyond the paper.
  [[nodiscard]] int at(double x, double y) const {
    const BoardRectangle& p = layout_.paper;
    if (x < p.x0 || x >= p.x1 || y < p.y0 || y >= p.y1) return 2;
    const int i = cellOf(x, p.x0), j = cellOf(y, p.y0);
    for (size_t k : buckets_[static_cast<size_t>(j * nx_ + i)]) {
      const BoardRectangle& r = layout_.black[k];
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return 0;
    }
    return 1;
  }

 private:
  [[nodiscard]] int cellOf(double v, double origin) const { return static_cast<int>(std::floor((v - origin) / cell_)); }

  BoardLayout layout_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<size_t>> buckets_;
};

/// The offsets within a pixel of a Fibonacci lattice of `n` samples (n a Fibonacci number):
/// unlike a regular grid, its points project to distinct, evenly spread places along any
/// direction, so that no edge, whatever its angle, is snapped to a sub-pixel step.
std::vector<Eigen::Vector2d> fibonacciLattice(int n) {
  int a = 1, b = 1;
  while (b < n) std::tie(a, b) = std::pair(b, a + b);
  std::vector<Eigen::Vector2d> offsets;
  for (int i = 0; i < b; ++i) {
    const double y = (i + 0.5) / b;
    const double x = std::fmod((static_cast<double>(i) * a + 0.5) / b, 1.0);
    offsets.emplace_back(x, y);
  }
  return offsets;
}

}  // namespace

BoardRenderer::BoardRenderer(const CameraIntrinsics& camera, const BoardRenderOptions& options) : camera_(camera), options_(options) {
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0.0) || !(camera.fy > 0.0)) {
    throw InvalidInput("board renderer: the camera needs a positive size and focal lengths");
  }
  if (options.samplesPerPixel < 1 || options.samplesPerPixel > 1000) throw InvalidInput("board renderer: samplesPerPixel must be 1 to 1000");
  // The rays at the pixels' corners; a sample's ray is interpolated between its pixel's four
  // (the undistortion varies far too slowly over a pixel for that to matter).
  std::vector<cv::Point2d> corners;
  corners.reserve(static_cast<size_t>(camera.width + 1) * (camera.height + 1));
  for (int v = 0; v <= camera.height; ++v) {
    for (int u = 0; u <= camera.width; ++u) corners.emplace_back(u - 0.5, v - 0.5);
  }
  const cv::Matx33d k(camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0);
  const std::vector<double> d(camera.distortion.begin(), camera.distortion.end());
  std::vector<cv::Point2d> rays;
  cv::undistortPoints(corners, rays, k, d, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  rays_.resize(2 * rays.size());
  for (size_t i = 0; i < rays.size(); ++i) rays_[2 * i] = rays[i].x, rays_[2 * i + 1] = rays[i].y;
  samples_ = options.samplesPerPixel == 1 ? std::vector<Eigen::Vector2d>{{0.5, 0.5}} : fibonacciLattice(options.samplesPerPixel);
}

BoardImage BoardRenderer::render(const CalibrationBoard& board, const Eigen::Isometry3d& boardToCamera, const std::string& name) const {
  const LayoutLookup lookup(board);
  const Eigen::Matrix3d r = boardToCamera.linear();
  const Eigen::Vector3d t = boardToCamera.translation();
  const Eigen::Vector3d normal = r.col(2);
  const double offset = normal.dot(t);
  const double levels[3] = {static_cast<double>(options_.black), static_cast<double>(options_.white), static_cast<double>(options_.background)};
  const int w = camera_.width;
  const size_t stride = static_cast<size_t>(w) + 1;
  auto ray = [this](size_t corner) { return Eigen::Vector2d(rays_[2 * corner], rays_[2 * corner + 1]); };

  BoardImage image{name, w, camera_.height, std::vector<uint8_t>(static_cast<size_t>(w) * camera_.height)};
  for (int v = 0; v < camera_.height; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t c00 = static_cast<size_t>(v) * stride + static_cast<size_t>(u);
      const Eigen::Vector2d r00 = ray(c00), r10 = ray(c00 + 1), r01 = ray(c00 + stride), r11 = ray(c00 + stride + 1);
      double sum = 0.0;
      for (const Eigen::Vector2d& s : samples_) {
        const Eigen::Vector2d xy = (1 - s.y()) * ((1 - s.x()) * r00 + s.x() * r10) + s.y() * ((1 - s.x()) * r01 + s.x() * r11);
        const Eigen::Vector3d direction(xy.x(), xy.y(), 1.0);
        const double along = normal.dot(direction);
        const double depth = std::abs(along) > 1e-12 ? offset / along : -1.0;
        if (depth <= 0.0) {
          sum += levels[2];
          continue;
        }
        const Eigen::Vector3d onBoard = r.transpose() * (depth * direction - t);
        sum += levels[lookup.at(onBoard.x(), onBoard.y())];
      }
      image.pixels[static_cast<size_t>(v) * w + u] = static_cast<uint8_t>(std::lround(sum / static_cast<double>(samples_.size())));
    }
  }
  return image;
}

}  // namespace sartor::scan
