// The seam line's vertices, notch cuts and text clean-up shared by the pattern exporters.
#include "piece_outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sartor::geom::pattern::detail {

using V = Eigen::Vector2d;

std::vector<OutlineVertex> seamLineVertices(const Piece& piece, double toleranceMm) {
  std::vector<OutlineVertex> vertices;
  for (int i = 0; i < piece.nEdges(); ++i) {
    const Edge& edge = piece.edge(i);
    for (size_t j = 0; j < edge.segments.size(); ++j) {
      const std::vector<V> points = edge.segments[j].sample(toleranceMm);
      for (size_t k = 0; k + 1 < points.size(); ++k) {
        vertices.push_back({points[k], j == 0 && k == 0, i});
      }
    }
  }
  return vertices;
}

std::vector<bool> turnPoints(const std::vector<V>& polygon, double minAngleDeg) {
  const size_t n = polygon.size();
  std::vector<bool> turns(n, true);
  if (n < 3) return turns;
  const double limit = minAngleDeg * std::numbers::pi / 180.0;
  for (size_t i = 0; i < n; ++i) {
    const V in = polygon[i] - polygon[(i + n - 1) % n];
    const V out = polygon[(i + 1) % n] - polygon[i];
    if (in.norm() < 1e-12 || out.norm() < 1e-12) continue;
    const double angle = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    turns[i] = std::abs(angle) > limit;
  }
  return turns;
}

EdgeFrame edgeFrame(const Edge& edge, double s) {
  const double length = edge.length();
  s = std::clamp(s, 0.0, length);
  EdgeFrame frame;
  frame.point = edge.pointAtLength(s);
  const double h = std::min(1e-3, length / 4.0);
  const V a = edge.pointAtLength(std::max(0.0, s - h));
  const V b = edge.pointAtLength(std::min(length, s + h));
  if ((b - a).norm() > 1e-12) frame.tangent = (b - a).normalized();
  frame.normal = V(frame.tangent.y(), -frame.tangent.x());
  return frame;
}

std::vector<NotchCut> notchSlits(const Piece& piece, const Notch& notch) {
  const Edge& edge = piece.edge(notch.edge);
  const double length = edge.length();
  std::vector<double> offsets{0.0};
  if (notch.kind == NotchKind::DoubleSlit) offsets = {-kSlitSpacingMm / 2.0, kSlitSpacingMm / 2.0};
  if (notch.kind == NotchKind::TripleSlit) offsets = {-kSlitSpacingMm, 0.0, kSlitSpacingMm};
  // Keep the group on the edge: a double notch at a corner moves in, whole.
  double centre = notch.positionMm;
  const double half = -offsets.front();
  if (length >= 2.0 * half) centre = std::clamp(centre, half, length - half);
  std::vector<NotchCut> cuts;
  for (const double offset : offsets) {
    const EdgeFrame f = edgeFrame(edge, centre + offset);
    if (edge.allowanceMm > 0.0) {
      cuts.push_back({f.point + edge.allowanceMm * f.normal, f.point});
    } else {
      cuts.push_back({f.point, f.point - kNotchDepthOnSeamMm * f.normal});
    }
  }
  return cuts;
}

std::vector<std::vector<V>> notchShape(const Piece& piece, const Notch& notch) {
  std::vector<std::vector<V>> shape;
  const std::vector<NotchCut> cuts = notchSlits(piece, notch);
  const EdgeFrame f = edgeFrame(piece.edge(notch.edge), notch.positionMm);
  const double depth = (cuts.front().outer - cuts.front().inner).norm();
  const double half = std::min(1.5, depth / 2.0);
  if (notch.kind == NotchKind::V) {
    shape.push_back({cuts.front().outer - half * f.tangent, cuts.front().inner, cuts.front().outer + half * f.tangent});
    return shape;
  }
  for (const NotchCut& cut : cuts) shape.push_back({cut.outer, cut.inner});
  if (notch.kind == NotchKind::T) shape.push_back({cuts.front().inner - half * f.tangent, cuts.front().inner + half * f.tangent});
  return shape;
}

std::vector<V> linePoints(const std::vector<Segment>& segments, double toleranceMm) {
  std::vector<V> points;
  for (const Segment& segment : segments) {
    for (const V& p : segment.sample(toleranceMm)) {
      if (points.empty() || (points.back() - p).norm() > 1e-9) points.push_back(p);
    }
  }
  return points;
}

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0 && c >= 0xC2) {
      extra = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0 && c <= 0xF4) {
      extra = 3;
      cp = c & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    bool valid = true;
    for (int k = 1; valid && k <= extra; ++k) {
      if (i + static_cast<size_t>(k) >= text.size()) {
        valid = false;
        break;
      }
      const auto d = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      if ((d & 0xC0) != 0x80) valid = false;
      cp = (cp << 6) | (d & 0x3F);
    }
    const bool overlong = (extra == 2 && cp < 0x800) || (extra == 3 && cp < 0x10000);
    if (!valid || overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

std::string encodeUtf8(std::u32string_view text) {
  std::string out;
  for (const char32_t cp : text) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }
  return out;
}

std::string printableUtf8(std::string_view text) {
  std::u32string cps = decodeUtf8(text);
  for (char32_t& cp : cps) {
    if (cp < 0x20 || cp == 0x7F) cp = U' ';
  }
  return encodeUtf8(cps);
}

std::string displayName(const Piece& piece) { return piece.name.empty() ? piece.id() : piece.name; }

}  // namespace sartor::geom::pattern::detail
