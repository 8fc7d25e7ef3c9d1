// Pattern pieces from an AAMA / ASTM D6673 DXF: what writeDxf writes, and what other
// pattern CAD writes as one BLOCK per piece.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "piece_outline.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/pattern/dxf.hpp"
#include "sartor/geom/pattern/polygon.hpp"

namespace sartor::geom::pattern {
namespace {

using V = Eigen::Vector2d;

/// Points closer than this are the same point (mm): a turn point on a vertex, two LINEs
/// that join.
constexpr double kMatchMm = 1e-3;
constexpr double kJoinMm = 0.01;

struct Group {
  int code = 0;
  std::string value;
  double number = 0.0;  // parsed where the code wants a number
  size_t line = 0;      // the line of the value (1-based); the group code is on the line before
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool wantsNumber(int code) {
  return (code >= 10 && code <= 59) || (code >= 60 && code <= 79) || (code >= 90 && code <= 99) ||
         (code >= 140 && code <= 147) || (code >= 170 && code <= 175) || (code >= 210 && code <= 239) ||
         (code >= 270 && code <= 289) || (code >= 370 && code <= 389) || (code >= 1010 && code <= 1059) ||
         (code >= 1060 && code <= 1071);
}

std::string quoted(std::string_view s) {
  std::string text(s.substr(0, 40));
  if (s.size() > 40) text += "...";
  return "'" + detail::printableUtf8(text) + "'";
}

std::vector<Group> readGroups(std::istream& in) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  if (lines.empty()) throw InvalidInput("DXF: the file is empty");
  std::vector<Group> groups;
  groups.reserve(lines.size() / 2);
  for (size_t i = 0; i < lines.size(); i += 2) {
    const std::string_view codeText = trim(lines[i]);
    if (i + 1 >= lines.size()) {
      if (codeText.empty()) break;
      throw InvalidInput("DXF line " + std::to_string(i + 1) + ": group code " + quoted(codeText) +
                         " has no value: the file is truncated");
    }
    Group g;
    g.line = i + 2;
    const auto [end, ec] = std::from_chars(codeText.data(), codeText.data() + codeText.size(), g.code);
    if (ec != std::errc() || end != codeText.data() + codeText.size()) {
      throw InvalidInput("DXF line " + std::to_string(i + 1) + ": the group code " + quoted(codeText) +
                         " is not an integer (a DXF is pairs of lines: a group code, then its value)");
    }
    const std::string_view value = lines[i + 1];
    g.value = std::string(g.code == 1 || g.code == 3 ? value : trim(value));
    if (wantsNumber(g.code)) {
      const std::string number(trim(value));
      char* stop = nullptr;
      g.number = std::strtod(number.c_str(), &stop);
      if (number.empty() || stop != number.c_str() + number.size() || !std::isfinite(g.number)) {
        throw InvalidInput("DXF line " + std::to_string(i + 2) + ": group code " + std::to_string(g.code) +
                           " wants a number; found " + quoted(value));
      }
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

struct Entity {
  std::string type;
  std::string layer;
  size_t line = 0;
  std::vector<Group> groups;
  std::vector<Entity> vertices;  // a POLYLINE's

  [[nodiscard]] std::optional<double> number(int code) const {
    for (const Group& g : groups) {
      if (g.code == code) return g.number;
    }
    return std::nullopt;
  }
  [[nodiscard]] std::string text(int code) const {
    for (const Group& g : groups) {
      if (g.code == code) return g.value;
    }
    return {};
  }
};

struct Block {
  std::string name;
  size_t line = 0;
  std::vector<Entity> entities;
};

struct DxfContent {
  std::vector<Block> blocks;
  std::vector<Entity> entities;
};

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

class GroupParser {
 public:
  explicit GroupParser(std::vector<Group> groups) : groups_(std::move(groups)) {}

  DxfContent parse() {
    DxfContent content;
    while (true) {
      if (at_ >= groups_.size()) fail(lastLine(), "the file ends without EOF: it is truncated");
      const Group& g = groups_[at_];
      if (g.code == 999) {
        ++at_;
        continue;
      }
      if (g.code != 0) fail(g.line, "expected a SECTION (group code 0); found group code " + std::to_string(g.code));
      const std::string word = upper(g.value);
      if (word == "EOF") break;
      if (word != "SECTION") fail(g.line, "expected SECTION or EOF; found " + quoted(g.value));
      const size_t sectionLine = g.line;
      ++at_;
      if (at_ >= groups_.size() || groups_[at_].code != 2) fail(sectionLine, "a SECTION without its name (group code 2)");
      const std::string name = upper(groups_[at_].value);
      ++at_;
      if (name == "BLOCKS") {
        readBlocks(content, sectionLine);
      } else if (name == "ENTITIES") {
        readEntities(content.entities, sectionLine);
      } else {
        skipSection(name, sectionLine);
      }
    }
    return content;
  }

 private:
  [[noreturn]] static void fail(size_t line, const std::string& what) {
    throw InvalidInput("DXF line " + std::to_string(line) + ": " + what);
  }
  [[nodiscard]] size_t lastLine() const { return groups_.empty() ? 1 : groups_.back().line; }

  void endOfSection(const std::string& name, size_t sectionLine) const {
    fail(lastLine(), "the file ends inside the " + name + " section of line " + std::to_string(sectionLine) +
                         " (no ENDSEC): it is truncated");
  }

  void skipSection(const std::string& name, size_t sectionLine) {
    while (at_ < groups_.size()) {
      const Group& g = groups_[at_++];
      if (g.code != 0) continue;
      const std::string word = upper(g.value);
      if (word == "ENDSEC") return;
      if (word == "EOF" || word == "SECTION") {
        fail(g.line, "the " + name + " section of line " + std::to_string(sectionLine) + " has no ENDSEC before " + word);
      }
    }
    endOfSection(name, sectionLine);
  }

  /// The entity starting at the current group (code 0), with its groups.
  Entity readEntity() {
    Entity e;
    e.type = upper(groups_[at_].value);
    e.line = groups_[at_].line;
    ++at_;
    while (at_ < groups_.size() && groups_[at_].code != 0) {
      if (groups_[at_].code == 8) e.layer = groups_[at_].value;
      e.groups.push_back(groups_[at_]);
      ++at_;
    }
    return e;
  }

  /// Entities until ENDSEC (or, inside a block, ENDBLK); a POLYLINE gathers its VERTEXes.
  /// Returns the word that ended the list.
  std::string readList(std::vector<Entity>& out, const std::string& section, size_t sectionLine, const Block* block) {
    while (true) {
      if (at_ >= groups_.size()) {
        if (block != nullptr) {
          fail(lastLine(), "the file ends inside BLOCK '" + block->name + "' of line " + std::to_string(block->line) +
                               " (no ENDBLK): it is truncated");
        }
        endOfSection(section, sectionLine);
      }
      const Group& g = groups_[at_];
      if (g.code != 0) fail(g.line, "expected an entity (group code 0); found group code " + std::to_string(g.code));
      const std::string word = upper(g.value);
      if (word == "ENDSEC" || word == "ENDBLK" || word == "BLOCK" || word == "EOF" || word == "SECTION") return word;
      Entity e = readEntity();
      if (e.type == "POLYLINE") {
        while (at_ < groups_.size() && upper(groups_[at_].value) == "VERTEX" && groups_[at_].code == 0) {
          e.vertices.push_back(readEntity());
        }
        if (at_ < groups_.size() && groups_[at_].code == 0 && upper(groups_[at_].value) == "SEQEND") readEntity();
      }
      out.push_back(std::move(e));
    }
  }

  void readBlocks(DxfContent& content, size_t sectionLine) {
    while (true) {
      std::vector<Entity> loose;
      const std::string word = readList(loose, "BLOCKS", sectionLine, nullptr);
      if (word == "ENDSEC") {
        ++at_;
        return;
      }
      if (word != "BLOCK") {
        fail(groups_[at_].line, "the BLOCKS section of line " + std::to_string(sectionLine) + " has no ENDSEC before " + word);
      }
      Entity header = readEntity();
      Block block;
      block.name = header.text(2);
      block.line = header.line;
      const std::string end = readList(block.entities, "BLOCKS", sectionLine, &block);
      if (end != "ENDBLK") {
        fail(groups_[at_].line, "BLOCK '" + block.name + "' of line " + std::to_string(block.line) + " has no ENDBLK before " + end);
      }
      readEntity();  // ENDBLK
      content.blocks.push_back(std::move(block));
    }
  }

  void readEntities(std::vector<Entity>& out, size_t sectionLine) {
    const std::string word = readList(out, "ENTITIES", sectionLine, nullptr);
    if (word != "ENDSEC") {
      fail(groups_[at_].line, "the ENTITIES section of line " + std::to_string(sectionLine) + " has no ENDSEC before " + word);
    }
    ++at_;
  }

  std::vector<Group> groups_;
  size_t at_ = 0;
};

/// \U+XXXX escapes back to UTF-8.
std::string unescapeText(std::string_view text) {
  std::u32string out;
  const std::u32string in = detail::decodeUtf8(text);
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] == U'\\' && i + 7 <= in.size() && (in[i + 1] == U'U' || in[i + 1] == U'u') && in[i + 2] == U'+') {
      char32_t cp = 0;
      bool hex = true;
      for (size_t k = 3; hex && k < 7; ++k) {
        const char32_t c = in[i + k];
        int d = -1;
        if (c >= U'0' && c <= U'9') d = static_cast<int>(c - U'0');
        if (c >= U'a' && c <= U'f') d = static_cast<int>(c - U'a') + 10;
        if (c >= U'A' && c <= U'F') d = static_cast<int>(c - U'A') + 10;
        if (d < 0) hex = false;
        cp = cp * 16 + static_cast<char32_t>(std::max(d, 0));
      }
      if (hex) {
        out.push_back(cp);
        i += 6;
        continue;
      }
    }
    out.push_back(in[i]);
  }
  return detail::encodeUtf8(out);
}

double distanceToSide(const V& p, const V& a, const V& b, double* t = nullptr) {
  const V ab = b - a;
  const double l2 = ab.squaredNorm();
  const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  if (t != nullptr) *t = u;
  return (p - (a + u * ab)).norm();
}

double distanceToPolygon(const V& p, const std::vector<V>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) best = std::min(best, distanceToSide(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  return best;
}

struct Chain {
  std::vector<V> points;
  bool closed = false;
};

/// Interprets one block's entities as a piece.
class BlockReader {
 public:
  BlockReader(const Block& block, double scale) : block_(block), scale_(scale) {}

  std::string pieceName;
  std::string size;
  std::string category;
  int quantity = 1;
  bool mirrored = false;

  /// The piece, or none for a block with no closed boundary (a block of annotation).
  std::optional<Piece> read() {
    std::vector<Chain> boundary;
    std::vector<Chain> sew;
    std::vector<Chain> mirrorLines;
    std::vector<Chain> internal;
    std::vector<std::pair<Chain, NotchKind>> notchLines;
    std::vector<V> turns;
    std::vector<V> curves;
    std::vector<V> holes;
    std::vector<std::pair<V, double>> circles;
    std::optional<Grainline> grain;
    std::vector<Label> labels;
    for (const Entity& e : block_.entities) {
      const std::string& layer = e.layer;
      if (e.type == "TEXT" || e.type == "MTEXT") {
        const std::string value = unescapeText(e.text(1));
        if (layer == "15") {
          labels.push_back({value, at(e, 10), e.number(50).value_or(0.0)});
        } else {
          systemText(value, e.line);
        }
        continue;
      }
      if (e.type == "POINT") {
        const V p = at(e, 10);
        if (layer == "2") turns.push_back(p);
        if (layer == "3") curves.push_back(p);
        if (layer == "13") holes.push_back(p);
        if (layer == "4") notchLines.push_back({Chain{{p}, false}, NotchKind::Slit});
        continue;
      }
      if (e.type == "CIRCLE") {
        if (layer == "13") circles.push_back({at(e, 10), scale_ * e.number(40).value_or(0.0)});
        continue;
      }
      std::optional<Chain> chain = chainOf(e);
      if (!chain) continue;
      if (layer == "1") boundary.push_back(*chain);
      if (layer == "14") sew.push_back(*chain);
      if (layer == "6") mirrorLines.push_back(*chain);
      if (layer == "8") internal.push_back(*chain);
      if (layer == "7" && !grain && chain->points.size() >= 2) grain = Grainline{chain->points.front(), chain->points.back()};
      if (layer == "4" || layer == "81" || layer == "83") notchLines.push_back({*chain, NotchKind::Slit});
      if (layer == "80") notchLines.push_back({*chain, NotchKind::T});
      if (layer == "82") notchLines.push_back({*chain, NotchKind::V});
    }
    const std::optional<std::vector<V>> cut = largestLoop(boundary);
    std::optional<std::vector<V>> seamLoop = largestLoop(sew);
    if (!cut && !seamLoop) return std::nullopt;
    const bool fromSew = seamLoop.has_value();
    std::vector<V> seam = fromSew ? *seamLoop : *cut;
    if (polygonArea(seam) < 0.0) std::reverse(seam.begin(), seam.end());

    // Corners: at turn points, else where there is no curve point, else everywhere.
    std::vector<bool> corner(seam.size(), false);
    bool anyTurn = false;
    bool anyCurve = false;
    for (size_t i = 0; i < seam.size(); ++i) {
      corner[i] = near(seam[i], turns);
      anyTurn = anyTurn || corner[i];
      anyCurve = anyCurve || near(seam[i], curves);
    }
    if (!anyTurn) {
      for (size_t i = 0; i < seam.size(); ++i) corner[i] = !anyCurve || !near(seam[i], curves);
    }
    size_t first = 0;
    while (first < seam.size() && !corner[first]) ++first;
    if (first == seam.size()) {
      first = 0;
      corner[0] = true;
    }

    std::vector<Edge> edges;
    std::vector<std::vector<V>> edgePoints;
    const size_t n = seam.size();
    for (size_t k = 0; k < n;) {
      const size_t i = (first + k) % n;
      std::vector<V> points{seam[i]};
      size_t step = 1;
      while (step <= n) {
        const size_t j = (i + step) % n;
        points.push_back(seam[j]);
        if (corner[j]) break;
        ++step;
      }
      k += step;
      Edge edge;
      for (size_t m = 0; m + 1 < points.size(); ++m) {
        if ((points[m + 1] - points[m]).norm() < 1e-6) continue;
        edge.segments.push_back(Segment::line(points[m], points[m + 1]));
      }
      if (edge.segments.empty()) continue;
      edge.allowanceMm = 0.0;
      if (fromSew && cut) edge.allowanceMm = measuredAllowance(edge, *cut);
      for (const Chain& mirror : mirrorLines) {
        if (mirror.points.size() >= 2 && alongMirror(edge, points, mirror)) {
          edge.onFold = true;
          edge.allowanceMm = 0.0;
        }
      }
      edges.push_back(std::move(edge));
      edgePoints.push_back(std::move(points));
    }
    // The edges must join end to start: the segments skipped above were shorter than 1e-6.
    Piece piece = makePiece(std::move(edges));
    piece.name = category;
    piece.quantity = quantity;
    piece.mirrored = mirrored;
    piece.grainline = grain;
    piece.labels = labels;
    for (const auto& [line, kind] : notchLines) addNotch(piece, line, kind);
    mergeSlits(piece);
    for (const Chain& line : internal) {
      InternalLine internalLine;
      std::vector<V> points = line.points;
      if (line.closed && !points.empty()) points.push_back(points.front());
      for (size_t m = 0; m + 1 < points.size(); ++m) {
        if ((points[m + 1] - points[m]).norm() > 1e-6) internalLine.segments.push_back(Segment::line(points[m], points[m + 1]));
      }
      if (!internalLine.segments.empty()) piece.internalLines.push_back(std::move(internalLine));
    }
    std::vector<bool> circleUsed(circles.size(), false);
    for (const V& h : holes) {
      DrillHole hole;
      hole.position = h;
      for (size_t c = 0; c < circles.size(); ++c) {
        if ((circles[c].first - h).norm() < kJoinMm && circles[c].second > 0.0) {
          hole.diameterMm = 2.0 * circles[c].second;
          circleUsed[c] = true;
        }
      }
      piece.drillHoles.push_back(hole);
    }
    for (size_t c = 0; c < circles.size(); ++c) {
      if (!circleUsed[c] && circles[c].second > 0.0) piece.drillHoles.push_back({circles[c].first, 2.0 * circles[c].second});
    }
    return piece;
  }

 private:
  [[noreturn]] void fail(size_t line, const std::string& what) const {
    throw InvalidInput("DXF line " + std::to_string(line) + ", BLOCK '" + block_.name + "': " + what);
  }

  V at(const Entity& e, int code) const {
    return scale_ * V(e.number(code).value_or(0.0), e.number(code + 10).value_or(0.0));
  }

  void systemText(const std::string& value, size_t line) {
    const size_t colon = value.find(':');
    if (colon == std::string::npos) return;
    const std::string key = upper(trim(std::string_view(value).substr(0, colon)));
    const std::string text(trim(std::string_view(value).substr(colon + 1)));
    if (key == "PIECE NAME") pieceName = text;
    if (key == "SIZE") size = text;
    if (key == "CATEGORY") category = text;
    if (key == "MIRRORED") mirrored = upper(text) == "YES" || upper(text) == "Y";
    if (key == "QUANTITY") {
      int q = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), q);
      if (ec != std::errc() || end != text.data() + text.size() || q < 1) {
        fail(line, "the quantity " + quoted(text) + " is not a whole number ≥ 1");
      }
      quantity = q;
    }
  }

