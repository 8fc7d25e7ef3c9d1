#include "calibration_opencv.hpp"

#include <opencv2/calib3d.hpp>
#include <string>

#include "sartor/geom/error.hpp"

namespace sartor::scan::detail {

std::vector<cv::Point3f> objectPoints(const std::vector<Eigen::Vector3d>& corners, const BoardObservation& observation) {
  if (observation.cornerIds.size() != observation.pixels.size()) {
    throw InvalidInput("view '" + observation.imageName + "': as many corner ids as corner pixels expected");
  }
  std::vector<cv::Point3f> points;
  points.reserve(observation.cornerIds.size());
  for (int id : observation.cornerIds) {
    if (id < 0 || static_cast<size_t>(id) >= corners.size()) {
      throw InvalidInput("view '" + observation.imageName + "': corner id " + std::to_string(id) + " is not on the board");
    }
    const Eigen::Vector3d& c = corners[static_cast<size_t>(id)];
    points.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
  }
  return points;
}

std::vector<cv::Point2f> imagePoints(const BoardObservation& observation) {
  std::vector<cv::Point2f> points;
  points.reserve(observation.pixels.size());
  for (const Eigen::Vector2d& p : observation.pixels) points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  return points;
}

cv::Mat cameraMatrix(const CameraIntrinsics& c) { return (cv::Mat_<double>(3, 3) << c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0); }

cv::Mat distortionCoefficients(const CameraIntrinsics& c) {
  cv::Mat d(5, 1, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = c.distortion[static_cast<size_t>(i)];
  return d;
}

Eigen::Isometry3d pose(const cv::Mat& rotation, const cv::Mat& translation) {
  cv::Mat r;
  if (rotation.total() == 3) {
    cv::Rodrigues(rotation, r);
  } else {
    rotation.convertTo(r, CV_64F);
  }
  cv::Mat t;
  translation.convertTo(t, CV_64F);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = r.at<double>(i, j);
    out.translation()(i) = t.at<double>(i);
  }
  return out;
}

}  // namespace sartor::scan::detail
