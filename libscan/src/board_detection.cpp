#include "sartor/scan/board_detection.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/imgproc.hpp>

#include "charuco_opencv.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

cv::Mat asMat(const BoardImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height)) {
    throw InvalidInput("image '" + image.name + "': its pixels do not match its size");
  }
  return {image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data())};
}

/// The grey level of the image at the board point (x, y) (in units of squares from corner 0),
/// through the homography of the detected corners.
double greyAt(const cv::Mat& grey, const cv::Mat& boardToImage, double x, double y) {
  std::vector<cv::Point2d> in{{x, y}}, out;
  cv::perspectiveTransform(in, out, boardToImage);
  const int u = static_cast<int>(std::lround(out[0].x)), v = static_cast<int>(std::lround(out[0].y));
  if (u < 0 || v < 0 || u >= grey.cols || v >= grey.rows) return 128.0;
  return grey.at<uint8_t>(v, u);
}

/// cv::cornerSubPix with OpenCV's sample's half-window of 11 px, or with `fit` a window that
/// stays inside the squares around each corner when they are small in the image.
void refineCorners(const cv::Mat& grey, const CalibrationBoard& board, bool fit, std::vector<cv::Point2f>& corners) {
  double spacing = fit ? 1e9 : 100.0;
  for (int j = 0; fit && j < board.rows; ++j) {
    for (int i = 0; i + 1 < board.columns; ++i) {
      spacing = std::min(spacing, cv::norm(corners[static_cast<size_t>(j * board.columns + i + 1)] - corners[static_cast<size_t>(j * board.columns + i)]));
    }
  }
  const int half = std::clamp(static_cast<int>(0.35 * spacing), 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 1e-4));
}

std::optional<BoardObservation> detectChessboard(const CalibrationBoard& board, const BoardImage& image, ChessboardCorners method) {
  const cv::Mat grey = asMat(image);
  const cv::Size pattern(board.columns, board.rows);
  std::vector<cv::Point2f> corners;
  if (method == ChessboardCorners::SubPixel || !cv::findChessboardCornersSB(grey, pattern, corners, cv::CALIB_CB_ACCURACY)) {
    if (!cv::findChessboardCorners(grey, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK)) return std::nullopt;
    refineCorners(grey, board, method == ChessboardCorners::SectorBased, corners);
  }
  // OpenCV may start from either end: corner 0 has the black square diagonally before it.
  std::vector<cv::Point2f> grid;
  for (int j = 0; j < board.rows; ++j) {
    for (int i = 0; i < board.columns; ++i) grid.emplace_back(static_cast<float>(i), static_cast<float>(j));
  }
  const cv::Mat h = cv::findHomography(grid, corners);
  if (!h.empty() && greyAt(grey, h, -0.5, -0.5) > greyAt(grey, h, 0.5, -0.5)) std::reverse(corners.begin(), corners.end());

  BoardObservation observation{image.name, image.width, image.height, {}, {}};
  for (size_t k = 0; k < corners.size(); ++k) {
    observation.cornerIds.push_back(static_cast<int>(k));
    observation.pixels.emplace_back(corners[k].x, corners[k].y);
  }
  return observation;
}

std::optional<BoardObservation> detectCharuco(const CalibrationBoard& board, const BoardImage& image) {
  const cv::Mat grey = asMat(image);
  const auto charuco = detail::charucoBoard(board);
  const auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;  // the ChArUco corners are refined instead
  std::vector<std::vector<cv::Point2f>> markers, rejected;
  std::vector<int> markerIds;
  cv::aruco::detectMarkers(grey, charuco->dictionary, markers, markerIds, parameters, rejected);
  if (markerIds.empty()) return std::nullopt;
  cv::Ptr<cv::aruco::Board> asBoard = charuco.staticCast<cv::aruco::Board>();
  cv::aruco::refineDetectedMarkers(grey, asBoard, markers, markerIds, rejected);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(markers, markerIds, grey, charuco, corners, ids);
  if (ids.size() < 6 || cv::aruco::testCharucoCornersCollinear(charuco, ids)) return std::nullopt;
  BoardObservation observation{image.name, image.width, image.height, ids, {}};
  // OpenCV 4.6's interpolated ChArUco corners come out half a pixel right of and below where
  // cornerSubPix puts the same corners (measured on exact renders, where the shift is
  // (0.500, 0.500) px, and on OpenCV's tutorial photographs, (0.49–0.53, 0.43–0.50) px):
  // moved back, they are unbiased.
  constexpr double kOpenCVCharucoShift = CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR == 6 ? 0.5 : 0.0;
  for (const cv::Point2f& p : corners) observation.pixels.emplace_back(p.x - kOpenCVCharucoShift, p.y - kOpenCVCharucoShift);
  return observation;
}

}  // namespace

std::optional<BoardObservation> detectBoard(const CalibrationBoard& board, const BoardImage& image, ChessboardCorners method) {
  validateBoard(board);
  return board.kind == BoardKind::Chessboard ? detectChessboard(board, image, method) : detectCharuco(board, image);
}

}  // namespace sartor::scan
