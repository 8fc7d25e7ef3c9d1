// The close-fitting bodice block after Winifred Aldrich, "Metric Pattern Cutting for Women's
// Wear" (the close-fitting bodice block), drafted to the waist with the waist shaped by darts
// and the side seams. Aldrich drafts the back and the front as one, the back on the left: the
// points below carry her numbers (0–1, 1–2, ...). Here y runs up from the waist line, x to
// the right from the centre back; the front piece is then moved clear of the back.
#include <algorithm>
#include <cmath>

#include "blocks.hpp"

namespace sartor::geom::pattern::drafting {
namespace {

// The gap left between the back and the front piece (mm).
constexpr double kPieceGapMm = 60.0;

}  // namespace

BodiceDraft draftBodice(DraftInputs& in) {
  const Block block = in.block();
  const double allowance = in.options().seamAllowanceMm;
  const double bust = in.mm("bust_girth");
  const double waist = in.mm("waist_girth");
  const double neck = in.mm("neck_base_girth") + in.ease("neck_base_girth");
  const double napeToWaist = in.mm("back_neck_to_waist");
  const double backWidth = in.mm("across_back_width");
  const double chest = in.mm("across_front_width");
  const double shoulder = in.mm("shoulder_length");
  const double halfBust = (bust + in.ease("bust_girth")) / 2.0;
  const double halfWaist = (waist + in.ease("waist_girth")) / 2.0;

  // Aldrich's size table gives the armscye depth (nape to the armpit line) and the bust dart
  // as table values, not body measurements: 21 cm and 7 cm for her size 12 (bust 88 cm).
  // Sartor grades them from the bust: the armscye depth as bust/8 + 10 cm (0.5 cm per 4 cm of
  // bust), the dart in proportion to the bust.
  const double armscyeDepth = bust / 8.0 + 100.0;
  const double dart = 70.0 * bust / 880.0;
  in.derived("armscye_depth", armscyeDepth);
  in.derived("bust_dart", dart);

  // Square both ways from 0, the top corner of the block at the centre back.
  // 0–1 1.5 cm: the back neck point.
  const double yTop = napeToWaist + 15.0;
  const V p1(0.0, napeToWaist);
  // 1–2 armscye depth plus 0.5 cm; square across: the bust line.
  const double y2 = napeToWaist - (armscyeDepth + 5.0);
  // 1–3 nape to waist; square across: the waist line, y = 0.
  if (y2 < 80.0) {
    impossible(block, "the back neck to waist length (" + mmText(napeToWaist) + ") is too short for the armscye depth (" +
                          mmText(armscyeDepth) + ", from the bust girth)");
  }
  // 2–3 half bust plus 5 cm (the bust ease, here given by the option): the front line; square
  // up to 4. 3–4 is the measurement 0–2; for larger sizes Aldrich raises 4 by 0.3 cm a size
  // above size 14 (bust 92 cm).
  const double xFront = halfBust;
  const double yTopFront = yTop + 0.075 * std::max(0.0, bust - 920.0);

  // The back.
  // 0–9 one-fifth neck size minus 0.2 cm: the back side neck point; draw the back neck 1–9.
  const V p9(neck / 5.0 - 2.0, yTop);
  // 1–10 one-fifth armscye depth minus 0.7 cm; square out: the back shoulder level.
  const double y10 = napeToWaist - (armscyeDepth / 5.0 - 7.0);
  // 9–11 the shoulder length plus 1 cm (the back shoulder dart), to the line from 10.
  const V p11 = onLevelAtDistance(block, p9, shoulder + 10.0, y10, true, "the back shoulder (9–11)");
  const V shoulderBack = direction(p9, p11);
  // 12 the middle of 9–11: a dart 1 cm wide and 5 cm long, its legs either side of 12.
  const V p12 = 0.5 * (p9 + p11);
  const V backDartApex = p12 + 50.0 * right(shoulderBack);
  // 2–14 half the back width plus 0.5 cm; square up to 15 on the shoulder level; 16 the
  // middle of 14–15, where the back armhole meets the back width line.
  const V p14(backWidth / 2.0 + 5.0, y2);
  const V p16(p14.x(), 0.5 * (y2 + y10));
  // 17 the middle of 2–14: the back waist dart's line.
  const double x17 = 0.5 * p14.x();

  // The front.
  // 4–20 one-fifth neck size minus 0.7 cm: the front side neck point; 4–21 one-fifth neck
  // size minus 0.2 cm: the front neck point; draw the front neck 20–21.
  const V p20(xFront - (neck / 5.0 - 7.0), yTopFront);
  const V p21(xFront, yTopFront - (neck / 5.0 - 2.0));
  // 3–22 half the chest plus half the dart; square up.
  const V p22(xFront - (chest + dart) / 2.0, y2);
  if (!(p14.x() < p22.x())) {
    impossible(block, "the across back width (" + mmText(backWidth) + ") and the across front width (" + mmText(chest) +
                          ") with the bust dart (" + mmText(dart) + ") do not fit in half the bust with its ease (" +
                          mmText(halfBust) + ")");
  }
  // 23 the middle of 3–22; 23–26 2.5 cm down: the bust point.
  const V p23(0.5 * (p22.x() + xFront), y2);
  const V p26 = p23 - V(0.0, 25.0);
  // 20–27 the dart; join 26 to 20 and 27: the bust dart at the neck end of the shoulder.
  const V p27(p20.x() - dart, yTopFront);
  // 11–28 1.5 cm down; square across: the front shoulder level.
  const double y28 = y10 - 15.0;
  // 27–30 the shoulder length, to the line from 28.
  const V p30 = onLevelAtDistance(block, p27, shoulder, y28, false, "the front shoulder (27–30)");
  const V shoulderFront = direction(p27, p30);
  // 22–31 one third of the height from 22 to the front neck line: the front armhole's guide.
  const V p31(p22.x(), y2 + (p21.y() - y2) / 3.0);
  // 32 the middle of 14–22: the side seam, square down to the waist.
  const V p32(0.5 * (p14.x() + p22.x()), y2);
  // The armhole passes these distances from 14 and from 22 on the bisectors of their corners
  // (Aldrich's values by size: 2.5 and 2 cm for sizes 8–14, 3 and 2.5 cm for 16–20, 3.5 and
  // 3 cm above; here by the bust, 4 cm a size, size 14 at 92 cm).
  const double d14 = bust <= 920.0 ? 25.0 : bust <= 1040.0 ? 30.0 : 35.0;
  const double d22 = d14 - 5.0;
  const V diagonal = V(1.0, 1.0).normalized();

  // (The front shoulder point may lie beyond the side seam's line: the bust dart is open.)
  if (!(p11.x() < p32.x())) {
    impossible(block, "the back shoulder point lies past the underarm: the shoulder length (" + mmText(shoulder) +
                          ") is too long for the across back width (" + mmText(backWidth) + ")");
  }

  // The waist shaping, Sartor's (Aldrich's close-fitting block runs straight down to the hip
  // line; its waist shaping is a step of its own). The block is half the bust wide at the
  // waist; what is more than half the waist with its ease is taken out in the side seam, 15 %
  // on each side of it, and in a waist dart on the back's dart line 17 and on the front's
  // bust-point line 23, 35 % each.
  const double suppression = halfBust - halfWaist;
  if (suppression < 0.0) {
    impossible(block, "half the waist with its ease (" + mmText(halfWaist) + ") is larger than half the bust with its ease (" +
                          mmText(halfBust) + ")");
  }
  const double side = 0.15 * suppression;
  const double backWaistDart = 0.35 * suppression;
  const double frontWaistDart = 0.35 * suppression;
  const double xSideBack = p32.x() - side;
  const double xSideFront = p32.x() + side;
  if (x17 + backWaistDart / 2.0 >= xSideBack - 10.0 || p23.x() - frontWaistDart / 2.0 <= xSideFront + 10.0) {
    impossible(block, "the waist (" + mmText(halfWaist) + " on the half pattern) is too small for the bust (" +
                          mmText(halfBust) + "): its darts would overlap the side seams");
  }
  // The side seam runs straight down from the underarm to the bust point's level, then to the
  // shaped waist; the back dart ends at the bust line, the front dart 2.5 cm below the bust point.
  const double yBustPoint = p26.y();
  in.derived("bust_line_height_above_waist", y2);
  in.derived("waist_suppression_half", suppression);

  BodiceDraft draft;
  const double sqrtHalf = std::sqrt(0.5);

  // Back: the waist, the side seam, the armhole, the shoulder, the neck, the centre back.
  {
    const CurveThrough armhole = curveThrough({p32, p14 + d14 * diagonal, p16, p11}, V(-1.0, 0.0),
                                              left(shoulderBack), true);
    // The back neck leaves 9 square to the shoulder and meets the centre back square to it.
    const V down = right(shoulderBack);
    V corner = p9 + ((p9.y() - p1.y()) / -down.y()) * down;
    corner.x() = std::clamp(corner.x(), 0.3 * p9.x(), p9.x());
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line({0.0, 0.0}, {xSideBack, 0.0})}, allowance, "waist"));
    edges.push_back(makeEdge({Segment::line({xSideBack, 0.0}, {p32.x(), yBustPoint}), Segment::line({p32.x(), yBustPoint}, p32)},
                             allowance, "side seam"));
    edges.push_back(makeEdge({armhole.segment}, allowance, "armhole"));
    edges.push_back(makeEdge({Segment::line(p11, p9)}, allowance, "shoulder"));
    edges.push_back(makeEdge({conicArc(p9, corner, p1, sqrtHalf)}, allowance, "neckline"));
    edges.push_back(foldEdge(p1, {0.0, 0.0}, "centre back"));
    Piece back("back", std::move(edges));
    back.name = "Bodice back";
    back.darts.push_back({p12 + 5.0 * shoulderBack, p12 - 5.0 * shoulderBack, backDartApex});
    back.darts.push_back({{x17 - backWaistDart / 2.0, 0.0}, {x17 + backWaistDart / 2.0, 0.0}, {x17, y2}});
    draft.backArmholeEdge = 2;
    draft.backNotchFromUnderarmMm = armhole.lengthToPoint[2];
    back.notches.push_back({2, draft.backNotchFromUnderarmMm, NotchKind::DoubleSlit});
    back.notches.push_back({1, back.edge(1).segments[0].length(), NotchKind::Slit});
    back.grainline = Grainline{{40.0, 40.0}, {40.0, p1.y() - 40.0}};
    back.labels.push_back({"Bodice back: cut 1 on the fold", {0.5 * (x17 + p32.x()), 0.5 * y2}, 0.0});
    draft.pieces.push_back(std::move(back));
  }

  // Front: the waist, the centre front, the neck, the bust dart's opening, the shoulder, the
  // armhole, the side seam.
  {
    const V shift(kPieceGapMm, 0.0);
    const auto f = [&](const V& p) -> V { return p + shift; };
    const CurveThrough armhole = curveThrough({f(p30), f(p31), f(p22 + d22 * V(-diagonal.x(), diagonal.y())), f(p32)},
                                              left(shoulderFront), V(-1.0, 0.0), true);
    std::vector<Edge> edges;
    edges.push_back(makeEdge({Segment::line(f({xSideFront, 0.0}), f({xFront, 0.0}))}, allowance, "waist"));
    edges.push_back(foldEdge(f({xFront, 0.0}), f(p21), "centre front"));
    edges.push_back(makeEdge({conicArc(f(p21), f({p20.x(), p21.y()}), f(p20), sqrtHalf)}, allowance, "neckline"));
    edges.push_back(makeEdge({Segment::line(f(p20), f(p27))}, allowance, "bust dart"));
    edges.push_back(makeEdge({Segment::line(f(p27), f(p30))}, allowance, "shoulder"));
    edges.push_back(makeEdge({armhole.segment}, allowance, "armhole"));
    edges.push_back(makeEdge({Segment::line(f(p32), f({p32.x(), yBustPoint})), Segment::line(f({p32.x(), yBustPoint}), f({xSideFront, 0.0}))},
                             allowance, "side seam"));
    Piece front("front", std::move(edges));
    front.name = "Bodice front";
    front.darts.push_back({f(p20), f(p27), f(p26)});
    front.darts.push_back({f({p23.x() - frontWaistDart / 2.0, 0.0}), f({p23.x() + frontWaistDart / 2.0, 0.0}),
                           f({p23.x(), yBustPoint - 25.0})});
    draft.frontArmholeEdge = 5;
    draft.frontNotchFromUnderarmMm = armhole.segment.length() - armhole.lengthToPoint[1];
    front.notches.push_back({5, armhole.lengthToPoint[1], NotchKind::Slit});
    front.notches.push_back({6, front.edge(6).segments[0].length(), NotchKind::Slit});
    front.grainline = Grainline{f({xFront - 40.0, 40.0}), f({xFront - 40.0, p21.y() - 40.0})};
    front.labels.push_back({"Bodice front: cut 1 on the fold", f({0.5 * (p23.x() + p32.x()), 0.5 * y2}), 0.0});
    draft.rightmostX = xFront + kPieceGapMm;
    draft.pieces.push_back(std::move(front));
  }

  // The side seams sewn from the waist up; the shoulders from the armhole to the neck (the
  // back's 1 cm more is its dart).
  draft.seams.push_back({"side seam", {"back", 1, false}, {"front", 6, true}});
  draft.seams.push_back({"shoulder seam", {"back", 3, false}, {"front", 4, true}});
  return draft;
}

Pattern draftBodicePattern(DraftInputs& in) {
  BodiceDraft draft = draftBodice(in);
  Pattern pattern;
  pattern.name = "Bodice block";
  pattern.pieces = std::move(draft.pieces);
  pattern.seams = std::move(draft.seams);
  return pattern;
}

}  // namespace sartor::geom::pattern::drafting