  /// The points of a line-like entity; bulges of a polyline become arcs.
  std::optional<Chain> chainOf(const Entity& e) const {
    Chain chain;
    if (e.type == "LINE") {
      chain.points = {at(e, 10), at(e, 11)};
      return chain;
    }
    std::vector<std::pair<V, double>> vertices;  // point, bulge
    if (e.type == "POLYLINE") {
      chain.closed = (static_cast<int>(e.number(70).value_or(0.0)) & 1) != 0;
      for (const Entity& v : e.vertices) vertices.push_back({at(v, 10), v.number(42).value_or(0.0)});
    } else if (e.type == "LWPOLYLINE") {
      chain.closed = (static_cast<int>(e.number(70).value_or(0.0)) & 1) != 0;
      double x = 0.0;
      bool haveX = false;
      for (const Group& g : e.groups) {
        if (g.code == 10) {
          x = g.number;
          haveX = true;
        }
        if (g.code == 20 && haveX) {
          vertices.push_back({scale_ * V(x, g.number), 0.0});
          haveX = false;
        }
        if (g.code == 42 && !vertices.empty()) vertices.back().second = g.number;
      }
    } else {
      return std::nullopt;
    }
    for (size_t i = 0; i < vertices.size(); ++i) {
      const V& a = vertices[i].first;
      chain.points.push_back(a);
      const double bulge = vertices[i].second;
      const bool last = i + 1 == vertices.size();
      if (bulge == 0.0 || (last && !chain.closed)) continue;
      const V& b = vertices[(i + 1) % vertices.size()].first;
      appendArc(chain.points, a, b, bulge);
    }
    if (chain.points.size() > 2 && (chain.points.front() - chain.points.back()).norm() < kJoinMm) {
      chain.points.pop_back();
      chain.closed = true;
    }
    return chain;
  }

