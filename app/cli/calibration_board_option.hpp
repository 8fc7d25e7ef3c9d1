#pragma once
// The board options shared by the calibrate commands: --board, --square, --marker, --dict.
#include <CLI/CLI.hpp>
#include <string>

#include "sartor/scan/board.hpp"

namespace sartor::cli {

struct BoardOptions {
  std::string board;
  std::string square;
  std::string marker;
  std::string dictionary = "6x6_250";
};

/// Adds --board, --square (described by `squareHelp`), --marker and --dict to `command`,
/// filling `options`.
void addBoardOptions(CLI::App& command, BoardOptions& options, const std::string& squareHelp = "Side of a square, e.g. 25mm (required)");

/// The board `spec` (given as `option`) with the sizes of `options`: by default 25 mm squares for
/// a chessboard, 40 mm for ChArUco with markers half as large. Bad usage (CLI::ValidationError,
/// exit 2) when they describe no board.
[[nodiscard]] scan::CalibrationBoard boardFrom(const std::string& spec, const std::string& option, const BoardOptions& options);

/// `v` with `digits` decimals.
[[nodiscard]] std::string fixed(double v, int digits);

}  // namespace sartor::cli
