#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "mannequin_sections.hpp"
#include "sartor/geom/convex_envelope.hpp"

namespace sartor::geom {
namespace {

// The breasts' bumps: centred this far (rad) either side of the front, this wide (rad, σ).
// Bust points about 0.7 of the half-breadth from the midline, as on an adult woman.
constexpr double kBustAngle = 0.65;
constexpr double kBustSpread = 0.3;

// Signed power: keeps the quadrant, so that a superellipse is traced like its ellipse.
double signedPow(double c, double e) { return std::copysign(std::pow(std::abs(c), e), c); }

}  // namespace

Eigen::MatrixX2d sectionOutline(const MannequinSection& s, int n) {
  Eigen::MatrixX2d p(n, 2);
  const double e = 1.0 - std::clamp(s.squareness, 0.0, 0.95);
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * std::numbers::pi * k / n;
    const double c = std::cos(t), d = std::sin(t);
    const double depth = s.halfDepth * (d >= 0.0 ? 1.0 + s.asymmetry : 1.0 - s.asymmetry);
    p(k, 0) = s.centreX + s.halfWidth * signedPow(c, e);
    p(k, 1) = s.centreZ + depth * signedPow(d, e);
    if (s.bust > 0.0) {
      // Two breasts, as bumps in angle about the front (t = π/2), standing forward.
      const auto bump = [&](double at) { return std::exp(-0.5 * std::pow((t - at) / kBustSpread, 2)); };
      p(k, 1) += s.bust * (bump(0.5 * std::numbers::pi - kBustAngle) + bump(0.5 * std::numbers::pi + kBustAngle));
    }
    if (s.kneecap > 0.0) p(k, 1) += kneecapBump(s, t - 0.5 * std::numbers::pi, 0.0);
  }
  return p;
}

double kneecapBump(const MannequinSection& s, double fromFront, double along) {
  const double a = fromFront / kKneecapSpread, h = along / (kKneecapHeight * s.halfDepth);
  return s.kneecap * std::exp(-0.5 * (a * a + h * h));
}

double sectionGirth(const MannequinSection& section) {
  const Eigen::MatrixX2d p = sectionOutline(section, 720);
  if (section.bust <= 0.0 && section.kneecap <= 0.0) {
    // Convex for squareness ≥ 0: its perimeter is the tape's girth.
    double length = 0.0;
    for (Eigen::Index k = 0; k < p.rows(); ++k) length += (p.row((k + 1) % p.rows()) - p.row(k)).norm();
    return length;
  }
  std::vector<Eigen::Vector2d> loop(static_cast<size_t>(p.rows()));
  for (Eigen::Index k = 0; k < p.rows(); ++k) loop[static_cast<size_t>(k)] = p.row(k).transpose();
  return convexEnvelope(loop).length;
}

double squarenessForGirth(MannequinSection section, double girth) {
  double lo = 0.0, hi = 0.8;
  for (int i = 0; i < 40; ++i) {
    section.squareness = 0.5 * (lo + hi);
    (sectionGirth(section) < girth ? lo : hi) = section.squareness;
  }
  return 0.5 * (lo + hi);
}

namespace {

// Ramanujan's second approximation, exact to well under 0.01 % for body sections.
double ellipsePerimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return std::numbers::pi * (a + b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
}

// The section's depth spanning from `back` to `front` (mm, on the depth axis), its centre kept.
void spanDepth(MannequinSection& s, double back, double front) {
  s.halfDepth = 0.5 * (front - back), s.asymmetry = (front + back - 2.0 * s.centreZ) / (front - back);
}

}  // namespace

Eigen::Vector2d ellipseAxesForGirth(double girth, double aspect) {
  const double scale = girth / ellipsePerimeter(1.0, aspect);
  return {scale, scale * aspect};
}

double semiAxisForGirth(double girth, double b) {
  if (!(ellipsePerimeter(0.0, b) < girth)) return 0.0;
  double lo = 0.0, hi = girth;  // the perimeter grows with a
  for (int i = 0; i < 60; ++i) (ellipsePerimeter(0.5 * (lo + hi), b) < girth ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

void reshapeKeepingGirth(MannequinSection& s, double back, double front) {
  const double girth = ellipsePerimeter(s.halfWidth, s.halfDepth);
  spanDepth(s, back, front);
  if (const double a = semiAxisForGirth(girth, s.halfDepth); a > 0.0) s.halfWidth = a;
}

double backOf(const MannequinSection& s) { return s.centreZ - s.halfDepth * (1.0 - s.asymmetry); }

double backLevelOf(const MannequinSection& s) { return s.height + std::tan(s.tilt) * s.halfDepth * (1.0 - s.asymmetry); }

void tiltBackTo(MannequinSection& s, double level) { s.tilt = std::atan2(level - s.height, s.halfDepth * (1.0 - s.asymmetry)); }

void moveBack(MannequinSection& s, double back) { spanDepth(s, back, s.centreZ + s.halfDepth * (1.0 + s.asymmetry)); }

void moveFront(MannequinSection& s, double front) { spanDepth(s, backOf(s), front); }

void alignUpperBack(std::vector<MannequinSection>& trunk) {
  const auto named = [&](const char* name) {
    return std::find_if(trunk.begin(), trunk.end(), [&](const MannequinSection& s) { return s.name == name; });
  };
  const auto blades = named("shoulder_blades"), base = named("neck_base");
  if (blades == trunk.end() || base == trunk.end() || base <= blades + 1) return;
  const double y0 = backLevelOf(*blades), y1 = backLevelOf(*base), z1 = backOf(*base);
  // Leaning forward by at least kLeast mm a mm (0.35 on the standard bodies): the shoulder
  // blades' back is what a fit of the across back moves, and a back flattened there must not
  // straighten the back above into the neck (the cervicale, its sharpest bend, went 100 mm
  // down with it).
  constexpr double kLeast = 0.3;
  const double z0 = std::min(backOf(*blades), z1 - kLeast * (y1 - y0));
  for (auto s = blades + 1; s != base; ++s) {
    // A section's back level depends on its depth when it is tilted: two rounds settle it.
    for (int round = 0; round < 2; ++round) moveBack(*s, z0 + (z1 - z0) * std::clamp((backLevelOf(*s) - y0) / (y1 - y0), 0.0, 1.0));
  }
}

}  // namespace sartor::geom