  /// The inner points of the arc from a to b of this bulge (tan of a quarter of its angle),
  /// within 0.005 mm.
  static void appendArc(std::vector<V>& points, const V& a, const V& b, double bulge) {
    const double angle = 4.0 * std::atan(bulge);
    const double chord = (b - a).norm();
    if (chord < 1e-9) return;
    const double radius = chord / (2.0 * std::sin(std::abs(angle) / 2.0));
    const V mid = (a + b) / 2.0;
    const V across(-(b - a).y() / chord, (b - a).x() / chord);  // left of a→b
    const double toCentre = radius * std::cos(angle / 2.0) * (angle > 0 ? 1.0 : -1.0);
    const V centre = mid + across * toCentre;
    const double step = 2.0 * std::acos(std::max(0.0, 1.0 - detail::kExportToleranceMm / radius));
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / std::max(step, 1e-3))));
    const double a0 = std::atan2(a.y() - centre.y(), a.x() - centre.x());
    for (int k = 1; k < n; ++k) {
      const double t = a0 + angle * k / n;
      points.push_back(centre + radius * V(std::cos(t), std::sin(t)));
    }
  }

  /// The closed loop of largest area among these chains, open ones joined end to end.
  static std::optional<std::vector<V>> largestLoop(std::vector<Chain> chains) {
    std::vector<std::vector<V>> loops;
    std::vector<std::vector<V>> open;
    for (Chain& c : chains) {
      if (c.points.size() < 2) continue;
      (c.closed ? loops : open).push_back(std::move(c.points));
    }
    while (!open.empty()) {
      std::vector<V> current = std::move(open.back());
      open.pop_back();
      bool grew = true;
      while (grew && (current.front() - current.back()).norm() >= kJoinMm) {
        grew = false;
        for (size_t i = 0; i < open.size(); ++i) {
          std::vector<V>& o = open[i];
          if ((o.back() - current.back()).norm() < kJoinMm) std::reverse(o.begin(), o.end());
          if ((o.front() - current.back()).norm() < kJoinMm) {
            current.insert(current.end(), o.begin() + 1, o.end());
            open.erase(open.begin() + static_cast<std::ptrdiff_t>(i));
            grew = true;
            break;
          }
        }
      }
      if (current.size() > 3 && (current.front() - current.back()).norm() < kJoinMm) {
        current.pop_back();
        loops.push_back(std::move(current));
      }
    }
    std::optional<std::vector<V>> best;
    double bestArea = 0.0;
    for (std::vector<V>& loop : loops) {
      if (loop.size() < 3) continue;
      const double area = std::abs(polygonArea(loop));
      if (area > bestArea) {
        bestArea = area;
        best = std::move(loop);
      }
    }
    return best;
  }

  static bool near(const V& p, const std::vector<V>& points) {
    return std::any_of(points.begin(), points.end(), [&](const V& q) { return (q - p).norm() < kMatchMm; });
  }

  /// The distance from the middle of the edge to the cutting line, rounded to 0.01 mm.
  static double measuredAllowance(const Edge& edge, const std::vector<V>& cut) {
    const double length = edge.length();
    std::vector<double> d;
    for (const double f : {0.3, 0.4, 0.5, 0.6, 0.7}) d.push_back(distanceToPolygon(edge.pointAtLength(f * length), cut));
    std::nth_element(d.begin(), d.begin() + 2, d.end());
    const double rounded = std::round(d[2] * 100.0) / 100.0;
    return rounded < 0.005 ? 0.0 : rounded;
  }

  static bool alongMirror(const Edge& edge, const std::vector<V>& points, const Chain& mirror) {
    const V& a = mirror.points.front();
    const V& b = mirror.points.back();
    for (const V& p : points) {
      if (distanceToSide(p, a, b) > kJoinMm) return false;
    }
    return edge.length() > kJoinMm;
  }

  Piece makePiece(std::vector<Edge> edges) const {
    try {
      return Piece(pieceName.empty() ? block_.name : pieceName, std::move(edges));
    } catch (const InvalidInput& e) {
      fail(block_.line, e.what());
    }
  }

  /// A notch at the end of the line nearer the seam line, projected onto it.
  void addNotch(Piece& piece, const Chain& line, NotchKind kind) const {
    struct Hit {
      double distance = std::numeric_limits<double>::infinity();
      int edge = 0;
      double position = 0.0;
    };
    Hit best;
    for (const V& end : {line.points.front(), line.points.back()}) {
      for (int i = 0; i < piece.nEdges(); ++i) {
        double along = 0.0;
        for (const Segment& s : piece.edge(i).segments) {
          double t = 0.0;
          const double d = distanceToSide(end, s.start(), s.end(), &t);
          if (d < best.distance - 1e-9) best = {d, i, along + t * s.length()};
          along += s.length();
        }
      }
    }
    piece.notches.push_back({best.edge, std::clamp(best.position, 0.0, piece.edgeLength(best.edge)), kind});
  }

  /// Two or three slits kSlitSpacingMm apart on an edge are one double or triple notch.
  static void mergeSlits(Piece& piece) {
    std::vector<Notch> notches = piece.notches;
    std::stable_sort(notches.begin(), notches.end(), [](const Notch& a, const Notch& b) {
      return a.edge != b.edge ? a.edge < b.edge : a.positionMm < b.positionMm;
    });
    std::vector<Notch> merged;
    for (size_t i = 0; i < notches.size();) {
      size_t j = i + 1;
      while (j < notches.size() && j - i < 3 && notches[i].kind == NotchKind::Slit && notches[j].kind == NotchKind::Slit &&
             notches[j].edge == notches[i].edge &&
             std::abs(notches[j].positionMm - notches[j - 1].positionMm - detail::kSlitSpacingMm) < 0.2) {
        ++j;
      }
      Notch n = notches[i];
      if (j - i == 2) {
        n.kind = NotchKind::DoubleSlit;
        n.positionMm = (notches[i].positionMm + notches[i + 1].positionMm) / 2.0;
      } else if (j - i == 3) {
        n.kind = NotchKind::TripleSlit;
        n.positionMm = notches[i + 1].positionMm;
      }
      merged.push_back(n);
      i = j;
    }
    piece.notches = merged;
  }

  const Block& block_;
  double scale_;
};

}  // namespace

