#include "sartor/scan/calibration_intrinsics.hpp"

#include <map>
#include <optional>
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
  try {
    result.rms = cv::calibrateCamera(objectPoints, imagePoints, cv::Size(width, height), k, d, rvecs, tvecs, deviationsIntrinsic,
                                     deviationsExtrinsic, perView, result.flags,
                                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception& e) {
    throw InvalidInput("calibration of " + std::to_string(observations.size()) + " views failed in OpenCV: " + e.err);
  }
  result.intrinsics = {width, height, k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2), k.at<double>(1, 2), {}};
  for (int i = 0; i < 5; ++i) result.intrinsics.distortion[static_cast<size_t>(i)] = d.at<double>(i);
  for (size_t v = 0; v < observations.size(); ++v) {
    result.views.push_back({observations[v].imageName, perView.at<double>(static_cast<int>(v)), static_cast<int>(observations[v].pixels.size()),
                            detail::pose(rvecs[v], tvecs[v])});
  }
  return result;
}

IntrinsicCalibrator::IntrinsicCalibrator(const CalibrationBoard& board, int width, int height, const CalibrationOptions& options)
    : board_(board), width_(width), height_(height), options_(options) {
  validateBoard(board);
  if (width <= 0 || height <= 0) throw InvalidInput("calibration: the image size must be positive, is " + sizeText(width, height));
}

bool IntrinsicCalibrator::addFrame(const BoardImage& frame) {
  if (frame.width != width_ || frame.height != height_) {
    rejected_.push_back({frame.name, "is " + sizeText(frame.width, frame.height) + ", the other images " + sizeText(width_, height_)});
    return false;
  }
  std::optional<BoardObservation> o = detectBoard(board_, frame, options_.chessboardCorners);
  if (!o) {
    rejected_.push_back({frame.name, "no " + boardSpec(board_) + " found"});
    return false;
  }
  return addObservation(std::move(*o));
}

bool IntrinsicCalibrator::addObservation(BoardObservation observation) {
  if (observation.imageWidth != width_ || observation.imageHeight != height_) {
    rejected_.push_back({observation.imageName, "is " + sizeText(observation.imageWidth, observation.imageHeight) + ", the other images " +
                                                    sizeText(width_, height_)});
    return false;
  }
  if (options_.minCornerMotionPx > 0.0) {
    for (const BoardObservation& kept : views_) {
      // The mean distance between the corners both views saw.
      double sum = 0.0;
      int common = 0;
      for (size_t i = 0; i < observation.cornerIds.size(); ++i) {
        for (size_t j = 0; j < kept.cornerIds.size(); ++j) {
          if (kept.cornerIds[j] == observation.cornerIds[i]) sum += (kept.pixels[j] - observation.pixels[i]).norm(), ++common;
        }
      }
      if (common > 0 && sum / common < options_.minCornerMotionPx) {
        rejected_.push_back({observation.imageName, "nearly the same view as " + kept.imageName});
        return false;
      }
    }
  }
  views_.push_back(std::move(observation));
  return true;
}

CameraCalibration IntrinsicCalibrator::calibrate() const {
  const int minimum = std::max(options_.minViews, 1);
  if (static_cast<int>(views_.size()) < minimum) {
    std::string list;
    for (const RejectedImage& r : rejected_) list += "\n  " + r.imageName + ": " + r.reason;
    throw InvalidInput("calibration needs the board in at least " + std::to_string(minimum) + " images, found it in " + std::to_string(views_.size()) +
                       " of " + std::to_string(views_.size() + rejected_.size()) + (list.empty() ? "" : "; rejected:" + list));
  }
  CameraCalibration result = calibrateFromObservations(board_, views_, width_, height_, options_);
  result.rejected = rejected_;
  return result;
}

CameraCalibration calibrateCamera(const CalibrationBoard& board, std::span<const BoardImage> images, const CalibrationOptions& options) {
  validateBoard(board);
  if (images.empty()) throw InvalidInput("calibration: no images");
  const auto [width, height] = commonSize(images);
  IntrinsicCalibrator calibrator(board, width, height, options);
  for (const BoardImage& image : images) calibrator.addFrame(image);
  return calibrator.calibrate();
}

}  // namespace sartor::scan
