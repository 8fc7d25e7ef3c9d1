// The trouser block after Winifred Aldrich, "Metric Pattern Cutting for Women's Wear" (the
// trouser block): each leg drafted about its crease line, the front first and the back on the
// front's construction lines, with the crutch line at the body rise plus 1 cm, the knee line
// half-way to the floor less 5 cm, and the legs as long as the waist is above the floor.
// Here y runs up from the waist line at the side, x to the right from the crease, the centre
// seams on the left; the back leg is moved clear of the front.
#include <algorithm>
#include <cmath>

#include "blocks.hpp"

namespace sartor::geom::pattern::drafting {
namespace {

constexpr double kPieceGapMm = 60.0;
// Aldrich's trouser block: the trouser bottom width (half the hem's girth) of her size 12,
// 22 cm at hip 94 cm, here graded with the hip; the front waist dart 2 cm wide and 10 cm long;
// the back's two darts 2 cm wide, 10 and 12 cm long; the back waist raised 2 cm at the centre.
constexpr double kBottomWidthMm = 220.0;
constexpr double kBottomWidthHipMm = 940.0;
constexpr double kDartWidthMm = 20.0;
// How far the inside leg curve is hollowed at its middle, fork to knee (Sartor's value).
constexpr double kInsideLegHollowMm = 12.0;

struct Leg {
  Segment kneeToHip;
  Segment hipToWaist;
  Segment forkToKnee;
};

}  // namespace

Pattern draftTrouserPattern(DraftInputs& in) {
  const Block block = in.block();
  const double allowance = in.options().seamAllowanceMm;
  const double hemAllowance = in.options().hemAllowanceMm;
  const double waist = in.mm("waist_girth");
  const double hip = in.mm("hip_girth");
  const double waistHeight = in.mm("waist_height");
  const double hipHeight = in.mm("hip_height");
  const double crotchHeight = in.mm("crotch_height");
  const double quarterWaist = (waist + in.ease("waist_girth")) / 4.0;
  const double halfHip = (hip + in.ease("hip_girth")) / 2.0;
  const double sqrtHalf = std::sqrt(0.5);

  const double waistToHip = waistHeight - hipHeight;
  const double bodyRise = waistHeight - crotchHeight;
  if (!(waistToHip > 60.0)) {
    impossible(block, "the hip height (" + mmText(hipHeight) + ") must be well below the waist height (" +
                          mmText(waistHeight) + ")");
  }
  if (!(bodyRise > waistToHip + 30.0)) {
    impossible(block, "the crotch height (" + mmText(crotchHeight) + ") must be well below the hip height (" +
                          mmText(hipHeight) + ")");
  }
  if (!(crotchHeight > 300.0)) impossible(block, "the crotch height (" + mmText(crotchHeight) + ") is too short for a leg");
  if (2.0 * quarterWaist > halfHip) {
    impossible(block, "the waist with its ease (" + mmText(4.0 * quarterWaist) + ") is larger than the hip with its ease (" +
                          mmText(2.0 * halfHip) + ")");
  }

  // The front. Square down from 0 on the waist line.
  // 0–1 the body rise plus 1 cm; square across: the crutch line. Aldrich takes the body rise
  // seated, waist to chair; here it is the standing waist height less the crotch height.
  const double yRise = -(bodyRise + 10.0);
  // 0–2 waist to hip; square across: the hip line.
  const double yHip = -waistToHip;
  // 0–3 waist to floor; square across: the hem line.
  const double yHem = -waistHeight;
  // 1–4 half the measurement 1–3 minus 5 cm; square across: the knee line.
  const double yKnee = yRise - (0.5 * (yRise - yHem) - 50.0);
  in.derived("crotch_depth", bodyRise + 10.0);
  in.derived("knee_line_below_waist", -yKnee);
  // The front's centre line lies one-twelfth hip plus 2 cm from the crease on the hip line; the
  // front is a quarter hip plus 0.5 cm wide there; the fork reaches one-sixteenth hip plus
  // 1 cm beyond the centre line on the crutch line.
  const double toCentre = hip / 12.0 + 20.0;
  const double forkFront = hip / 16.0 + 10.0;
  const double frontHip = hip / 4.0 + 5.0;
  const double backHip = halfHip - frontHip;
  in.derived("front_hip", frontHip);
  in.derived("back_hip", backHip);
  // The bottom width, front 0.5 cm less than half of it each side of the crease, back 1 cm
  // more than the front; at the knee 1.3 cm more than at the hem.
  const double bottom = kBottomWidthMm * hip / kBottomWidthHipMm;
  in.derived("trouser_bottom_width", bottom);
  const double hemFront = bottom / 2.0 - 5.0;
  const double kneeFront = hemFront + 13.0;
  const double hemBack = hemFront + 10.0;
  const double kneeBack = kneeFront + 10.0;
  const double dartDepthLimit = 0.8 * waistToHip;

  // The curves both legs share in form: the side from the knee up to the hip, leaving the
  // straight leg and reaching the hip line square to it; the hip curve from there to the side
  // waist; the inside leg from the fork to the knee, hollowed, joining the straight leg.
  const auto legCurves = [&](const V& kneeOuter, const V& hemOuter, const V& hipPoint, const V& sideWaist, const V& fork,
                             const V& kneeInner, const V& hemInner) {
    const Segment kneeToHip = curveThrough({kneeOuter, hipPoint}, direction(hemOuter, kneeOuter), V(0.0, 1.0)).segment;
    const Segment hipToWaist = conicArc(hipPoint, {hipPoint.x(), 0.5 * (hipPoint.y() + sideWaist.y())}, sideWaist, 1.0);
    const V chord = direction(fork, kneeInner);
    const V middle = 0.5 * (fork + kneeInner) + kInsideLegHollowMm * left(chord);
    const Segment forkToKnee = curveThrough({fork, middle, kneeInner}, std::nullopt, direction(kneeInner, hemInner)).segment;
    return Leg{kneeToHip, hipToWaist, forkToKnee};
  };

  Pattern pattern;
  pattern.name = "Trouser block";

  // Front leg.
  const double xCentre = -toCentre;
  const V frontFork(xCentre - forkFront, yRise);
  const V frontCentreHip(xCentre, yHip);
  // The centre front waist 1 cm inside the centre line; the waist a quarter waist (with its
  // ease) plus the dart: Sartor shares the waist equally between front and back.
  const V frontCentreWaist(xCentre + 10.0, 0.0);
  const V frontSideWaist(frontCentreWaist.x() + quarterWaist + kDartWidthMm, 0.0);
  const V frontHipPoint(xCentre + frontHip, yHip);
  const V frontKneeOuter(kneeFront, yKnee), frontKneeInner(-kneeFront, yKnee);
  const V frontHemOuter(hemFront, yHem), frontHemInner(-hemFront, yHem);
  const Leg front = legCurves(frontKneeOuter, frontHemOuter, frontHipPoint, frontSideWaist, frontFork, frontKneeInner, frontHemInner);
  const Segment frontWaist = Segment::line(frontSideWaist, frontCentreWaist);
  // The front crutch curve from the centre line at the hip to the fork: a quarter ellipse,
  // square to the hip line's centre and to the crutch line at the fork.
  const Segment frontCrutch = conicArc(frontCentreHip, {xCentre, yRise}, frontFork, sqrtHalf);
  const double frontSide = (frontKneeOuter - frontHemOuter).norm() + front.kneeToHip.length() + front.hipToWaist.length();
  const double frontInside = front.forkToKnee.length() + (frontHemInner - frontKneeInner).norm();
  double frontMaxX = std::max({frontHipPoint.x(), frontSideWaist.x(), kneeFront});
  for (const V& p : front.kneeToHip.sample(0.1)) frontMaxX = std::max(frontMaxX, p.x());
  {
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line(frontHemInner, frontHemOuter)}, hemAllowance, "hem"));
    edges.push_back(makeEdge({Segment::line(frontHemOuter, frontKneeOuter), front.kneeToHip, front.hipToWaist}, allowance, "side seam"));
    edges.push_back(makeEdge({frontWaist}, allowance, "waist"));
    edges.push_back(makeEdge({Segment::line(frontCentreWaist, frontCentreHip), frontCrutch}, allowance, "crotch seam"));
    edges.push_back(makeEdge({front.forkToKnee, Segment::line(frontKneeInner, frontHemInner)}, allowance, "inside leg"));
    edges[0].endCorner = CornerStyle::MirroredFirst;
    edges[4].endCorner = CornerStyle::MirroredSecond;
    Piece piece("front", std::move(edges));
    piece.name = "Trouser front";
    piece.quantity = 2;
    piece.mirrored = true;
    // The front dart in the middle of the waist.
    piece.darts.push_back(dartAcross(frontWaist, frontWaist.length() / 2.0, kDartWidthMm, std::min(100.0, dartDepthLimit)));
    piece.notches.push_back({1, (frontKneeOuter - frontHemOuter).norm(), NotchKind::Slit});
    piece.notches.push_back({4, front.forkToKnee.length(), NotchKind::Slit});
    piece.grainline = Grainline{{0.0, yKnee}, {0.0, yHip}};
    piece.internalLines.push_back({"hip line", {Segment::line(frontCentreHip, frontHipPoint)}});
    piece.internalLines.push_back({"knee line", {Segment::line(frontKneeInner, frontKneeOuter)}});
    if (const auto side = xAtLevel(front.kneeToHip, yRise)) {
      piece.internalLines.push_back({"crutch line", {Segment::line(frontFork, {*side, yRise})}});
    }
    piece.labels.push_back({"Trouser front: cut 2, a pair", {0.0, 0.5 * (yHip + yKnee)}, 0.0});
    pattern.pieces.push_back(std::move(piece));
  }

  // Back leg, about its own crease line at x = xCrease.
  // The back's centre line lies three quarters of the front's distance from the crease; its
  // seam leans 2 cm in over the upper half of the rise to the centre back waist, raised 2 cm;
  // the fork lies 0.5 cm below the crutch line and reaches half the front's extension plus
  // 0.8 cm beyond the front fork.
  const double backFromCrease = -(toCentre + forkFront + 0.5 * forkFront + 8.0);
  const V upperRise(-0.75 * toCentre, 0.5 * yRise);
  const V backCentreWaistLocal(upperRise.x() + 20.0, 20.0);
  const V backForkLocal(backFromCrease, yRise - 5.0);
  const double xCrease = frontMaxX + kPieceGapMm - backForkLocal.x();
  const V shift(xCrease, 0.0);
  const auto b = [&](const V& p) -> V { return p + shift; };
  const V backCentreWaist = b(backCentreWaistLocal);
  const V backUpperRise = b(upperRise);
  const V backFork = b(backForkLocal);
  const V lean = direction(backCentreWaist, backUpperRise);
  // The back crutch curve: continuing the centre back seam, to the fork square to the crutch
  // line — a quarter ellipse in the corner where the seam's line meets the fork's level.
  const V crutchCorner = backUpperRise + ((backFork.y() - backUpperRise.y()) / lean.y()) * lean;
  const Segment backCentreLine = Segment::line(backCentreWaist, backUpperRise);
  const Segment backCrutch = conicArc(backUpperRise, crutchCorner, backFork, sqrtHalf);
  // The back is the rest of the half hip wide at the hip line, from the centre back seam.
  const std::optional<double> xSeamAtHip =
      yHip >= backUpperRise.y() ? xAtLevel(backCentreLine, yHip) : xAtLevel(backCrutch, yHip);
  if (!xSeamAtHip) impossible(block, "the back's centre seam does not reach the hip line");
  const V backHipPoint(*xSeamAtHip + backHip, yHip);
  // The back waist: a straight line from the raised centre back waist down to the side on the
  // waist line, a quarter waist plus its two darts long.
  const double backWaistLength = quarterWaist + 2.0 * kDartWidthMm;
  if (!(backWaistLength > 20.0)) impossible(block, "the waist is too small");
  const V backSideWaist(backCentreWaist.x() + std::sqrt(backWaistLength * backWaistLength - 400.0), 0.0);
  const V backKneeOuter = b({kneeBack, yKnee}), backKneeInner = b({-kneeBack, yKnee});
  V backHemOuter = b({hemBack, yHem}), backHemInner = b({-hemBack, yHem});
  const Leg back = legCurves(backKneeOuter, backHemOuter, backHipPoint, backSideWaist, backFork, backKneeInner, backHemInner);
  // True the back's side seam and inside leg to the front's: the hem's corners move along the
  // straight legs so that each seam is as long as its front.
  const double backSideKnee = frontSide - back.kneeToHip.length() - back.hipToWaist.length();
  const double backInsideKnee = frontInside - back.forkToKnee.length();
  if (!(backSideKnee > 50.0) || !(backInsideKnee > 50.0)) impossible(block, "the back leg cannot be trued to the front");
  in.derived("back_side_seam_trued_by", backSideKnee - (backHemOuter - backKneeOuter).norm());
  in.derived("back_inside_leg_trued_by", backInsideKnee - (backHemInner - backKneeInner).norm());
  backHemOuter = backKneeOuter + backSideKnee * direction(backKneeOuter, backHemOuter);
  backHemInner = backKneeInner + backInsideKnee * direction(backKneeInner, backHemInner);
  {
    const Segment backWaist = Segment::line(backSideWaist, backCentreWaist);
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line(backHemInner, backHemOuter)}, hemAllowance, "hem"));
    edges.push_back(makeEdge({Segment::line(backHemOuter, backKneeOuter), back.kneeToHip, back.hipToWaist}, allowance, "side seam"));
    edges.push_back(makeEdge({backWaist}, allowance, "waist"));
    edges.push_back(makeEdge({backCentreLine, backCrutch}, allowance, "crotch seam"));
    edges.push_back(makeEdge({back.forkToKnee, Segment::line(backKneeInner, backHemInner)}, allowance, "inside leg"));
    edges[0].endCorner = CornerStyle::MirroredFirst;
    edges[4].endCorner = CornerStyle::MirroredSecond;
    Piece piece("back", std::move(edges));
    piece.name = "Trouser back";
    piece.quantity = 2;
    piece.mirrored = true;
    // The back darts: the first a third of the waist from the side, 10 cm long; the second
    // half-way from it to the centre back, 12 cm long.
    const double length = backWaist.length();
    const double first = length / 3.0;
    piece.darts.push_back(dartAcross(backWaist, first, kDartWidthMm, std::min(100.0, dartDepthLimit)));
    piece.darts.push_back(dartAcross(backWaist, 0.5 * (first + length), kDartWidthMm, std::min(120.0, dartDepthLimit)));
    // The knee notches as far from the hem and from the fork as on the front.
    piece.notches.push_back({1, (frontKneeOuter - frontHemOuter).norm(), NotchKind::Slit});
    piece.notches.push_back({4, front.forkToKnee.length(), NotchKind::Slit});
    piece.grainline = Grainline{b({0.0, yKnee}), b({0.0, yHip})};
    piece.internalLines.push_back({"hip line", {Segment::line({*xSeamAtHip, yHip}, backHipPoint)}});
    piece.internalLines.push_back({"knee line", {Segment::line(backKneeInner, backKneeOuter)}});
    piece.labels.push_back({"Trouser back: cut 2, a pair", b({0.0, 0.5 * (yHip + yKnee)}), 0.0});
    pattern.pieces.push_back(std::move(piece));
  }

  pattern.seams.push_back({"side seam", {"front", 1, false}, {"back", 1, false}});
  pattern.seams.push_back({"inside leg seam", {"front", 4, false}, {"back", 4, false}});
  return pattern;
}

}  // namespace sartor::geom::pattern::drafting
