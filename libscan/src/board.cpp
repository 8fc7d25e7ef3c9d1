#include "sartor/scan/board.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "charuco_opencv.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

/// "9x6" → {9, 6}; false when it is not two positive integers joined by 'x'.
bool parseGrid(std::string_view text, int& columns, int& rows) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return false;
  const std::string_view a = text.substr(0, x), b = text.substr(x + 1);
  auto parse = [](std::string_view s, int& value) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    return error == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  return parse(a, columns) && parse(b, rows);
}

}  // namespace

CalibrationBoard parseBoard(std::string_view spec, double squareMm, double markerMm, std::string_view dictionary) {
  const auto colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  CalibrationBoard board;
  if (kind == "chessboard") {
    board.kind = BoardKind::Chessboard;
  } else if (kind == "charuco") {
    board.kind = BoardKind::Charuco;
  } else {
    throw InvalidInput("board '" + std::string(spec) + "': expected chessboard:COLSxROWS (inner corners) or charuco:COLSxROWS (squares)");
  }
  if (colon == std::string_view::npos || !parseGrid(spec.substr(colon + 1), board.columns, board.rows)) {
    throw InvalidInput("board '" + std::string(spec) + "': expected " + std::string(kind) + ":COLSxROWS, e.g. " +
                       (board.kind == BoardKind::Chessboard ? "chessboard:9x6" : "charuco:5x7"));
  }
  board.squareMm = squareMm;
  board.markerMm = markerMm;
  board.dictionary = std::string(dictionary);
  validateBoard(board);
  return board;
}

std::string boardSpec(const CalibrationBoard& board) {
  return std::string(board.kind == BoardKind::Chessboard ? "chessboard:" : "charuco:") + std::to_string(board.columns) + "x" +
         std::to_string(board.rows);
}

void validateBoard(const CalibrationBoard& board) {
  const std::string spec = boardSpec(board);
  const int minimum = board.kind == BoardKind::Chessboard ? 2 : 3;
  if (board.columns < minimum || board.rows < minimum || board.columns > 100 || board.rows > 100) {
    throw InvalidInput("board " + spec + ": expected " + std::to_string(minimum) + " to 100 " +
                       (board.kind == BoardKind::Chessboard ? "inner corners" : "squares") + " each way");
  }
  if (!(board.squareMm > 0.0) || !std::isfinite(board.squareMm)) {
    throw InvalidInput("board " + spec + ": the square size must be positive, is " + std::to_string(board.squareMm) + " mm");
  }
  if (board.kind == BoardKind::Charuco) {
    if (!(board.markerMm > 0.0) || board.markerMm >= board.squareMm) {
      throw InvalidInput("board " + spec + ": the marker size must be positive and smaller than the square (" +
                         std::to_string(board.squareMm) + " mm), is " + std::to_string(board.markerMm) + " mm");
    }
    const auto dictionary = detail::charucoDictionary(board.dictionary);
    const int markers = board.columns * board.rows / 2;
    if (dictionary->bytesList.rows < markers) {
      throw InvalidInput("board " + spec + " needs " + std::to_string(markers) + " markers; dictionary " + board.dictionary + " has " +
                         std::to_string(dictionary->bytesList.rows));
    }
  }
}

double parseLengthMm(std::string_view text) {
  std::string s(text);
  double scale = 1.0;
  auto ends = [&s](std::string_view suffix) { return s.size() > suffix.size() && s.ends_with(suffix); };
  if (ends("mm")) {
    s.resize(s.size() - 2);
  } else if (ends("cm")) {
    s.resize(s.size() - 2), scale = 10.0;
  } else if (ends("m")) {
    s.resize(s.size() - 1), scale = 1000.0;
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc() || end != s.data() + s.size() || !(value > 0.0) || !std::isfinite(value)) {
    throw InvalidInput("length '" + std::string(text) + "': expected a positive number with mm, cm or m, e.g. 25mm");
  }
  return value * scale;
}

std::vector<Eigen::Vector3d> boardCorners(const CalibrationBoard& board) {
  std::vector<Eigen::Vector3d> corners;
  if (board.kind == BoardKind::Chessboard) {
    corners.reserve(static_cast<size_t>(board.columns * board.rows));
    for (int j = 0; j < board.rows; ++j) {
      for (int i = 0; i < board.columns; ++i) corners.emplace_back(i * board.squareMm, j * board.squareMm, 0.0);
    }
  } else {
    const auto charuco = detail::charucoBoard(board);  // kept alive: the loop reads its member
    for (const cv::Point3f& p : charuco->chessboardCorners) corners.emplace_back(p.x, p.y, p.z);
  }
  return corners;
}

}  // namespace sartor::scan
