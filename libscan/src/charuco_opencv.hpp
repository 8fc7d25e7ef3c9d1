#pragma once
// OpenCV's ChArUco objects for a CalibrationBoard; private to libscan.
#include <opencv2/aruco/charuco.hpp>
#include <string_view>

#include "sartor/scan/board.hpp"

namespace sartor::scan::detail {

/// OpenCV's predefined dictionary of that name ("6x6_250"); throws sartor::InvalidInput.
[[nodiscard]] cv::Ptr<cv::aruco::Dictionary> charucoDictionary(std::string_view name);

/// The cv::aruco board for a ChArUco CalibrationBoard (mm).
[[nodiscard]] cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const CalibrationBoard& board);

}  // namespace sartor::scan::detail
