#pragma once
// The images the calibrate commands read, and the ones they leave out, as they print them.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_result.hpp"

namespace sartor::cli {

/// The board images at `paths`, in order; each file OpenCV cannot read is added to
/// `unreadable` by its name.
[[nodiscard]] std::vector<scan::BoardImage> readBoardImages(const std::vector<std::string>& paths, std::vector<scan::RejectedImage>& unreadable);

/// Prints the rejected images to `text` under "rejected N images:" (`what`: "image", or
/// "pair" for pairs), one with its reason a line, and returns them as JSON
/// ([{"image", "reason"}]); nothing printed where none was rejected.
[[nodiscard]] nlohmann::json listRejected(const std::vector<scan::RejectedImage>& rejected, const std::string& what, std::ostream& text);

}  // namespace sartor::cli
