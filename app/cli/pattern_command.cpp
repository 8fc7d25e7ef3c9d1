// sartor-cli pattern: blocks drafted from measurements, graded over a size run, and written
// for cutting rooms (DXF-AAMA, DXF-ASTM with its RUL table, SVG, tiled PDF, HP-GL/PLT).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "sartor/core/measurement_request.hpp"
#include "sartor/core/pattern_export.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/grading.hpp"
#include "sartor/geom/pattern/pattern_json.hpp"
#include "sartor/geom/pattern/seam.hpp"
#include "sartor/geom/seamly_measurements.hpp"
#include "sartor/scan/board.hpp"

namespace sartor::cli {
namespace {

namespace fs = std::filesystem;
namespace gp = geom::pattern;
using nlohmann::json;



// "key=value" (mm) per ease given on the command line.
std::map<std::string, double> easeOf(const std::vector<std::string>& given) {
  std::map<std::string, double> ease;
  for (const std::string& g : given) {
    const auto eq = g.find('=');
    double v = 0.0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument(g);
      size_t used = 0;
      v = std::stod(g.substr(eq + 1), &used);
      if (used != g.size() - eq - 1) throw std::invalid_argument(g);
    } catch (const std::exception&) {
      throw InvalidInput("--ease " + g + ": expected GIRTH=MM, e.g. bust_girth=80");
    }
    ease[g.substr(0, eq)] = v;
  }
  return ease;
}

std::string seamTable(const gp::Pattern& p, json& seams) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1);
  for (const gp::Seam& s : p.seams) {
    const gp::SeamReport r = gp::seamReport(p, s);
    text << "  seam " << std::left << std::setw(22) << s.name << std::right << std::setw(8) << r.firstLengthMm << std::setw(8) << r.secondLengthMm
         << "  ease " << std::showpos << r.easeMm << std::noshowpos << " mm\n";
    seams.push_back({{"name", s.name}, {"first_mm", r.firstLengthMm}, {"second_mm", r.secondLengthMm}, {"ease_mm", r.easeMm}});
  }
  return text.str();
}

void addDraft(CLI::App& pattern, const Output& output, Action& action) {
  auto* command = pattern.add_subcommand("draft", "Draft a block (bodice, sleeve, skirt, trousers) from a set of body measurements");
  struct Args {
    std::string measurements, block, output;
    std::vector<std::string> ease;
    double sleeveCapEase = 30.0, seamAllowance = 10.0, hemAllowance = 30.0;
  };
  auto args = std::make_shared<Args>();
  command->add_option("--measurements", args->measurements, "The measurements (mm): JSON as `measure --format json` prints, or a Seamly2D .vit")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--block", args->block, "bodice, sleeve (with the bodice it is drafted against), skirt or trousers")
      ->check(CLI::IsMember({"bodice", "sleeve", "skirt", "trousers"}))
      ->required();
  command->add_option("--ease", args->ease, "Ease added to a full girth, GIRTH=MM (repeatable), e.g. --ease bust_girth=80");
  command->add_option("--sleeve-cap-ease", args->sleeveCapEase, "The sleeve cap longer than the armhole by this (mm)")->capture_default_str();
  command->add_option("--seam-allowance", args->seamAllowance, "On every sewn edge (mm)")->capture_default_str();
  command->add_option("--hem-allowance", args->hemAllowance, "On hems (mm)")->capture_default_str();
  command->add_option("-o,--output", args->output, "The pattern to write (.json)")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const core::MeasurementRequest read = core::readMeasurementRequest(args->measurements);
      for (const auto& w : read.warnings) Output::warning(args->measurements + ": " + w);
      geom::MeasurementSet set;
      for (const auto& [key, value] : read.values) {
        const geom::MeasurementDefinition* d = geom::findMeasurement(key);
        set.values[key] = geom::Measurement{value, d ? d->method : geom::MeasurementMethod::Height, {}, {}};
      }
      const gp::Block block = *gp::parseBlock(args->block);
      gp::DraftingOptions options;
      options.easeMm = easeOf(args->ease);
      options.sleeveCapEaseMm = args->sleeveCapEase, options.seamAllowanceMm = args->seamAllowance, options.hemAllowanceMm = args->hemAllowance;
      const gp::Pattern p = gp::draftBlock(block, set, options);
      const std::vector<std::string> warnings = gp::checkPattern(p);
      for (const auto& w : warnings) Output::warning(w);
      geom::writeFileAtomically(args->output, gp::patternJson(p).dump(1) + "\n");
      std::cerr << "wrote " << args->output << '\n';
      std::ostringstream text;
      text << std::fixed << std::setprecision(1) << args->block << " drafted (" << p.metadata.at("drafting_system") << "): " << p.pieces.size() << " pieces\n";
      json pieces = json::array(), seams = json::array();
      for (const gp::Piece& piece : p.pieces) {
        text << "  piece " << std::left << std::setw(10) << piece.id() << std::right << " " << piece.nEdges() << " edges, seam line " << piece.perimeter()
             << " mm, area " << piece.area() / 100.0 << " cm², cut " << piece.quantity << (piece.isCutOnFold() ? " on the fold" : "") << '\n';
        pieces.push_back({{"id", piece.id()}, {"edges", piece.nEdges()}, {"perimeter_mm", piece.perimeter()}, {"area_mm2", piece.area()}, {"quantity", piece.quantity}});
      }
      text << seamTable(p, seams);
      output.result(text.str(), {{"block", args->block}, {"output", args->output}, {"pieces", pieces}, {"seams", seams}, {"warnings", warnings}});
      return 0;
    };
  });
}

