// The straight skirt block after Winifred Aldrich, "Metric Pattern Cutting for Women's Wear"
// (the skirt block): the back and the front drafted side by side on the hip line, the back's
// waist shaped by two darts and the front's by one, the side seams curved from the hip to the
// raised side waist. Here y runs up from the waist line at the centres, x to the right from
// the centre back; the front is moved clear of the back.
#include <algorithm>
#include <cmath>

#include "blocks.hpp"

namespace sartor::geom::pattern::drafting {
namespace {

constexpr double kPieceGapMm = 60.0;
// Aldrich's skirt block: the side waist raised 1.25 cm; the back darts 14 and 13 cm long, the
// front dart 12 cm; and, for her size 12 (waist 68, hip 94 cm), a 2.5 cm front dart out of a
// 14.5 cm suppression on the half pattern (here the front dart's share of it).
constexpr double kSideRiseMm = 12.5;
constexpr double kBackDartLengthsMm[2] = {140.0, 130.0};
constexpr double kFrontDartLengthMm = 120.0;
constexpr double kFrontDartShare = 25.0 / 145.0;

}  // namespace

Pattern draftSkirtPattern(DraftInputs& in) {
  const Block block = in.block();
  const double allowance = in.options().seamAllowanceMm;
  const double hem = in.options().hemAllowanceMm;
  const double waist = in.mm("waist_girth");
  const double hip = in.mm("hip_girth");
  const double waistHeight = in.mm("waist_height");
  const double hipHeight = in.mm("hip_height");
  const double kneeHeight = in.mm("knee_height");
  const double waistEase = in.ease("waist_girth");
  const double hipEase = in.ease("hip_girth");
  const double quarterWaist = (waist + waistEase) / 4.0;

  // Square down from 0 at the centre back waist.
  // 0–1 waist to hip; square across: the hip line.
  const double waistToHip = waistHeight - hipHeight;
  if (!(waistToHip > 60.0)) {
    impossible(block, "the hip height (" + mmText(hipHeight) + ") must be well below the waist height (" +
                          mmText(waistHeight) + ")");
  }
  // 0–2 the skirt length; square across: the hem. The block is drafted to the knee.
  const double length = waistHeight - kneeHeight;
  if (!(length > waistToHip + 50.0)) {
    impossible(block, "the knee height (" + mmText(kneeHeight) + ") must be well below the hip height (" +
                          mmText(hipHeight) + ")");
  }
  in.derived("waist_to_hip", waistToHip);
  in.derived("skirt_length", length);
  const double yHip = -waistToHip;
  const double yHem = -length;

  // 1–3 half the hip plus 1.5 cm (the hip ease, here the option's half); the side seam where
  // the back is a quarter hip plus that ease and the front a quarter hip.
  const double backHip = hip / 4.0 + hipEase / 2.0;
  const double frontHip = hip / 4.0;
  const double suppression = backHip + frontHip - 2.0 * quarterWaist;
  if (suppression < 0.0) {
    impossible(block, "the waist with its ease (" + mmText(4.0 * quarterWaist) + ") is larger than the hip with its ease (" +
                          mmText(hip + hipEase) + "); a straight skirt needs the hip at least as large");
  }
  // The waist: a quarter waist (with its ease) on each piece once its darts are sewn; what the
  // block has more at the waist is taken out in the darts and the side seams. The back's darts
  // take as much more than the front's as the back is wider at the hip, so that the side seams
  // are taken in alike and match.
  double frontDart = kFrontDartShare * suppression;
  double side = std::max(0.0, (suppression - 2.0 * frontDart - hipEase / 2.0) / 2.0);
  frontDart = std::max(0.0, frontHip - quarterWaist - side);
  const double sideFront = frontHip - quarterWaist - frontDart;
  const double sideBack = std::max(0.0, std::min(side, backHip - quarterWaist));
  in.derived("side_seam_suppression", sideBack);

  // The side waist raised 1.25 cm, and the waist curved to the centre, where it is square to
  // the fold; the hip curve leaves the hip line square to it and rises to the side waist.
  const double dartDepthLimit = 0.8 * waistToHip;

  Pattern pattern;
  pattern.name = "Straight skirt block";

  // Back.
  {
    const V sideWaist(backHip - sideBack, kSideRiseMm);
    const V hipPoint(backHip, yHip);
    const Segment waistCurve = conicArc(sideWaist, {0.5 * sideWaist.x(), 0.0}, {0.0, 0.0}, 1.0);
    const Segment hipCurve = conicArc(hipPoint, {backHip, yHip + 0.5 * (kSideRiseMm - yHip)}, sideWaist, 1.0);
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line({0.0, yHem}, {backHip, yHem})}, hem, "hem"));
    edges.push_back(makeEdge({Segment::line({backHip, yHem}, hipPoint), hipCurve}, allowance, "side seam"));
    edges.push_back(makeEdge({waistCurve}, allowance, "waist"));
    edges.push_back(foldEdge({0.0, 0.0}, {0.0, yHem}, "centre back"));
    edges[0].endCorner = CornerStyle::MirroredFirst;
    Piece back("back", std::move(edges));
    back.name = "Skirt back";
    // Two back darts, at a third and two thirds of the waist from the centre back, taking
    // what the waist curve has more than the quarter waist.
    const double curve = waistCurve.length();
    const double dart = (curve - quarterWaist) / 2.0;
    for (int k = 0; k < 2; ++k) {
      const double fromSide = curve * (k == 0 ? 2.0 / 3.0 : 1.0 / 3.0);
      back.darts.push_back(dartAcross(waistCurve, fromSide, dart, std::min(kBackDartLengthsMm[k], dartDepthLimit)));
    }
    in.derived("back_waist_dart", dart);
    back.notches.push_back({1, yHip - yHem, NotchKind::Slit});
    back.grainline = Grainline{{40.0, yHem + 60.0}, {40.0, yHip}};
    back.internalLines.push_back({"hip line", {Segment::line({0.0, yHip}, hipPoint)}});
    back.labels.push_back({"Skirt back: cut 1 on the fold", {0.5 * backHip, 0.5 * (yHip + yHem)}, 0.0});
    pattern.pieces.push_back(std::move(back));
  }

  // Front: the side seam on its left, the centre front on the fold on its right.
  {
    const double x0 = backHip + kPieceGapMm;
    const double xCentre = x0 + frontHip;
    const V sideWaist(x0 + sideFront, kSideRiseMm);
    const V hipPoint(x0, yHip);
    const Segment waistCurve = conicArc({xCentre, 0.0}, {xCentre - 0.5 * (xCentre - sideWaist.x()), 0.0}, sideWaist, 1.0);
    const Segment hipCurve = conicArc(sideWaist, {x0, yHip + 0.5 * (kSideRiseMm - yHip)}, hipPoint, 1.0);
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line({x0, yHem}, {xCentre, yHem})}, hem, "hem"));
    edges.push_back(foldEdge({xCentre, yHem}, {xCentre, 0.0}, "centre front"));
    edges.push_back(makeEdge({waistCurve}, allowance, "waist"));
    edges.push_back(makeEdge({hipCurve, Segment::line(hipPoint, {x0, yHem})}, allowance, "side seam"));
    edges[3].endCorner = CornerStyle::MirroredSecond;
    Piece front("front", std::move(edges));
    front.name = "Skirt front";
    // One front dart, at a third of the waist from the side.
    const double curve = waistCurve.length();
    const double dart = curve - quarterWaist;
    front.darts.push_back(dartAcross(waistCurve, curve * 2.0 / 3.0, dart, std::min(kFrontDartLengthMm, dartDepthLimit)));
    in.derived("front_waist_dart", dart);
    front.notches.push_back({3, hipCurve.length(), NotchKind::Slit});
    front.grainline = Grainline{{xCentre - 40.0, yHem + 60.0}, {xCentre - 40.0, yHip}};
    front.internalLines.push_back({"hip line", {Segment::line(hipPoint, {xCentre, yHip})}});
    front.labels.push_back({"Skirt front: cut 1 on the fold", {x0 + 0.5 * frontHip, 0.5 * (yHip + yHem)}, 0.0});
    pattern.pieces.push_back(std::move(front));
  }

  pattern.seams.push_back({"side seam", {"back", 1, false}, {"front", 3, true}});
  return pattern;
}

}  // namespace sartor::geom::pattern::drafting
