// Calibration boards: their specs, their printed layout (against OpenCV's own drawing), and
// the PDF that prints them at 1:1.
#include <gtest/gtest.h>

#include <opencv2/aruco/charuco.hpp>
#include <regex>

#include "sartor/geom/error.hpp"
#include "sartor/scan/board.hpp"
#include "sartor/scan/board_layout.hpp"
#include "sartor/scan/board_pdf.hpp"

using namespace sartor::scan;

TEST(Board, ParsesSpecsAndLengths) {
  const CalibrationBoard c = parseBoard("chessboard:9x6", 25.0);
  EXPECT_EQ(c.kind, BoardKind::Chessboard);
  EXPECT_EQ(c.columns, 9);
  EXPECT_EQ(c.rows, 6);
  EXPECT_EQ(boardSpec(c), "chessboard:9x6");
  const CalibrationBoard a = parseBoard("charuco:5x7", 40.0, 20.0, "6x6_250");
  EXPECT_EQ(a.kind, BoardKind::Charuco);
  EXPECT_EQ(boardCorners(a).size(), 24u);  // (5-1) × (7-1) inner corners
  EXPECT_EQ(boardCorners(c).size(), 54u);
  EXPECT_DOUBLE_EQ(parseLengthMm("25mm"), 25.0);
  EXPECT_DOUBLE_EQ(parseLengthMm("2.5cm"), 25.0);
  EXPECT_DOUBLE_EQ(parseLengthMm("0.025m"), 25.0);
  EXPECT_DOUBLE_EQ(parseLengthMm("25"), 25.0);
}

TEST(Board, RefusesBadSpecsNamingThem) {
  for (const char* bad : {"chess:9x6", "chessboard", "chessboard:9", "chessboard:9x", "chessboard:x6", "chessboard:9x6x2", "chessboard:1x6",
                          "chessboard:-9x6", "charuco:2x7"}) {
    try {
      (void)parseBoard(bad, 25.0, 12.0);
      ADD_FAILURE() << bad << " accepted";
    } catch (const sartor::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("board"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)parseBoard("charuco:5x7", 40.0, 0.0), sartor::InvalidInput);   // no marker size
  EXPECT_THROW((void)parseBoard("charuco:5x7", 40.0, 45.0), sartor::InvalidInput);  // marker larger than its square
  EXPECT_THROW((void)parseBoard("charuco:5x7", 40.0, 20.0, "6x6_251"), sartor::InvalidInput);
  EXPECT_THROW((void)parseBoard("charuco:20x20", 40.0, 20.0, "4x4_50"), sartor::InvalidInput);  // 200 markers, 50 in the dictionary
  EXPECT_THROW((void)parseBoard("chessboard:9x6", 0.0), sartor::InvalidInput);
  for (const char* bad : {"", "mm", "25in", "-3mm", "abc", "25 mm"}) EXPECT_THROW((void)parseLengthMm(bad), sartor::InvalidInput) << bad;
}

TEST(Board, ChessboardLayoutHasTheSquaresAroundItsInnerCorners) {
  const BoardLayout layout = boardLayout({BoardKind::Chessboard, 9, 6, 25.0});
  EXPECT_EQ(layout.black.size(), 35u);  // 10 × 7 squares, half of them black
  EXPECT_DOUBLE_EQ(layout.pattern.x0, -25.0);
  EXPECT_DOUBLE_EQ(layout.pattern.x1, 225.0);
  EXPECT_DOUBLE_EQ(layout.pattern.y1, 150.0);
  // The square diagonally before corner 0 is black.
  EXPECT_DOUBLE_EQ(layout.black[0].x0, -25.0);
  EXPECT_DOUBLE_EQ(layout.black[0].y1, 0.0);
}

TEST(Board, ChArUcoLayoutMatchesOpenCVsOwnDrawingOfTheBoard) {
  const CalibrationBoard board{BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"};
  const BoardLayout layout = boardLayout(board);
  constexpr int kPxPerMm = 2;
  const auto charuco = cv::aruco::CharucoBoard::create(5, 7, 40.f, 20.f, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250));
  cv::Mat drawn;
  charuco->draw(cv::Size(200 * kPxPerMm, 280 * kPxPerMm), drawn, 0, 1);
  int differing = 0;
  for (int v = 0; v < drawn.rows; ++v) {
    for (int u = 0; u < drawn.cols; ++u) {
      const double x = (u + 0.5) / kPxPerMm, y = (v + 0.5) / kPxPerMm;
      bool black = false;
      for (const BoardRectangle& r : layout.black) black = black || (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1);
      if (black != (drawn.at<uint8_t>(v, u) < 128)) ++differing;
    }
  }
  // Only pixels on an edge, where OpenCV's warp of the marker image rounds, may differ.
  EXPECT_LT(differing, static_cast<int>(0.01 * drawn.total())) << differing << " of " << drawn.total();
}

TEST(Board, PdfPrintsTheBoardAtOneToOneOnAPageThatFits) {
  const CalibrationBoard small{BoardKind::Chessboard, 9, 6, 25.0};
  EXPECT_EQ(boardPage(small).name, "A4 landscape");  // 250 × 175 mm of squares
  const std::string pdf = boardPdf(small);
  ASSERT_EQ(pdf.rfind("%PDF-1.4", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [0 0 841.89 595.276]"), std::string::npos);  // A4 landscape in points
  EXPECT_NE(pdf.find("square 25 mm"), std::string::npos);
  EXPECT_NE(pdf.find("(100 mm)"), std::string::npos);
  // Millimetres at 72/25.4 points each, and one filled rectangle per black square.
  EXPECT_NE(pdf.find("2.835 0 0 2.835 0 0 cm"), std::string::npos);
  size_t rectangles = 0;
  for (size_t at = pdf.find(" re\n"); at != std::string::npos; at = pdf.find(" re\n", at + 1)) ++rectangles;
  EXPECT_EQ(rectangles, 35u);
  EXPECT_NE(pdf.find(" 25 25 re\n"), std::string::npos);
  // The cross-reference table points at each object.
  const size_t startxref = pdf.rfind("startxref\n");
  const size_t xref = std::stoul(pdf.substr(startxref + 10));
  ASSERT_EQ(pdf.compare(xref, 4, "xref"), 0);
  for (int object = 1; object <= 5; ++object) {
    const size_t offset = std::stoul(pdf.substr(xref + 5 + 4 + 20 * static_cast<size_t>(object), 10));
    EXPECT_EQ(pdf.compare(offset, std::to_string(object).size() + 6, std::to_string(object) + " 0 obj"), 0) << object;
  }
  // Larger boards move to A4 landscape, A3; too large is refused with its size.
  EXPECT_EQ(boardPage({BoardKind::Chessboard, 7, 5, 20.0}).name, "A4 portrait");
  EXPECT_EQ(boardPage({BoardKind::Chessboard, 9, 6, 30.0}).name, "A3 landscape");
  EXPECT_EQ(boardPage({BoardKind::Charuco, 5, 7, 40.0, 20.0, "6x6_250"}).name, "A3 portrait");
  try {
    (void)boardPage({BoardKind::Chessboard, 9, 6, 40.0});
    FAIL() << "a 400 × 280 mm board fits on A3 with its captions";
  } catch (const sartor::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("A3"), std::string::npos) << e.what();
  }
  const std::string charuco = boardPdf({BoardKind::Charuco, 5, 7, 30.0, 15.0, "6x6_250"});
  EXPECT_NE(charuco.find("marker 15 mm, dictionary 6x6_250"), std::string::npos);
}
