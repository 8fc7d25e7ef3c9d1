// The one-piece sleeve block after Winifred Aldrich, "Metric Pattern Cutting for Women's Wear"
// (the one-piece sleeve block), drafted against the close-fitting bodice block's armhole.
//
// Aldrich squares down from the crown 0, sets the cap height 0–1 and the underarm line
// through 1, draws the back and front cap lines from 0 to the underarm line, divides each in
// four and draws the cap raised above the upper points and hollowed below the lower ones,
// then squares down the sleeve length to the wrist line. Here the biceps width (the underarm
// line between the cap lines' ends) is set from the upper arm girth and its ease, and the cap
// height is solved, with the crown's place across the sleeve, so that the cap is the armhole
// (front + back) plus the cap ease long, the ease shared by the front and back armholes. y runs up from the underarm line, x across from the centre line, the
// back on the left as on the bodice.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "blocks.hpp"
#include "sartor/geom/nurbs/arc_length.hpp"
#include "sartor/geom/nurbs/interpolation.hpp"

namespace sartor::geom::pattern::drafting {
namespace {

constexpr double kPieceGapMm = 60.0;
// The cap's shaping across its cap lines (mm for a cap line 230 mm long, scaled with it), at a
// quarter, half and three quarters of each line from the underarm: raised (+) above the line,
// away from the sleeve's middle, or hollowed (−) below it. Sartor's values: the front hollow
// low down and full high up, the back fuller and hardly hollow.
constexpr double kReferenceCapLineMm = 230.0;
constexpr double kFrontShaping[3] = {-13.0, 2.0, 18.0};
constexpr double kBackShaping[3] = {-4.0, 8.0, 16.0};

struct Cap {
  std::vector<V> front;  // from the front underarm point to the crown
  std::vector<V> back;   // from the crown to the back underarm point
};

// The construction points of the cap whose crown is `crown` over a biceps line of width
// `biceps` centred on x = 0.
Cap capPoints(const V& crown, double biceps) {
  const V frontUnderarm(biceps / 2.0, 0.0);
  const V backUnderarm(-biceps / 2.0, 0.0);
  const auto line = [](const V& underarm, const V& top, const double (&shaping)[3], bool fromUnderarm) {
    const V along = top - underarm;
    const double scale = along.norm() / kReferenceCapLineMm;
    // Outward: away from the centre line, above the cap line.
    V out = V(-along.y(), along.x()).normalized();
    if (out.y() < 0.0) out = -out;
    std::vector<V> points{underarm};
    for (int k = 0; k < 3; ++k) points.push_back(underarm + 0.25 * (k + 1) * along + scale * shaping[k] * out);
    points.push_back(top);
    if (!fromUnderarm) std::reverse(points.begin(), points.end());
    return points;
  };
  return {line(frontUnderarm, crown, kFrontShaping, true), line(backUnderarm, crown, kBackShaping, false)};
}

const V kAcross(-1.0, 0.0);  // the direction of travel at the underarm points and the crown

nurbs::Curve capCurve(const std::vector<V>& points) { return interpolateThrough(points, kAcross, kAcross).curve; }

// The front and back cap lengths of the cap of height heightAndShift(0) whose crown lies
// heightAndShift(1) across from the centre line (towards the front for > 0).
Eigen::Vector2d capLengths(const Eigen::Vector2d& heightAndShift, double biceps) {
  const Cap cap = capPoints({heightAndShift(1), heightAndShift(0)}, biceps);
  return {nurbs::arcLength(capCurve(cap.front), 1e-10), nurbs::arcLength(capCurve(cap.back), 1e-10)};
}

}  // namespace

Pattern draftSleevePattern(DraftInputs& in) {
  const Block block = in.block();
  BodiceDraft bodice = draftBodice(in);
  const double allowance = in.options().seamAllowanceMm;
  const double hem = in.options().hemAllowanceMm;
  const double armLength = in.mm("arm_length");
  const double biceps = in.mm("upper_arm_girth") + in.ease("upper_arm_girth");
  const double wrist = in.mm("wrist_girth") + in.ease("wrist_girth");
  const double capEase = in.options().sleeveCapEaseMm;

  // Measure the armscye on the bodice block: the back and front armholes.
  const double backArmhole = bodice.pieces[0].edgeLength(bodice.backArmholeEdge);
  const double frontArmhole = bodice.pieces[1].edgeLength(bodice.frontArmholeEdge);
  const double target = backArmhole + frontArmhole + capEase;
  in.derived("armhole_length", backArmhole + frontArmhole);

  // 0–1 the cap height, solved, with the crown's place across the sleeve: each half of the cap
  // is its armhole's length plus its share of the cap ease, shared in proportion to the
  // armholes (Newton's method, the Jacobian by differences and then Broyden's updates).
  const Eigen::Vector2d targets(frontArmhole + capEase * frontArmhole / (frontArmhole + backArmhole),
                                backArmhole + capEase * backArmhole / (frontArmhole + backArmhole));
  const double halfLine = 0.47 * target;
  if (!(halfLine > biceps / 2.0 + 10.0)) {
    impossible(block, "the biceps width (upper arm girth with its ease, " + mmText(biceps) +
                          ") is too wide for a cap of the armhole's length plus the cap ease (" + mmText(target) + ")");
  }
  Eigen::Vector2d x(std::sqrt(halfLine * halfLine - biceps * biceps / 4.0), 0.0);
  Eigen::Vector2d residual = capLengths(x, biceps) - targets;
  Eigen::Matrix2d jacobian;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    step(k) = 1.0;
    jacobian.col(k) = capLengths(x + step, biceps) - targets - residual;
  }
  for (int iteration = 0; iteration < 30 && residual.lpNorm<Eigen::Infinity>() > 1e-4; ++iteration) {
    Eigen::Vector2d dx = -jacobian.partialPivLu().solve(residual);
    // Keep the cap height positive and the crown over the biceps line.
    if (x(0) + dx(0) < 0.5 * x(0)) dx *= 0.5 * x(0) / -dx(0);
    if (!dx.allFinite()) break;
    const Eigen::Vector2d next = capLengths(x + dx, biceps) - targets;
    jacobian += (next - residual - jacobian * dx) * dx.transpose() / dx.squaredNorm();
    x += dx;
    residual = next;
  }
  if (!(residual.lpNorm<Eigen::Infinity>() < 0.005) || !(x(0) > 10.0) || !(std::abs(x(1)) < 0.25 * biceps)) {
    impossible(block, "no cap gives " + mmText(target) + " (the armhole and the cap ease) over a biceps width of " +
                          mmText(biceps) + "; the closest is " + mmText(target + residual.sum()));
  }
  const double capHeight = x(0);
  const V crown(x(1), capHeight);
  in.derived("sleeve_cap_height", capHeight);
  in.derived("sleeve_crown_shift", x(1));
  in.derived("sleeve_biceps_width", biceps);
  // 0–2 the sleeve length, crown to wrist: the arm length; square across the wrist line.
  const double yWrist = capHeight - armLength;
  if (!(yWrist < -100.0)) {
    impossible(block, "the arm length (" + mmText(armLength) + ") is too short for the sleeve's cap height (" +
                          mmText(capHeight) + ")");
  }

