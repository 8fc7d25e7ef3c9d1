#include "sartor/geom/pattern/edge.hpp"

#include <algorithm>

namespace sartor::geom::pattern {

std::string_view toString(CornerStyle style) {
  switch (style) {
    case CornerStyle::Mitred:
      return "mitred";
    case CornerStyle::Squared:
      return "squared";
    case CornerStyle::MirroredFirst:
      return "mirrored_first";
    case CornerStyle::MirroredSecond:
      return "mirrored_second";
  }
  return "?";
}

std::optional<CornerStyle> parseCornerStyle(std::string_view name) {
  for (const CornerStyle s :
       {CornerStyle::Mitred, CornerStyle::Squared, CornerStyle::MirroredFirst, CornerStyle::MirroredSecond}) {
    if (toString(s) == name) return s;
  }
  return std::nullopt;
}

double Edge::length() const {
  double sum = 0.0;
  for (const Segment& s : segments) sum += s.length();
  return sum;
}

Eigen::Vector2d Edge::pointAtLength(double s) const {
  for (const Segment& segment : segments) {
    if (s <= segment.length()) return segment.pointAtLength(std::max(s, 0.0));
    s -= segment.length();
  }
  return end();
}

Edge Edge::reversed() const {
  Edge r = *this;
  r.segments.clear();
  for (auto it = segments.rbegin(); it != segments.rend(); ++it) r.segments.push_back(it->reversed());
  return r;
}

}  // namespace sartor::geom::pattern
