// Printing at 1:1: the tiled PDF rendered back by poppler's pdftoppm at 300 dpi shows a test
// square of 100 mm, registration marks that meet on neighbouring sheets, the pages of the
// paper asked for; large-format pages as large as the layout; an SVG sized in mm with the
// expected paths for each piece.
#include <gtest/gtest.h>

#include <regex>

#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/pdf.hpp"
#include "sartor/geom/pattern/svg.hpp"
#include "test_export_support.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;
namespace fs = std::filesystem;

constexpr double kDpi = 300.0;
constexpr double kPxPerMm = kDpi / 25.4;

/// A grey image as pdftoppm -gray writes it (binary PGM, P5).
struct Grey {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;
  [[nodiscard]] bool dark(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && pixels[static_cast<size_t>(y) * width + x] < 128;
  }
};

Grey readPgm(const fs::path& file) {
  Grey image;
  const std::string bytes = test::readText(file);
  std::istringstream in(bytes);
  std::string magic;
  int maxValue = 0;
  in >> magic >> image.width >> image.height >> maxValue;
  in.get();
  EXPECT_EQ(magic, "P5");
  image.pixels.resize(static_cast<size_t>(image.width) * image.height);
  in.read(reinterpret_cast<char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
  return image;
}

/// Renders one page at 300 dpi in grey.
Grey renderPage(const fs::path& pdf, int page) {
  const fs::path stem = pdf.parent_path() / (pdf.stem().string() + "_page" + std::to_string(page));
  const std::string command = "pdftoppm -r 300 -gray -singlefile -f " + std::to_string(page) + " -l " + std::to_string(page) + " " +
                              pdf.string() + " " + stem.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return readPgm(stem.string() + ".pgm");
}

/// The pdfinfo line "Page size: w x h pts" and the page count.
std::pair<V, int> pdfInfo(const fs::path& pdf) {
  int status = 0;
  const std::string info = test::run("pdfinfo " + pdf.string(), status);
  EXPECT_EQ(status, 0) << info;
  std::smatch m;
  V size = V::Zero();
  int pages = 0;
  if (std::regex_search(info, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)"))) size = V(std::stod(m[1]), std::stod(m[2]));
  if (std::regex_search(info, m, std::regex(R"(Pages:\s+([0-9]+))"))) pages = std::stoi(m[1]);
  return {size * 25.4 / 72.0, pages};
}

/// The extent (px) of the dark region grown from `seed`, along the row and column through it.
std::pair<int, int> darkRuns(const Grey& image, int sx, int sy) {
  int left = sx, right = sx, top = sy, bottom = sy;
  while (image.dark(left - 1, sy)) --left;
  while (image.dark(right + 1, sy)) ++right;
  while (image.dark(sx, top - 1)) --top;
  while (image.dark(sx, bottom + 1)) ++bottom;
  return {right - left + 1, bottom - top + 1};
}

bool darkNear(const Grey& image, double xMm, double yMm, int radiusPx) {
  const int cx = static_cast<int>(std::lround(xMm * kPxPerMm));
  const int cy = static_cast<int>(std::lround(yMm * kPxPerMm));
  for (int y = cy - radiusPx; y <= cy + radiusPx; ++y) {
    for (int x = cx - radiusPx; x <= cx + radiusPx; ++x) {
      if (image.dark(x, y)) return true;
    }
  }
  return false;
}

TEST(ExportPdf, TiledA4PrintsATenCentimetreTestSquareAtOneToOne) {
  if (!test::haveCommand("pdftoppm") || !test::haveCommand("pdfinfo")) {
    GTEST_SKIP() << "poppler-utils (pdftoppm, pdfinfo) is not installed: the PDF is not rendered back";
  }
  const GradedPattern graded = test::gradedBodice();
  const fs::path pdf = test::exportDir() / "bodice_a4.pdf";
  PrintOptions options;
  options.paper = Paper::A4;
  const PdfReport report = writePdf(graded, pdf, options);
  const auto [page, pages] = pdfInfo(pdf);
  std::printf("tiled A4: %d rows x %d columns = %d pages (pdfinfo: %d) of %.2f x %.2f mm; layout %.0f x %.0f mm\n", report.rows,
              report.columns, report.rows * report.columns, pages, page.x(), page.y(), report.layout.widthMm, report.layout.heightMm);
  EXPECT_EQ(pages, report.rows * report.columns);
  EXPECT_GT(pages, 1);
  EXPECT_NEAR(page.x(), 210.0, 0.05);
  EXPECT_NEAR(page.y(), 297.0, 0.05);

  // The test square, measured in the pixels of page 1.
  const Grey first = renderPage(pdf, 1);
  ASSERT_TRUE(report.layout.testSquare.has_value());
  const Eigen::AlignedBox2d& square = *report.layout.testSquare;
  const double m = options.marginMm;
  const V centre(m + square.center().x(), m + (report.layout.heightMm - square.center().y()));
  const auto [wide, high] = darkRuns(first, static_cast<int>(centre.x() * kPxPerMm), static_cast<int>(centre.y() * kPxPerMm));
  const double wideMm = wide / kPxPerMm;
  const double highMm = high / kPxPerMm;
  std::printf("test square at 300 dpi: %d x %d px = %.3f x %.3f mm (error %+.3f, %+.3f mm)\n", wide, high, wideMm, highMm,
              wideMm - 100.0, highMm - 100.0);
  EXPECT_NEAR(wideMm, 100.0, 0.5);
  EXPECT_NEAR(highMm, 100.0, 0.5);

  // A registration mark in the overlap of sheets 1 and 2 prints on both, `step` apart.
  const double step = 210.0 - 2.0 * m - options.overlapMm;
  const double markX = step + options.overlapMm / 2.0;  // sheet coordinates
  const double markDown = 0.25 * (297.0 - 2.0 * m);
  const Grey second = renderPage(pdf, 2);
  const bool onFirst = darkNear(first, m + markX, m + markDown, 2);
  const bool onSecond = darkNear(second, m + markX - step, m + markDown, 2);
  std::printf("registration mark at sheet x %.1f mm: on page 1 at %.1f mm, on page 2 at %.1f mm: %s, %s\n", markX, m + markX,
              m + markX - step, onFirst ? "printed" : "missing", onSecond ? "printed" : "missing");
  EXPECT_TRUE(onFirst);
  EXPECT_TRUE(onSecond);
  // Outside the marks and pieces, the margin of page 2 is blank but for its label.
  EXPECT_FALSE(darkNear(second, 3.0, 150.0, 5));
}

TEST(ExportPdf, LetterTilesOnLetterPages) {
  if (!test::haveCommand("pdfinfo")) GTEST_SKIP() << "poppler-utils (pdfinfo) is not installed";
  const fs::path pdf = test::exportDir() / "bodice_letter.pdf";
  PrintOptions options;
  options.paper = Paper::Letter;
  options.overlapMm = 15.0;
  const PdfReport report = writePdf(test::gradedBodice(), pdf, options);
  const auto [page, pages] = pdfInfo(pdf);
  std::printf("tiled Letter: %d pages of %.2f x %.2f mm\n", pages, page.x(), page.y());
  EXPECT_EQ(pages, report.rows * report.columns);
  EXPECT_NEAR(page.x(), 215.9, 0.05);
  EXPECT_NEAR(page.y(), 279.4, 0.05);
}

TEST(ExportPdf, LargeFormatIsOnePageAsLargeAsTheLayout) {
  if (!test::haveCommand("pdfinfo") || !test::haveCommand("pdftoppm")) GTEST_SKIP() << "poppler-utils is not installed";
  const GradedPattern graded = test::gradedBodice();
  {
    const fs::path pdf = test::exportDir() / "bodice_roll.pdf";
    PrintOptions options;
    options.paper = Paper::Roll;
    const PdfReport report = writePdf(graded, pdf, options);
    const auto [page, pages] = pdfInfo(pdf);
    std::printf("roll: %d page of %.1f x %.1f mm (layout %.1f x %.1f mm)\n", pages, page.x(), page.y(), report.layout.widthMm,
                report.layout.heightMm);
    EXPECT_EQ(pages, 1);
    EXPECT_NEAR(page.x(), 914.0, 0.05);
    EXPECT_NEAR(page.y(), report.layout.heightMm + 2.0 * options.marginMm, 0.05);
  }
  {
    const fs::path pdf = test::exportDir() / "bodice_a0.pdf";
    PrintOptions options;
    options.paper = Paper::A0;
    options.tiled = false;
    const PdfReport report = writePdf(singleSize(graded.base(), "38"), pdf, options);
    const auto [page, pages] = pdfInfo(pdf);
    std::printf("A0: %d page of %.1f x %.1f mm\n", pages, page.x(), page.y());
    EXPECT_EQ(pages, 1);
    EXPECT_NEAR(page.x(), 841.0, 0.05);
    EXPECT_NEAR(page.y(), 1189.0, 0.05);
    // The test square at 1:1 on the big sheet too (rendered at 50 dpi: the page is large).
    const std::string command = "pdftoppm -r 50 -gray -singlefile " + pdf.string() + " " + (test::exportDir() / "bodice_a0").string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    const Grey image = readPgm(test::exportDir() / "bodice_a0.pgm");
    const Eigen::AlignedBox2d& square = *report.layout.testSquare;
    const double px = 50.0 / 25.4;
    const V c(options.marginMm + square.center().x(), options.marginMm + report.layout.heightMm - square.center().y());
    const auto [wide, high] = darkRuns(image, static_cast<int>(c.x() * px), static_cast<int>(c.y() * px));
    std::printf("A0 test square at 50 dpi: %.2f x %.2f mm\n", wide / px, high / px);
    EXPECT_NEAR(wide / px, 100.0, 1.0);
    EXPECT_NEAR(high / px, 100.0, 1.0);
  }
  {
    // A layout 3 m wide does not fit an A0 sheet: refused, not shrunk.
    PrintOptions options;
    options.paper = Paper::A0;
    options.tiled = false;
    options.layoutWidthMm = 3000.0;
    EXPECT_THROW((void)writePdf(graded, test::exportDir() / "too_large.pdf", options), InvalidInput);
    EXPECT_FALSE(fs::exists(test::exportDir() / "too_large.pdf"));
  }
}

/// The numbers of an SVG path's d attribute as points.
std::vector<V> pathPoints(const std::string& d) {
  std::vector<V> points;
  std::string numbers = d;
  for (char& c : numbers) {
    if (std::isalpha(static_cast<unsigned char>(c)) || c == ',') c = ' ';
  }
  std::istringstream in(numbers);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  for (size_t i = 0; i + 1 < values.size(); i += 2) points.push_back(V(values[i], values[i + 1]));
  return points;
}

TEST(ExportSvg, SizedInMillimetresWithThePathsOfEachPiece) {
  const GradedPattern graded = test::gradedBodice();
  const fs::path svg = test::exportDir() / "bodice.svg";
  SheetLayoutOptions options;
  options.widthMm = 1200.0;
  writeSvg(graded, svg, options);
  const SheetLayout layout = layOutSheet(graded, options);
  const std::string text = test::readText(svg);

  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"svg(<svg[^>]*width="([0-9.]+)mm"[^>]*height="([0-9.]+)mm"[^>]*viewBox="([^"]*)")svg")))
      << text.substr(0, 400);
  const double width = std::stod(m[1]);
  const double height = std::stod(m[2]);
  std::istringstream box(m[3].str());
  double x0 = 0, y0 = 0, vw = 0, vh = 0;
  box >> x0 >> y0 >> vw >> vh;
  std::printf("SVG: %.3f mm x %.3f mm, viewBox %s (layout %.3f x %.3f mm)\n", width, height, m[3].str().c_str(), layout.widthMm,
              layout.heightMm);
  EXPECT_NEAR(width, layout.widthMm, 0.01);
  EXPECT_NEAR(height, layout.heightMm, 0.01);
  EXPECT_NEAR(vw, width, 0.01);  // one user unit is one mm
  EXPECT_NEAR(vh, height, 0.01);

  // Paths outside <defs> (which hold the glyphs), each given to the piece whose box holds it.
  std::string body = text;
  for (size_t open = body.find("<defs>"); open != std::string::npos; open = body.find("<defs>")) {
    const size_t close = body.find("</defs>", open);
    ASSERT_NE(close, std::string::npos);
    body.erase(open, close + 7 - open);
  }
  std::vector<size_t> found(layout.items.size(), 0);
  size_t stray = 0;
  for (size_t at = body.find("<path"); at != std::string::npos; at = body.find("<path", at + 5)) {
    const size_t tagEnd = body.find('>', at);
    const size_t d = body.find(" d=\"", at);
    ASSERT_LT(d, tagEnd);
    const size_t dEnd = body.find('"', d + 4);
    // Cairo writes a path in its user space with that space's matrix where it is not the
    // identity; SVG space is y down, the sheet's y up.
    double a = 1, bb = 0, c = 0, dd = 1, e = 0, f = 0;
    const size_t matrix = body.find("transform=\"matrix(", at);
    if (matrix < tagEnd) {
      std::string numbers = body.substr(matrix + 18, body.find(')', matrix) - matrix - 18);
      for (char& ch : numbers) {
        if (ch == ',') ch = ' ';
      }
      std::istringstream(numbers) >> a >> bb >> c >> dd >> e >> f;
    }
    Eigen::AlignedBox2d b;
    for (const V& p : pathPoints(body.substr(d + 4, dEnd - d - 4))) {
      const V svg(a * p.x() + c * p.y() + e, bb * p.x() + dd * p.y() + f);
      b.extend(V(svg.x(), height - svg.y()));
    }
    bool placed = false;
    for (size_t i = 0; i < layout.items.size() && !placed; ++i) {
      if (layout.items[i].box.contains(b)) {
        ++found[i];
        placed = true;
      }
    }
    if (!placed) ++stray;
  }
  for (size_t i = 0; i < layout.items.size(); ++i) {
    const Piece& p = graded.patterns[static_cast<size_t>(layout.items[i].size)].pieces[static_cast<size_t>(layout.items[i].piece)];
    size_t folds = 0;
    for (const Edge& e : p.edges()) folds += e.onFold ? 1 : 0;
    const size_t expected = 2 + folds + (p.grainline ? 1 : 0) + (p.notches.empty() ? 0 : 1) + p.internalLines.size() + p.darts.size() +
                            p.drillHoles.size();
    std::printf("SVG: %s size %s: %zu paths (expected %zu)\n", p.id().c_str(), graded.sizes[static_cast<size_t>(layout.items[i].size)].c_str(),
                found[i], expected);
    EXPECT_EQ(found[i], expected) << p.id();
  }
  EXPECT_EQ(stray, 0u);
}

TEST(ExportPdf, BadOptionsAreRefused) {
  PrintOptions options;
  options.overlapMm = -1.0;
  EXPECT_THROW((void)writePdf(test::gradedBodice(), test::exportDir() / "bad.pdf", options), InvalidInput);
  options.overlapMm = 200.0;
  EXPECT_THROW((void)writePdf(test::gradedBodice(), test::exportDir() / "bad.pdf", options), InvalidInput);
}

}  // namespace
}  // namespace sartor::geom::pattern