GradedPattern readDxf(std::istream& in) {
  const DxfContent content = GroupParser(readGroups(in)).parse();
  std::string styleName;
  std::string sampleSize;
  double scale = 1.0;
  for (const Entity& e : content.entities) {
    if (e.type != "TEXT") continue;
    const std::string value = unescapeText(e.text(1));
    const size_t colon = value.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = upper(trim(std::string_view(value).substr(0, colon)));
    const std::string text(trim(std::string_view(value).substr(colon + 1)));
    if (key == "STYLE NAME") styleName = text;
    if (key == "SAMPLE SIZE") sampleSize = text;
    if (key == "UNITS" && upper(text) == "ENGLISH") scale = 25.4;
  }

  struct Read {
    std::string size;
    Piece piece;
  };
  std::vector<Read> pieces;
  std::vector<std::string> sizes;
  std::vector<std::string> ids;
  for (const Block& block : content.blocks) {
    if (block.name.empty() || block.name.front() == '*' || block.name.front() == '$') continue;
    BlockReader reader(block, scale);
    std::optional<Piece> piece = reader.read();
    if (!piece) continue;
    std::string size = reader.size.empty() ? (sampleSize.empty() ? std::string("base") : sampleSize) : reader.size;
    // Two blocks of one name in one size are two pieces: the second gets a suffix.
    const auto taken = [&](const std::string& id) {
      return std::any_of(pieces.begin(), pieces.end(), [&](const Read& r) { return r.size == size && r.piece.id() == id; });
    };
    if (taken(piece->id())) {
      std::string id = piece->id();
      for (int k = 2; taken(id); ++k) id = piece->id() + "_" + std::to_string(k);
      Piece renamed(id, piece->edges());
      renamed.name = piece->name;
      renamed.notches = piece->notches;
      renamed.grainline = piece->grainline;
      renamed.darts = piece->darts;
      renamed.drillHoles = piece->drillHoles;
      renamed.internalLines = piece->internalLines;
      renamed.labels = piece->labels;
      renamed.quantity = piece->quantity;
      renamed.mirrored = piece->mirrored;
      piece = std::move(renamed);
    }
    if (std::find(sizes.begin(), sizes.end(), size) == sizes.end()) sizes.push_back(size);
    if (std::find(ids.begin(), ids.end(), piece->id()) == ids.end()) ids.push_back(piece->id());
    pieces.push_back({size, std::move(*piece)});
  }
  if (pieces.empty()) throw InvalidInput("DXF: no BLOCK holds a pattern piece (a closed boundary on layer 1 or 14)");

  GradedPattern graded;
  graded.sizes = sizes;
  graded.baseSize = !sampleSize.empty() && std::find(sizes.begin(), sizes.end(), sampleSize) != sizes.end() ? sampleSize : sizes.front();
  for (const std::string& size : sizes) {
    Pattern pattern;
    pattern.name = styleName;
    pattern.metadata["size"] = size;
    for (const std::string& id : ids) {
      for (const Read& r : pieces) {
        if (r.size == size && r.piece.id() == id) pattern.pieces.push_back(r.piece);
      }
    }
    graded.patterns.push_back(std::move(pattern));
  }
  checkGraded(graded);
  return graded;
}

}  // namespace sartor::geom::pattern
