#include "sartor/geom/pattern/markings.hpp"

namespace sartor::geom::pattern {

std::string_view toString(NotchKind kind) {
  switch (kind) {
    case NotchKind::Slit:
      return "slit";
    case NotchKind::DoubleSlit:
      return "double_slit";
    case NotchKind::TripleSlit:
      return "triple_slit";
    case NotchKind::T:
      return "t";
    case NotchKind::V:
      return "v";
  }
  return "?";
}

std::optional<NotchKind> parseNotchKind(std::string_view name) {
  for (const NotchKind k :
       {NotchKind::Slit, NotchKind::DoubleSlit, NotchKind::TripleSlit, NotchKind::T, NotchKind::V}) {
    if (toString(k) == name) return k;
  }
  return std::nullopt;
}

}  // namespace sartor::geom::pattern
