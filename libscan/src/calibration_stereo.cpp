#include "sartor/scan/calibration_stereo.hpp"

#include <map>
#include <opencv2/calib3d.hpp>

#include "calibration_opencv.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

CameraIntrinsics fromOpenCV(const CameraIntrinsics& size, const cv::Mat& k, const cv::Mat& d) {
  CameraIntrinsics c = size;
  c.fx = k.at<double>(0, 0), c.fy = k.at<double>(1, 1), c.cx = k.at<double>(0, 2), c.cy = k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) c.distortion[static_cast<size_t>(i)] = d.at<double>(i);
  return c;
}

}  // namespace

StereoCalibration calibrateStereo(const CalibrationBoard& board, std::span<const BoardObservation> first, std::span<const BoardObservation> second,
                                  const CameraIntrinsics& firstCamera, const CameraIntrinsics& secondCamera, const StereoOptions& options) {
  validateBoard(board);
  if (first.size() != second.size()) {
    throw InvalidInput("stereo calibration: " + std::to_string(first.size()) + " views of the first camera, " + std::to_string(second.size()) +
                       " of the second; expected pairs");
  }
  const std::vector<Eigen::Vector3d> corners = boardCorners(board);
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> points1, points2;
  StereoCalibration result;
  for (size_t i = 0; i < first.size(); ++i) {
    std::map<int, Eigen::Vector2d> inSecond;
    for (size_t k = 0; k < second[i].cornerIds.size(); ++k) inSecond[second[i].cornerIds[k]] = second[i].pixels[k];
    BoardObservation a{first[i].imageName, 0, 0, {}, {}}, b = a;
    for (size_t k = 0; k < first[i].cornerIds.size(); ++k) {
      const auto it = inSecond.find(first[i].cornerIds[k]);
      if (it == inSecond.end()) continue;
      a.cornerIds.push_back(it->first), a.pixels.push_back(first[i].pixels[k]);
      b.cornerIds.push_back(it->first), b.pixels.push_back(it->second);
    }
    if (a.pixels.size() < 4) {
      result.rejected.push_back({first[i].imageName, "fewer than 4 corners seen by both cameras"});
      continue;
    }
    objectPoints.push_back(detail::objectPoints(corners, a));
    points1.push_back(detail::imagePoints(a));
    points2.push_back(detail::imagePoints(b));
  }
  if (static_cast<int>(objectPoints.size()) < std::max(options.minPairs, 1)) {
    throw InvalidInput("stereo calibration needs at least " + std::to_string(std::max(options.minPairs, 1)) + " pairs that see the board, has " +
                       std::to_string(objectPoints.size()));
  }
  cv::Mat k1 = detail::cameraMatrix(firstCamera), d1 = detail::distortionCoefficients(firstCamera);
  cv::Mat k2 = detail::cameraMatrix(secondCamera), d2 = detail::distortionCoefficients(secondCamera);
  cv::Mat r, t, e, f;
  const int flags = options.refineIntrinsics ? cv::CALIB_USE_INTRINSIC_GUESS : cv::CALIB_FIX_INTRINSIC;
  try {
    result.rms = cv::stereoCalibrate(objectPoints, points1, points2, k1, d1, k2, d2, cv::Size(firstCamera.width, firstCamera.height), r, t, e, f,
                                     flags, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-10));
  } catch (const cv::Exception& e) {
    throw InvalidInput("stereo calibration of " + std::to_string(objectPoints.size()) + " pairs failed in OpenCV: " + e.err);
  }
  result.firstToSecond = detail::pose(r, t);
  result.nPairs = static_cast<int>(objectPoints.size());
  result.first = fromOpenCV(firstCamera, k1, d1);
  result.second = fromOpenCV(secondCamera, k2, d2);
  return result;
}

StereoCalibration calibrateDepthToColour(const CalibrationBoard& board, std::span<const BoardImage> infrared, std::span<const BoardImage> colour,
                                         const CameraIntrinsics& depthCamera, const CameraIntrinsics& colourCamera, const StereoOptions& options) {
  if (infrared.size() != colour.size()) {
    throw InvalidInput("depth-to-colour calibration: " + std::to_string(infrared.size()) + " infrared images, " + std::to_string(colour.size()) +
                       " colour; expected pairs");
  }
  std::vector<BoardObservation> first, second;
  std::vector<RejectedImage> rejected;
  for (size_t i = 0; i < infrared.size(); ++i) {
    auto a = detectBoard(board, infrared[i]);
    auto b = detectBoard(board, colour[i]);
    if (a && b) {
      first.push_back(std::move(*a)), second.push_back(std::move(*b));
    } else {
      rejected.push_back({infrared[i].name, std::string("no ") + boardSpec(board) + " found in the " + (a ? "colour image " + colour[i].name : "infrared image")});
    }
  }
  StereoCalibration result = calibrateStereo(board, first, second, depthCamera, colourCamera, options);
  result.rejected.insert(result.rejected.begin(), rejected.begin(), rejected.end());
  return result;
}

}  // namespace sartor::scan