  // The sleeve placed to the right of the bodice's front.
  const V shift(bodice.rightmostX + kPieceGapMm + std::max(biceps, wrist) / 2.0, -capHeight);
  const auto f = [&](const V& p) -> V { return p + shift; };
  const Cap cap = capPoints(crown, biceps);
  std::vector<V> frontPoints, backPoints;
  for (const V& p : cap.front) frontPoints.push_back(f(p));
  for (const V& p : cap.back) backPoints.push_back(f(p));
  const CurveThrough frontCap = curveThrough(frontPoints, kAcross, kAcross);
  const CurveThrough backCap = curveThrough(backPoints, kAcross, kAcross);
  const V frontUnderarm = f({biceps / 2.0, 0.0});
  const V backUnderarm = f({-biceps / 2.0, 0.0});
  // The underarm seams straight from the cap lines' ends to the wrist, half the wrist with its
  // ease either side of the centre line.
  const V frontWrist = f({wrist / 2.0, yWrist});
  const V backWrist = f({-wrist / 2.0, yWrist});

  std::vector<Edge> edges;
  edges.push_back(makeEdge({Segment::line(backWrist, frontWrist)}, hem, "hem"));
  edges.push_back(makeEdge({Segment::line(frontWrist, frontUnderarm)}, allowance, "front underarm seam"));
  edges.push_back(makeEdge({frontCap.segment}, allowance, "sleeve cap, front"));
  edges.push_back(makeEdge({backCap.segment}, allowance, "sleeve cap, back"));
  edges.push_back(makeEdge({Segment::line(backUnderarm, backWrist)}, allowance, "back underarm seam"));
  // The hem's allowance folds up along the underarm seams.
  edges[0].endCorner = CornerStyle::MirroredFirst;
  edges[4].endCorner = CornerStyle::MirroredSecond;
  Piece sleeve("sleeve", std::move(edges));
  sleeve.name = "Sleeve";
  sleeve.quantity = 2;
  sleeve.mirrored = true;

