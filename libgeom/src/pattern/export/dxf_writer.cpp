// Pattern pieces as AAMA / ASTM D6673 DXF, AutoCAD R12 (AC1009), for cutting-room CAD.
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/dxf.hpp"
#include "sartor/geom/pattern/seam_allowance.hpp"
#include "sartor/geom/pattern/sheet_layout.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

// ASTM D6673 layer names (numbers) and the colours CAD shows them in (AutoCAD colour index).
struct LayerInfo {
  const char* name;
  int colour;
};
constexpr LayerInfo kLayers[] = {{"0", 7},  {"1", 7},  {"2", 1},   {"3", 2},   {"4", 3},  {"6", 4},
                                 {"7", 5},  {"8", 6},  {"13", 30}, {"14", 8},  {"15", 7}, {"80", 3}};
constexpr double kSystemTextMm = 5.0;
constexpr double kLabelTextMm = 4.0;
constexpr double kRuleTextMm = 2.0;

/// Text as 7-bit ASCII: printable characters kept, control characters as spaces, the rest
/// as AutoCAD's \U+XXXX escapes ('?' beyond the Basic Multilingual Plane).
std::string asciiText(std::string_view utf8) {
  std::string out;
  for (const char32_t cp : detail::decodeUtf8(utf8)) {
    if (cp >= 0x20 && cp < 0x7F) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x20 || cp == 0x7F) {
      out.push_back(' ');
    } else if (cp <= 0xFFFF) {
      char escape[12];
      std::snprintf(escape, sizeof escape, "\\U+%04X", static_cast<unsigned>(cp));
      out += escape;
    } else {
      out.push_back('?');
    }
  }
  return out;
}

/// A block name: letters, digits, '-' and '_' only.
std::string blockName(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    out.push_back(keep ? c : '_');
  }
  return out.empty() ? std::string("PIECE") : out;
}

class DxfWriter {
 public:
  explicit DxfWriter(std::ostream& out) : out_(out) {}

  void group(int code, std::string_view value) {
    char text[8];
    std::snprintf(text, sizeof text, "%3d", code);
    out_ << text << "\r\n" << value << "\r\n";
  }
  void integer(int code, int value) { group(code, std::to_string(value)); }
  void number(int code, double value) {
    if (std::abs(value) < 5e-7) value = 0.0;
    char text[48];
    std::snprintf(text, sizeof text, "%.6f", value);
    std::string s = text;
    while (s.size() > 2 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
    group(code, s);
  }
  void coordinates(int code, const V& p) {
    number(code, p.x());
    number(code + 10, p.y());
    number(code + 20, 0.0);
  }

  void pointEntity(const char* layer, const V& p) {
    group(0, "POINT");
    group(8, layer);
    coordinates(10, p);
  }
  void line(const char* layer, const V& a, const V& b) {
    group(0, "LINE");
    group(8, layer);
    coordinates(10, a);
    coordinates(11, b);
  }
  void polyline(const char* layer, const std::vector<V>& points, bool closed) {
    group(0, "POLYLINE");
    group(8, layer);
    integer(66, 1);
    coordinates(10, V::Zero());
    integer(70, closed ? 1 : 0);
    for (const V& p : points) {
      group(0, "VERTEX");
      group(8, layer);
      coordinates(10, p);
    }
    group(0, "SEQEND");
    group(8, layer);
  }
  void text(const char* layer, const V& at, double height, std::string_view value, double rotationDeg = 0.0) {
    group(0, "TEXT");
    group(8, layer);
    coordinates(10, at);
    number(40, height);
    group(1, asciiText(value));
    if (rotationDeg != 0.0) number(50, rotationDeg);
  }
  void circle(const char* layer, const V& centre, double radius) {
    group(0, "CIRCLE");
    group(8, layer);
    coordinates(10, centre);
    number(40, radius);
  }

  void tables() {
    group(0, "SECTION");
    group(2, "TABLES");
    group(0, "TABLE");
    group(2, "LTYPE");
    integer(70, 1);
    group(0, "LTYPE");
    group(2, "CONTINUOUS");
    integer(70, 0);
    group(3, "Solid line");
    integer(72, 65);
    integer(73, 0);
    number(40, 0.0);
    group(0, "ENDTAB");
    group(0, "TABLE");
    group(2, "LAYER");
    integer(70, static_cast<int>(std::size(kLayers)));
    for (const LayerInfo& layer : kLayers) {
      group(0, "LAYER");
      group(2, layer.name);
      integer(70, 0);
      integer(62, layer.colour);
      group(6, "CONTINUOUS");
    }
    group(0, "ENDTAB");
    group(0, "TABLE");
    group(2, "STYLE");
    integer(70, 1);
    group(0, "STYLE");
    group(2, "STANDARD");
    integer(70, 0);
    number(40, 0.0);
    number(41, 1.0);
    number(50, 0.0);
    integer(71, 0);
    number(42, 2.5);
    group(3, "txt");
    group(4, "");
    group(0, "ENDTAB");
    group(0, "ENDSEC");
  }

 private:
  std::ostream& out_;
};

class PatternDxf {
 public:
  PatternDxf(const GradedPattern& graded, DxfFlavour flavour, std::ostream& out)
      : graded_(graded), flavour_(flavour), w_(out) {
    int next = 1;
    for (const Piece& piece : graded.base().pieces) {
      firstRule_[piece.id()] = next;
      next += piece.nEdges();
    }
  }