void addExport(CLI::App& pattern, const Output& output, Action& action) {
  auto* command = pattern.add_subcommand("export", "Write a pattern (one size or graded) for cutting: DXF-AAMA, DXF-ASTM (+ .rul), SVG, PDF or HP-GL/PLT");
  struct Args {
    std::string input, format, paper = "a4", overlap = "10mm", output;
    bool single = false, apart = false;
  };
  auto args = std::make_shared<Args>();
  command->add_option("pattern", args->input, "The pattern (.json, as `pattern draft` or `pattern grade` writes it)")->check(CLI::ExistingFile)->required();
  command->add_option("--format", args->format, "dxf-aama, dxf-astm, svg, pdf or plt")
      ->check(CLI::IsMember({"dxf-aama", "dxf-astm", "svg", "pdf", "plt"}))
      ->required();
  command->add_option("--paper", args->paper, "PDF: a4 or letter (tiled at 1:1), a0 or roll (one sheet at 1:1, for large-format plotters)")
      ->check(CLI::IsMember({"a4", "letter", "a0", "roll"}))
      ->capture_default_str();
  command->add_option("--overlap", args->overlap, "PDF: how far tiled sheets overlap, e.g. 10mm")->capture_default_str();
  command->add_flag("--single-sheet", args->single, "PDF on a4 or letter: one page as large as the layout, not tiled");
  command->add_flag("--sizes-apart", args->apart, "SVG, PDF: each size of a graded pattern apart, not nested (drawn over each other, piece by piece)");
  command->add_option("-o,--output", args->output, "The file to write")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const gp::GradedPattern graded = core::readPatternFile(args->input);
      json result = {{"format", args->format}, {"output", args->output}, {"sizes", graded.sizes}, {"base_size", graded.baseSize}};
      core::PatternExportOptions options;
      options.nested = !args->apart;
      auto& print = options.print;
      print.paper = args->paper == "a4" ? gp::Paper::A4 : args->paper == "letter" ? gp::Paper::Letter : args->paper == "a0" ? gp::Paper::A0 : gp::Paper::Roll;
      print.overlapMm = scan::parseLengthMm(args->overlap);
      // A4 and Letter are tiled; A0 and a roll are one sheet, for large-format plotters.
      print.tiled = !args->single && (print.paper == gp::Paper::A4 || print.paper == gp::Paper::Letter);
      const core::PatternFormat format = *core::parsePatternFormat(args->format);
      core::PatternExport written;
      try {
        written = core::exportPattern(graded, args->output, format, options);
      } catch (const InvalidInput& e) {
        // Larger than one A0 sheet: A0 sheets tiled, as A4's are.
        if (format != core::PatternFormat::Pdf || print.paper != gp::Paper::A0 || print.tiled || args->single) throw;
        Output::warning(std::string(e.what()) + ": tiled on A0 sheets instead");
        print.tiled = true;
        written = core::exportPattern(graded, args->output, format, options);
      }
      std::ostringstream text;
      text << "wrote " << args->output << " (" << args->format << ", " << graded.sizes.size() << (graded.sizes.size() == 1 ? " size" : " sizes");
      if (written.pages > 0) {
        text << ", " << written.pages << (written.pages == 1 ? " page" : " pages") << " at 1:1, " << written.rows << " × " << written.columns
             << ", with a 10 cm test square";
        result["pages"] = written.pages, result["rows"] = written.rows, result["columns"] = written.columns;
      }
      text << ")\n";
      if (written.files.size() > 1) {
        text << "wrote " << written.files[1].string() << " (grade rules)\n";
        result["rul"] = written.files[1].string();
      }
      output.result(text.str(), result);
      return 0;
    };
  });
}