  // Notches: the crown (to the shoulder seam); the front and back armhole notches, each as far
  // from the underarm along the cap as on the armhole, in proportion to the cap's ease.
  const double frontCapLength = frontCap.segment.length();
  const double backCapLength = backCap.segment.length();
  sleeve.notches.push_back({3, 0.0, NotchKind::Slit});
  sleeve.notches.push_back({2, bodice.frontNotchFromUnderarmMm * frontCapLength / frontArmhole, NotchKind::Slit});
  sleeve.notches.push_back({3, backCapLength - bodice.backNotchFromUnderarmMm * backCapLength / backArmhole, NotchKind::DoubleSlit});
  in.derived("sleeve_cap_ease_front", frontCapLength - frontArmhole);
  in.derived("sleeve_cap_ease_back", backCapLength - backArmhole);

  // The biceps line, and the elbow line at 56 % of the arm length from the crown (the elbow
  // lies at 54–58 % of the shoulder-to-wrist path).
  sleeve.internalLines.push_back({"biceps line", {Segment::line(backUnderarm, frontUnderarm)}});
  const double yElbow = capHeight - 0.56 * armLength;
  const double t = yElbow / yWrist;
  sleeve.internalLines.push_back(
      {"elbow line", {Segment::line(backUnderarm + t * (backWrist - backUnderarm), frontUnderarm + t * (frontWrist - frontUnderarm))}});
  sleeve.grainline = Grainline{f({0.0, yWrist + 60.0}), f({0.0, -30.0})};
  sleeve.labels.push_back({"Sleeve: cut 2, a pair", f({0.0, 0.5 * yWrist}), 0.0});

  Pattern pattern;
  pattern.name = "One-piece sleeve block";
  pattern.pieces = std::move(bodice.pieces);
  pattern.pieces.push_back(std::move(sleeve));
  pattern.seams = std::move(bodice.seams);
  pattern.seams.push_back({"sleeve cap, front", {"sleeve", 2, false}, {"front", bodice.frontArmholeEdge, true}});
  pattern.seams.push_back({"sleeve cap, back", {"sleeve", 3, false}, {"back", bodice.backArmholeEdge, true}});
  pattern.seams.push_back({"underarm seam", {"sleeve", 1, false}, {"sleeve", 4, true}});
  return pattern;
}

}  // namespace sartor::geom::pattern::drafting