  void write() {
    w_.group(0, "SECTION");
    w_.group(2, "HEADER");
    w_.group(9, "$ACADVER");
    w_.group(1, "AC1009");
    w_.group(0, "ENDSEC");
    w_.tables();

    SheetLayoutOptions options;
    options.widthMm = 2000.0;
    options.baseSizeOnly = true;
    const SheetLayout layout = layOutSheet(graded_, options);
    const Pattern& base = graded_.base();
    std::map<std::string, V> insertAt;
    for (const SheetItem& item : layout.items) insertAt[base.pieces[static_cast<size_t>(item.piece)].id()] = item.offset;

    struct Insert {
      std::string block;
      V at;
    };
    std::vector<Insert> inserts;
    std::set<std::string> used;
    w_.group(0, "SECTION");
    w_.group(2, "BLOCKS");
    const int baseIndex = graded_.baseIndex();
    for (const Piece& b : base.pieces) {
      for (size_t s = 0; s < graded_.sizes.size(); ++s) {
        const bool isBase = static_cast<int>(s) == baseIndex;
        if (!isBase && flavour_ == DxfFlavour::Aama) continue;
        const Piece& piece = *graded_.patterns[s].findPiece(b.id());
        std::string name = blockName(flavour_ == DxfFlavour::Astm ? b.id() + "_" + graded_.sizes[s] : b.id());
        for (int k = 2; used.count(name) != 0; ++k) name = blockName(b.id()) + "_" + std::to_string(k);
        used.insert(name);
        block(name, piece, graded_.sizes[s]);
        inserts.push_back({name, insertAt[b.id()]});
      }
    }
    w_.group(0, "ENDSEC");

    w_.group(0, "SECTION");
    w_.group(2, "ENTITIES");
    V at(0.0, -2.0 * kSystemTextMm);
    const double step = -1.6 * kSystemTextMm;
    w_.text("1", at, kSystemTextMm, "Style Name: " + base.name);
    w_.text("1", at += V(0, step), kSystemTextMm, "Sample Size: " + graded_.baseSize);
    w_.text("1", at += V(0, step), kSystemTextMm, "Grade Rule Table: " + base.name);
    w_.text("1", at += V(0, step), kSystemTextMm, "Units: METRIC");
    for (const Insert& insert : inserts) {
      w_.group(0, "INSERT");
      w_.group(8, "0");
      w_.group(2, insert.block);
      w_.coordinates(10, insert.at);
    }
    w_.group(0, "ENDSEC");
    w_.group(0, "EOF");
  }

