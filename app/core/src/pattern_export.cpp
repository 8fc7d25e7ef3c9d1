#include "sartor/core/pattern_export.hpp"

#include <array>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/dxf.hpp"
#include "sartor/geom/pattern/grading.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/plt.hpp"
#include "sartor/geom/pattern/rul.hpp"
#include "sartor/geom/pattern/svg.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;
namespace gp = geom::pattern;

constexpr std::array<std::string_view, 5> kFormatNames{"dxf-aama", "dxf-astm", "svg", "pdf", "plt"};


}  // namespace

std::string_view toString(PatternFormat format) { return kFormatNames[static_cast<size_t>(format)]; }

std::optional<PatternFormat> parsePatternFormat(std::string_view name) {
  for (size_t i = 0; i < kFormatNames.size(); ++i) {
    if (kFormatNames[i] == name) return static_cast<PatternFormat>(i);
  }
  return std::nullopt;
}

PatternExport exportPattern(const gp::GradedPattern& graded, const fs::path& file, PatternFormat format, const PatternExportOptions& options) {
  PatternExport out;
  out.files.push_back(file);
  switch (format) {
    case PatternFormat::DxfAama:
    case PatternFormat::DxfAstm: {
      const gp::DxfFlavour flavour = format == PatternFormat::DxfAama ? gp::DxfFlavour::Aama : gp::DxfFlavour::Astm;
      std::ostringstream dxf;
      gp::writeDxf(graded, dxf, flavour);
      geom::writeFileAtomically(file, dxf.str());
      if (flavour == gp::DxfFlavour::Astm || graded.sizes.size() > 1) {
        // The grade rules travel beside the DXF, as FILE.rul.
        std::ostringstream rul;
        gp::writeRul(graded, rul);
        const fs::path rulFile = fs::path(file).replace_extension(".rul");
        geom::writeFileAtomically(rulFile, rul.str());
        out.files.push_back(rulFile);
      }
      break;
    }
    case PatternFormat::Svg: {
      gp::SheetLayoutOptions layout;
      layout.nested = options.nested;
      gp::writeSvg(graded, file, layout);
      break;
    }
    case PatternFormat::Pdf: {
      gp::PrintOptions print = options.print;
      print.nested = options.nested;
      const gp::PdfReport r = gp::writePdf(graded, file, print);
      out.rows = r.rows, out.columns = r.columns, out.pages = r.rows * r.columns;
      break;
    }
    case PatternFormat::Plt: {
      std::ostringstream plt;
      gp::writePlt(graded, plt);
      geom::writeFileAtomically(file, plt.str());
      break;
    }
  }
  return out;
}

gp::GradedPattern readPatternFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file.string() + ": cannot be read");
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  try {
    if (ext == ".dxf") return gp::readDxf(in);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw InvalidInput("not JSON (a pattern is .json or .dxf)");
    if (j.is_object() && j.value("format", "") == "sartor-graded-pattern") return gp::gradedPatternFromJson(j);
    const gp::Pattern p = gp::patternFromJson(j);
    const auto size = p.metadata.find("size");
    return gp::singleSize(p, size != p.metadata.end() ? size->second : "base");
  } catch (const InvalidInput& e) {
    throw InvalidInput(file.string() + ": " + e.what());
  }
}

}  // namespace sartor::core
