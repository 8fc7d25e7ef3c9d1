#pragma once

#include <filesystem>
#include <string>

#include "sartor/scan/board.hpp"

namespace sartor::scan {

/// The sheet a board is printed on.
struct BoardPage {
  std::string name;  ///< "A4 portrait", "A4 landscape", "A3 portrait" or "A3 landscape"
  double widthMm = 0.0, heightMm = 0.0;
};

/// The first of A4 portrait, A4 landscape, A3 portrait, A3 landscape that holds the board's
/// squares with 8 mm of white all round (the page margin) and 16 mm below for the captions.
/// Throws sartor::InvalidInput naming the board's size when it is larger than A3.
[[nodiscard]] BoardPage boardPage(const CalibrationBoard& board);

/// The board at 1:1 as a one-page PDF (a small hand-written PDF 1.4: filled rectangles, one
/// standard font): the board's black squares and marker cells from boardLayout, a caption with
/// the board, its square (and marker) size and the page, and a 100 mm check line with the
/// instruction to print at actual size. The board frame's X runs right, its Y down the page.
[[nodiscard]] std::string boardPdf(const CalibrationBoard& board);

/// Writes boardPdf(board) to `path`, atomically. Throws sartor::FileError naming the file.
void writeBoardPdf(const std::filesystem::path& path, const CalibrationBoard& board);

}  // namespace sartor::scan