 private:
  void block(const std::string& name, const Piece& piece, const std::string& size) {
    w_.group(0, "BLOCK");
    w_.group(8, "0");
    w_.group(2, name);
    w_.integer(70, 0);
    w_.coordinates(10, V::Zero());
    w_.group(3, name);

    const std::vector<detail::OutlineVertex> seam = detail::seamLineVertices(piece);
    Eigen::AlignedBox2d box;
    for (const detail::OutlineVertex& v : seam) box.extend(v.point);

    // Piece system text, stacked at the middle of the piece.
    std::vector<std::string> lines{"Piece Name: " + piece.id()};
    if (!piece.name.empty()) lines.push_back("Category: " + piece.name);
    lines.push_back("Size: " + size);
    lines.push_back("Quantity: " + std::to_string(piece.quantity));
    if (piece.mirrored) lines.push_back("Mirrored: Yes");
    V at = box.center() + V(-0.25 * box.sizes().x(), 0.8 * kSystemTextMm * static_cast<double>(lines.size()));
    for (const std::string& line : lines) {
      w_.text("1", at, kSystemTextMm, line);
      at.y() -= 1.6 * kSystemTextMm;
    }

    // The cutting line, its turn and curve points.
    const std::vector<V> cut = cuttingLine(piece);
    w_.polyline("1", cut, true);
    const std::vector<bool> turns = detail::turnPoints(cut);
    for (size_t i = 0; i < cut.size(); ++i) w_.pointEntity(turns[i] ? "2" : "3", cut[i]);

    // The seam line, its corners (each with its grade rule) and curve points.
    std::vector<V> seamPoints;
    for (const detail::OutlineVertex& v : seam) seamPoints.push_back(v.point);
    w_.polyline("14", seamPoints, true);
    const int firstRule = firstRule_.at(piece.id());
    for (const detail::OutlineVertex& v : seam) {
      w_.pointEntity(v.corner ? "2" : "3", v.point);
      if (v.corner) w_.text("1", v.point, kRuleTextMm, "# " + std::to_string(firstRule + v.edge));
    }

    for (const Notch& notch : piece.notches) {
      const char* layer = flavour_ == DxfFlavour::Astm && notch.kind == NotchKind::T ? "80" : "4";
      for (const detail::NotchCut& cut : detail::notchSlits(piece, notch)) w_.line(layer, cut.outer, cut.inner);
    }
    for (const Edge& edge : piece.edges()) {
      if (edge.onFold) w_.line("6", edge.start(), edge.end());
    }
    if (piece.grainline) w_.line("7", piece.grainline->start, piece.grainline->end);
    for (const InternalLine& line : piece.internalLines) w_.polyline("8", detail::linePoints(line.segments), false);
    for (const Dart& dart : piece.darts) w_.polyline("8", {dart.firstLeg, dart.apex, dart.secondLeg}, false);
    for (const DrillHole& hole : piece.drillHoles) {
      w_.pointEntity("13", hole.position);
      w_.circle("13", hole.position, hole.diameterMm / 2.0);
    }
    for (const Label& label : piece.labels) w_.text("15", label.position, kLabelTextMm, label.text, label.rotationDeg);

    w_.group(0, "ENDBLK");
    w_.group(8, "0");
  }

  const GradedPattern& graded_;
  DxfFlavour flavour_;
  DxfWriter w_;
  std::map<std::string, int> firstRule_;
};

}  // namespace

void writeDxf(const GradedPattern& graded, std::ostream& out, DxfFlavour flavour) {
  checkGraded(graded);
  PatternDxf(graded, flavour, out).write();
  out.flush();
  if (!out) throw FileError("DXF: writing the pattern '" + graded.base().name + "' failed");
}

}  // namespace sartor::geom::pattern