void addGrade(CLI::App& pattern, const Output& output, Action& action) {
  auto* command = pattern.add_subcommand("grade", "Draft a drafted pattern's block again in every size of a multisize table, as one graded pattern");
  struct Args {
    std::string input, sizes, output, base;
    std::string range;
  };
  auto args = std::make_shared<Args>();
  command->add_option("pattern", args->input, "A drafted pattern (.json, as `pattern draft` writes it)")->check(CLI::ExistingFile)->required();
  command->add_option("--sizes", args->sizes, "The multisize table: a Seamly2D .vst, or the project's own size table (.json, every size it lists)")
      ->check(CLI::ExistingFile)
      ->required();
  command->add_option("--range", args->range, "The sizes FROM:TO[:STEP] in the table's size labels (default: 8 sizes from 6 below its base, by 2)");
  command->add_option("--base", args->base, "The sample size the grade rules are relative to (default: the table's base size)");
  command->add_option("-o,--output", args->output, "The graded pattern to write (.json)")->required();
  command->callback([&output, &action, args] {
    action = [&output, args] {
      const gp::GradedPattern one = core::readPatternFile(args->input);
      const gp::Pattern& drafted = one.base();
      const gp::Block block = gp::draftedBlockOf(drafted);
      const gp::DraftingOptions options = gp::draftingOptionsOf(drafted);
      std::string baseSize = args->base;
      std::vector<gp::SizeMeasurements> run;
      if (fs::path(args->sizes).extension() == ".json") {
        // The project's own size table: every size it lists.
        std::string tableBase;
        run = gp::sizeRunFromJson(args->sizes, &tableBase);
        if (baseSize.empty()) baseSize = tableBase;
      } else {
      const geom::MeasurementFile table = geom::readVst(args->sizes);
      const double base = table.size.value_or(0.0);
      double from = base - 6.0, to = base + 8.0, step = 2.0;
      if (!args->range.empty()) {
        std::vector<double> parts;
        std::stringstream in(args->range);
        for (std::string part; std::getline(in, part, ':');) {
          try {
            parts.push_back(std::stod(part));
          } catch (const std::exception&) {
            throw InvalidInput("--range " + args->range + ": expected FROM:TO[:STEP], e.g. 36:50:2");
          }
        }
        if (parts.size() < 2 || parts.size() > 3) throw InvalidInput("--range " + args->range + ": expected FROM:TO[:STEP], e.g. 36:50:2");
        from = parts[0], to = parts[1], step = parts.size() == 3 ? parts[2] : 2.0;
      }
      run = gp::sizeRunFromVst(args->sizes, from, to, step);
      if (baseSize.empty()) {
        std::ostringstream s;
        s << base;
        baseSize = s.str();
        if (std::none_of(run.begin(), run.end(), [&](const gp::SizeMeasurements& m) { return m.size == baseSize; })) baseSize = run.front().size;
      }
      }
      const gp::GradedPattern graded = gp::gradeBlock(block, run, baseSize, options);
      const json j = gp::gradedPatternJson(graded);
      geom::writeFileAtomically(args->output, j.dump(1) + "\n");
      std::cerr << "wrote " << args->output << '\n';
      std::ostringstream text;
      text << std::string(gp::toString(block)) << " graded over " << graded.sizes.size() << " sizes (";
      for (size_t i = 0; i < graded.sizes.size(); ++i) text << (i ? ", " : "") << graded.sizes[i];
      text << "), sample size " << graded.baseSize << ", " << j["grade_rules"].size() << " grade rules\n";
      output.result(text.str(), {{"block", std::string(gp::toString(block))},
                                 {"sizes", graded.sizes},
                                 {"base_size", graded.baseSize},
                                 {"grade_rules", j["grade_rules"].size()},
                                 {"output", args->output}});
      return 0;
    };
  });
}

}  // namespace

void addPatternCommand(CLI::App& app, const Output& output, Action& action) {
  auto* pattern = app.add_subcommand("pattern", "2D pattern pieces: draft a block, grade it, export it for cutting");
  pattern->require_subcommand(1);
  addDraft(*pattern, output, action);
  addExport(*pattern, output, action);
  addGrade(*pattern, output, action);
}

}  // namespace sartor::cli
