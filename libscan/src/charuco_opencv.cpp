#include "charuco_opencv.hpp"

#include <array>
#include <string>
#include <utility>

#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

constexpr std::array<std::pair<std::string_view, cv::aruco::PREDEFINED_DICTIONARY_NAME>, 17> kDictionaries{{
    {"4x4_50", cv::aruco::DICT_4X4_50},       {"4x4_100", cv::aruco::DICT_4X4_100},
    {"4x4_250", cv::aruco::DICT_4X4_250},     {"4x4_1000", cv::aruco::DICT_4X4_1000},
    {"5x5_50", cv::aruco::DICT_5X5_50},       {"5x5_100", cv::aruco::DICT_5X5_100},
    {"5x5_250", cv::aruco::DICT_5X5_250},     {"5x5_1000", cv::aruco::DICT_5X5_1000},
    {"6x6_50", cv::aruco::DICT_6X6_50},       {"6x6_100", cv::aruco::DICT_6X6_100},
    {"6x6_250", cv::aruco::DICT_6X6_250},     {"6x6_1000", cv::aruco::DICT_6X6_1000},
    {"7x7_50", cv::aruco::DICT_7X7_50},       {"7x7_100", cv::aruco::DICT_7X7_100},
    {"7x7_250", cv::aruco::DICT_7X7_250},     {"7x7_1000", cv::aruco::DICT_7X7_1000},
    {"aruco_original", cv::aruco::DICT_ARUCO_ORIGINAL},
}};

}  // namespace

std::vector<std::string> charucoDictionaryNames() {
  std::vector<std::string> names;
  for (const auto& [name, id] : kDictionaries) names.emplace_back(name);
  return names;
}

namespace detail {

cv::Ptr<cv::aruco::Dictionary> charucoDictionary(std::string_view name) {
  for (const auto& [known, id] : kDictionaries) {
    if (known == name) return cv::aruco::getPredefinedDictionary(id);
  }
  std::string list;
  for (const auto& [known, id] : kDictionaries) list += (list.empty() ? "" : ", ") + std::string(known);
  throw InvalidInput("unknown ArUco dictionary '" + std::string(name) + "': expected one of " + list);
}

cv::Ptr<cv::aruco::CharucoBoard> charucoBoard(const CalibrationBoard& board) {
  return cv::aruco::CharucoBoard::create(board.columns, board.rows, static_cast<float>(board.squareMm),
                                         static_cast<float>(board.markerMm), charucoDictionary(board.dictionary));
}

}  // namespace detail
}  // namespace sartor::scan
