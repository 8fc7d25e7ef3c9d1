#include "sartor/scan/board_pdf.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board_layout.hpp"

namespace sartor::scan {
namespace {

constexpr double kPageMarginMm = 8.0;  ///< white all round: the board's quiet zone too
constexpr double kCaptionMm = 16.0;    ///< below the board: two lines of text and the check line
constexpr double kPointsPerMm = 72.0 / 25.4;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

/// A PDF string literal: backslashes and parentheses escaped.
std::string literal(const std::string& text) {
  std::string out = "(";
  for (char c : text) {
    if (c == '(' || c == ')' || c == '\\') out += '\\';
    out += c;
  }
  return out + ")";
}

std::string caption(const CalibrationBoard& board) {
  if (board.kind == BoardKind::Chessboard) {
    return "Sartor calibration board " + boardSpec(board) + " (" + std::to_string(board.columns) + " x " + std::to_string(board.rows) +
           " inner corners), square " + number(board.squareMm) + " mm";
  }
  return "Sartor calibration board " + boardSpec(board) + " (ChArUco, " + std::to_string(board.columns) + " x " + std::to_string(board.rows) +
         " squares), square " + number(board.squareMm) + " mm, marker " + number(board.markerMm) + " mm, dictionary " + board.dictionary;
}

}  // namespace

BoardPage boardPage(const CalibrationBoard& board) {
  const BoardLayout layout = boardLayout(board);
  const double w = layout.pattern.x1 - layout.pattern.x0, h = layout.pattern.y1 - layout.pattern.y0;
  const std::array<BoardPage, 4> pages{{{"A4 portrait", 210, 297}, {"A4 landscape", 297, 210}, {"A3 portrait", 297, 420}, {"A3 landscape", 420, 297}}};
  for (const BoardPage& page : pages) {
    if (w + 2 * kPageMarginMm <= page.widthMm && h + 2 * kPageMarginMm + kCaptionMm <= page.heightMm) return page;
  }
  throw InvalidInput("board " + boardSpec(board) + " with square " + number(board.squareMm) + " mm is " + number(w) + " x " + number(h) +
                     " mm: it does not fit on A3 (420 x 297 mm) with margins and captions");
}

std::string boardPdf(const CalibrationBoard& board) {
  const BoardLayout layout = boardLayout(board);
  const BoardPage page = boardPage(board);
  const double w = layout.pattern.x1 - layout.pattern.x0, h = layout.pattern.y1 - layout.pattern.y0;
  // The pattern centred on the page above the captions.
  const double left = 0.5 * (page.widthMm - w) - layout.pattern.x0;
  const double top = page.heightMm - kPageMarginMm - 0.5 * (page.heightMm - 2 * kPageMarginMm - kCaptionMm - h) + layout.pattern.y0;
  auto pageY = [top](double y) { return top - y; };

  std::ostringstream content;
  content << number(kPointsPerMm) << " 0 0 " << number(kPointsPerMm) << " 0 0 cm\n0 g\n";  // millimetres from here on
  for (const BoardRectangle& r : layout.black) {
    content << number(left + r.x0) << ' ' << number(pageY(r.y1)) << ' ' << number(r.x1 - r.x0) << ' ' << number(r.y1 - r.y0) << " re\n";
  }
  content << "f\n";
  const double textX = left + layout.pattern.x0, lineY = pageY(layout.pattern.y1) - 4.5;
  content << "BT /F1 3 Tf " << number(textX) << ' ' << number(lineY) << " Td " << literal(caption(board)) << " Tj ET\n";
  content << "BT /F1 3 Tf " << number(textX) << ' ' << number(lineY - 4.5) << " Td "
          << literal("Print at actual size (100 %, no fit to page) on " + page.name + ". The line below must measure 100 mm.") << " Tj ET\n";
  const double checkY = lineY - 9.5;
  content << "0.3 w " << number(textX) << ' ' << number(checkY) << " m " << number(textX + 100.0) << ' ' << number(checkY) << " l S\n";
  for (double x : {textX, textX + 100.0}) content << number(x) << ' ' << number(checkY - 1.5) << " m " << number(x) << ' ' << number(checkY + 1.5) << " l S\n";
  content << "BT /F1 3 Tf " << number(textX + 103.0) << ' ' << number(checkY - 1.0) << " Td (100 mm) Tj ET\n";
  const std::string stream = content.str();

  const std::vector<std::string> objects{
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + number(page.widthMm * kPointsPerMm) + " " + number(page.heightMm * kPointsPerMm) +
          "] /Contents 4 0 R /Resources << /Font << /F1 5 0 R >> >> >>",
      "<< /Length " + std::to_string(stream.size()) + " >>\nstream\n" + stream + "endstream",
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>",
  };
  std::string pdf = "%PDF-1.4\n";
  std::vector<size_t> offsets;
  for (size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (size_t offset : offsets) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", offset);
    pdf += entry;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

void writeBoardPdf(const std::filesystem::path& path, const CalibrationBoard& board) {
  const std::string pdf = boardPdf(board);
  geom::writeFileAtomically(path, [&pdf](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << pdf;
    if (!out.flush()) throw FileError(temporary.string() + ": cannot write");
  });
}

}  // namespace sartor::scan
