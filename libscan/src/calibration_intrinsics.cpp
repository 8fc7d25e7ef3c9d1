#include "sartor/scan/calibration_intrinsics.hpp"

#include <map>
#include <opencv2/calib3d.hpp>
#include <utility>

#include "calibration_opencv.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

/// The size most images have (the first one's when sizes tie).
std::pair<int, int> commonSize(std::span<const BoardImage> images) {
  std::map<std::pair<int, int>, int> counts;
  for (const BoardImage& image : images) ++counts[{image.width, image.height}];
  std::pair<int, int> best{images.front().width, images.front().height};
  for (const BoardImage& image : images) {
    if (counts[{image.width, image.height}] > counts[best]) best = {image.width, image.height};
  }
  return best;
}

int calibrationFlags(const CalibrationOptions& options) {
  int flags = 0;
  if (options.fixAspectRatio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.zeroTangentDistortion) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.fixK3) flags |= cv::CALIB_FIX_K3;
  return flags;
}

}  // namespace

CameraCalibration calibrateFromObservations(const CalibrationBoard& board, std::span<const BoardObservation> observations, int width,
                                            int height, const CalibrationOptions& options) {
  validateBoard(board);
  if (static_cast<int>(observations.size()) < std::max(options.minViews, 1)) {
    throw InvalidInput("calibration needs at least " + std::to_string(std::max(options.minViews, 1)) + " views of the board, has " +
                       std::to_string(observations.size()));
  }
  const std::vector<Eigen::Vector3d> corners = boardCorners(board);
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> imagePoints;
  for (const BoardObservation& o : observations) {
    if (o.imageWidth != width || o.imageHeight != height) {
      throw InvalidInput("view '" + o.imageName + "' is " + sizeText(o.imageWidth, o.imageHeight) + ", the calibration " + sizeText(width, height));
    }
    objectPoints.push_back(detail::objectPoints(corners, o));
    imagePoints.push_back(detail::imagePoints(o));
  }
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat deviationsIntrinsic, deviationsExtrinsic, perView;
  CameraCalibration result;
  result.board = board;
  result.flags = calibrationFlags(options);
  result.rms = cv::calibrateCamera(objectPoints, imagePoints, cv::Size(width, height), k, d, rvecs, tvecs, deviationsIntrinsic,
                                   deviationsExtrinsic, perView, result.flags,
                                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  result.intrinsics = {width, height, k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2), k.at<double>(1, 2), {}};
  for (int i = 0; i < 5; ++i) result.intrinsics.distortion[static_cast<size_t>(i)] = d.at<double>(i);
  for (size_t v = 0; v < observations.size(); ++v) {
    result.views.push_back({observations[v].imageName, perView.at<double>(static_cast<int>(v)), static_cast<int>(observations[v].pixels.size()),
                            detail::pose(rvecs[v], tvecs[v])});
  }
  return result;
}

CameraCalibration calibrateCamera(const CalibrationBoard& board, std::span<const BoardImage> images, const CalibrationOptions& options) {
  validateBoard(board);
  if (images.empty()) throw InvalidInput("calibration: no images");
  const auto [width, height] = commonSize(images);
  std::vector<BoardObservation> found;
  std::vector<RejectedImage> rejected;
  for (const BoardImage& image : images) {
    if (image.width != width || image.height != height) {
      rejected.push_back({image.name, "is " + sizeText(image.width, image.height) + ", the other images " + sizeText(width, height)});
    } else if (std::optional<BoardObservation> o = detectBoard(board, image, options.chessboardCorners)) {
      found.push_back(std::move(*o));
    } else {
      rejected.push_back({image.name, "no " + boardSpec(board) + " found"});
    }
  }
  if (static_cast<int>(found.size()) < std::max(options.minViews, 1)) {
    std::string list;
    for (const RejectedImage& r : rejected) list += "\n  " + r.imageName + ": " + r.reason;
    throw InvalidInput("calibration needs the board in at least " + std::to_string(std::max(options.minViews, 1)) + " images, found it in " +
                       std::to_string(found.size()) + " of " + std::to_string(images.size()) + (list.empty() ? "" : "; rejected:" + list));
  }
  CameraCalibration result = calibrateFromObservations(board, found, width, height, options);
  result.rejected = std::move(rejected);
  return result;
}

}  // namespace sartor::scan
