// The legs and the crotch of a standing body, after the rules of MEASUREMENTS.md: the right
// ankle's level, and the two surface lengths of the lower body taken from the sweep's
// horizontal levels (no further pass over the mesh): the side of the right leg and the
// midline through the crotch, each spanned like a tape.
#include "lower_body.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sartor/geom/convex_envelope.hpp"
#include "sartor/geom/convex_hull_2d.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/girth.hpp"

namespace sartor::geom {
namespace {

constexpr int kRight = -1;
// Half the width of a tape (mm): across the buttock cleft it lies on the cheeks this far from
// the midline, not in the cleft.
constexpr double kCheekBand = 30.0;
// Going up a thigh, its girth grows about 0.7 mm per mm of height (GarmentCode bodies,
// MakeHuman); above the gluteal fold, where the section turns into the buttock and the crotch,
// faster than this.
constexpr double kFoldGrowth = 1.0;

// Where the loop (x, z) crosses the line through `origin` along `along` (unit): the
// positions t along the line.
std::vector<double> crossings(const std::vector<Eigen::Vector2d>& loop, const Eigen::Vector2d& origin, const Eigen::Vector2d& along) {
  const Eigen::Vector2d normal(-along.y(), along.x());
  std::vector<double> ts;
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = loop[i];
    const Eigen::Vector2d& b = loop[(i + 1) % n];
    const double sa = normal.dot(a - origin), sb = normal.dot(b - origin);
    if ((sa < 0.0) == (sb < 0.0) || sa == sb) continue;
    const Eigen::Vector2d p = a + (sa / (sa - sb)) * (b - a);
    ts.push_back(along.dot(p - origin));
  }
  return ts;
}

// The sweep's levels between heights lo and hi, put at the same heights above the soles as
// on a clean body: the sweep counts its levels from the lowest vertex, which on a noisy scan
// lies floorLift (2-3 mm) below the soles, and what is interpolated between levels near a
// step of the sections (the thigh's own loop giving way to the trunk's at the crotch) moved
// with them (under 1 mm of noise the gluteal fold by 2.7 mm and the thigh girth by 5 mm on the
// mannequin grid's small man). On a clean mesh (no lift) the sweep's own levels.
struct LevelsAboveSoles {
  std::vector<Level> cut;  // the levels cut again, lifted
  std::vector<const Level*> levels;
};
LevelsAboveSoles levelsAboveSoles(const BodyInputs& body, const BodyRecord& record, double lo, double hi) {
  LevelsAboveSoles out;
  const double lift = record.floorLift;
  for (const Level& level : body.sweep.levels()) {
    if (level.y + lift < lo || level.y + lift > hi) continue;
    if (lift > 0.0) {
      out.cut.push_back(body.sweep.levelAt(level.y + lift));
    } else {
      out.levels.push_back(&level);
    }
  }
  for (const Level& level : out.cut) out.levels.push_back(&level);
  return out;
}

// outside_leg_length: from the right side waist point down the side of the body to the
// floor. The body's right side as seen from the front: each level's outermost point of the
// trunk (above the crotch) or the right leg (below it); the tape spans that outline on the
// outside, over the hip, and ends on the floor under the lowest level.
void outsideLegLength(const BodyInputs& body, BodyRecord& record) {
  const std::string key = "outside_leg_length";
  const auto waist = record.at("waist_side_right"), crotch = record.at("crotch");
  if (!waist) return record.cannot(key, "needs the right side waist point");
  if (!crotch) return record.cannot(key, "needs the crotch to tell the trunk from the legs: " + record.whyMissing("crotch"));
  std::vector<Eigen::Vector2d> profile{{-waist->x(), waist->y()}};  // (outwards, up)
  size_t levels = 0, missed = 0;
  std::optional<Eigen::Vector2d> leg;  // the right leg's x range on the level above
  for (auto it = body.sweep.levels().rbegin(); it != body.sweep.levels().rend(); ++it) {
    const Level& level = *it;
    if (level.y >= waist->y()) continue;
    ++levels;
    // Below the crotch the right leg, followed down from level to level (a leg set wide
    // apart lies further out than BodySweep::leg looks).
    std::optional<size_t> loop;
    if (level.y > crotch->y()) {
      loop = body.sweep.trunk(level);
    } else if (!leg) {
      loop = body.sweep.leg(level, kRight);
    } else {
      for (size_t i = 0; i < level.loops.size(); ++i) {
        const LoopInfo& l = level.loops[i];
        const bool overlaps = l.min.x() < leg->y() && l.max.x() > leg->x();
        if (!l.spansMidline() && l.centroid.x() < 0.0 && overlaps && (!loop || l.area > level.loops[*loop].area)) loop = i;
      }
    }
    if (!loop) {
      ++missed;
      continue;
    }
    if (level.y <= crotch->y()) leg = Eigen::Vector2d(level.loops[*loop].min.x(), level.loops[*loop].max.x());
    profile.emplace_back(-level.loops[*loop].min.x(), level.y);
  }
  if (profile.size() < 3 || missed * 10 > levels || profile.back().y() > 0.05 * body.stature) {
    return record.cannot(key, "the right side is missing at " + std::to_string(missed) + " of " + std::to_string(levels) +
                                  " levels between the waist and the floor (holes in the mesh, or no right leg down to the floor)");
  }
  // Down to the floor that the heights are measured from (the soles' smoothed height, not a
  // noisy scan's lowest vertex 2-3 mm below it), hanging straight from the foot's outermost
  // point below the ankle: not round the sole's rounded edge, whose outline a level a few mm
  // lower (a noisy scan's lowest vertex puts every level 2-3 mm lower on the body) drew
  // 5-10 mm further in, which added up to 6 mm to the length under 1 mm of noise.
  const auto ankle = record.at("ankle_right");
  const double footTop = ankle ? ankle->y() : 0.045 * body.stature;
  double foot = profile.back().x();
  for (const auto& p : profile) {
    if (p.y() < footTop) foot = std::max(foot, p.x());
  }
  profile.emplace_back(foot, std::min(record.floorLift, profile.back().y()));
  record.put(key, tautLength(profile), {"waist_side_right"});
}

// total_crotch_length: from the front waist on the midline down through the crotch and up to
// the back waist. The midline (x = 0) profile of each level's trunk between the waist and the
// crotch, the crotch's underside from a cut of the midline plane near the crotch point; at the
// back, above the hip level, the tape lies on the buttock cheeks (the rearmost trunk point
// within kCheekBand of the midline), not in the cleft. The tape spans hollows (the belly's,
// the small of the back).
void totalCrotchLength(const BodyInputs& body, BodyRecord& record) {
  const std::string key = "total_crotch_length";
  const auto waist = record.at("waist_side_right"), crotch = record.at("crotch"), hip = record.at("hip_back");
  if (!waist) return record.cannot(key, "needs the waist level");
  if (!crotch) return record.cannot(key, "needs the crotch: " + record.whyMissing("crotch"));
  std::vector<Eigen::Vector2d> front, back;  // (z, y), from the waist down
  size_t levels = 0, missed = 0;
  // The waist's own level (it may lie between the sweep's), then the sweep's levels below it.
  const Level waistLevel = body.sweep.levelAt(waist->y());
  std::vector<const Level*> down{&waistLevel};
  for (auto it = body.sweep.levels().rbegin(); it != body.sweep.levels().rend(); ++it) {
    if (it->y < waist->y() - 0.5 && it->y > crotch->y()) down.push_back(&*it);
  }
  for (const Level* at : down) {
    const Level& level = *at;
    ++levels;
    const auto t = body.sweep.trunk(level);
    if (!t) {
      ++missed;
      continue;
    }
    const LoopInfo& loop = level.loops[*t];
    // The line x = 0 in (x, z): t along it is z.
    const auto zs = crossings(loop.points, Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitY());
    if (zs.size() < 2) {
      ++missed;
      continue;
    }
    double f = *std::max_element(zs.begin(), zs.end()), b = *std::min_element(zs.begin(), zs.end());
    if (hip && level.y >= hip->y()) {
      for (const auto& p : loop.points) {
        if (std::abs(p.x()) < kCheekBand) b = std::min(b, p.y());
      }
    }
    front.emplace_back(f, level.y);
    back.emplace_back(b, level.y);
  }
  if (front.empty() || std::abs(front.front().y() - waist->y()) > 1.0 || missed * 10 > levels) {
    return record.cannot(key, "the midline of the trunk is missing at " + std::to_string(missed) + " of " + std::to_string(levels) +
                                  " levels between the waist and the crotch (holes in the mesh)");
  }
  // The underside between the lowest level and the crotch point: the midline plane cut near
  // the crotch (a few grid cells); where a hole takes it away, straight through the point.
  const double lowest = front.back().y();
  std::vector<Eigen::Vector2d> under;
  const Eigen::Vector3d centre(0.0, crotch->y(), 0.5 * (front.back().x() + back.back().x()));
  const double radius = 0.5 * (front.back().x() - back.back().x()) + 20.0;
  const Section cut = body.sweep.slicer().sectionNear(Plane(centre, Eigen::Vector3d::UnitX()), centre, radius);
  for (const SectionContour& c : cut.contours) {
    for (const auto& p : c.points) {
      if (p.y() < lowest && p.y() > crotch->y() - 2.0 && p.z() < front.back().x() + 1.0 && p.z() > back.back().x() - 1.0) {
        under.emplace_back(p.z(), p.y());
      }
    }
  }
  if (under.empty()) under.emplace_back(crotch->z(), crotch->y());
  std::sort(under.begin(), under.end(), [](const auto& a, const auto& b) { return a.x() > b.x(); });  // front to back

  std::vector<Eigen::Vector2d> profile = front;
  profile.insert(profile.end(), under.begin(), under.end());
  profile.insert(profile.end(), back.rbegin(), back.rend());
  // In (z, y) the profile runs down the front (+z), back along the underside and up the
  // back: clockwise, its outside to the left of the way it goes.
  record.put(key, tautLength(profile), {"waist_side_right", "crotch"});
}

}  // namespace

double tautLength(const std::vector<Eigen::Vector2d>& profile) {
  // The outside is to the left of travel: the tape turns only one way (clockwise, right
  // turns); a left turn means a hollow, which the tape spans.
  std::vector<Eigen::Vector2d> tape;
  for (const auto& p : profile) {
    while (tape.size() >= 2) {
      const Eigen::Vector2d a = tape[tape.size() - 1] - tape[tape.size() - 2], b = p - tape[tape.size() - 1];
      if (a.x() * b.y() - a.y() * b.x() < 0.0) break;  // a right turn: keep
      tape.pop_back();
    }
    if (tape.empty() || (p - tape.back()).norm() > 0.0) tape.push_back(p);
  }
  double length = 0.0;
  for (size_t i = 1; i < tape.size(); ++i) length += (tape[i] - tape[i - 1]).norm();
  return length;
}

void findLowerBodyLandmarks(const BodyInputs& body, BodyRecord& record) {
  // The right ankle: the least girth of the whole (not bridged) right-leg loops, by the raw
  // convex hull; on a noisy scan by the girth method's fitted curve (the tape that ankle_girth
  // takes there: the hull of a noisy loop rides the noise, by 10-150 mm on the mannequin grid,
  // and its least level wandered by up to 22 mm under 1 mm of noise), at the same heights above
  // the soles as on a clean body. Between the levels, the vertex of the girths' parabola within
  // ±20 mm: the leg is within 0.5 mm of its least girth over 10-15 mm, and noise moved the least
  // level from one end of that to the other.
  constexpr double kWindow = 20.0;  // mm
  const LevelsAboveSoles band = levelsAboveSoles(body, record, 0.045 * body.stature, 0.10 * body.stature);
  std::vector<std::pair<double, double>> girths;  // (y, girth)
  size_t least = 0;
  for (const Level* level : band.levels) {
    const auto leg = body.sweep.leg(*level, kRight);
    if (!leg || level->loops[*leg].bridged) continue;
    const LoopInfo& loop = level->loops[*leg];
    girths.emplace_back(level->y, record.noisy ? measureGirth(level->section.contours[loop.contour], level->section.plane, body.girth).convexLength
                                               : convexEnvelope(loop.points).length);
    if (girths.back().second < girths[least].second) least = girths.size() - 1;
  }
  if (girths.empty()) return record.missing("ankle_right", "no whole right-leg section between 0.045 and 0.10 of the height");
  const double y = leastOfParabola(girths, girths[least].first, kWindow);
  const Level level = body.sweep.levelAt(y);
  const auto leg = body.sweep.leg(level, kRight);
  if (!leg) return record.missing("ankle_right", "no right leg at the least girth's level");
  record.found("ankle_right", {level.loops[*leg].min.x(), y, level.loops[*leg].centroid.y()}, 0.5);
}

// The tape round a thigh's points (its own loop, or the right half of a merged one), in
// loop order. The hull of the raw points rides a scan's noise (+5-10 mm under 1 mm of noise
// on the mannequin grid's thighs); where the points are noisy the girth method's
// least-squares curve smooths them first, as for the other girths.
double thighTape(const std::vector<Eigen::Vector2d>& points, const GirthOptions& options) {
  const double hull = closedPolygonLength(convexHull2d(points));
  if (points.size() < 16) return hull;
  std::vector<Eigen::Vector2d> q = orderByAngle(points);
  double twice = 0.0;
  for (size_t i = 0; i < q.size(); ++i) twice += q[i].x() * q[(i + 1) % q.size()].y() - q[(i + 1) % q.size()].x() * q[i].y();
  if (twice < 0.0) std::reverse(q.begin(), q.end());
  const Girth g = measureGirth2d(q, options);
  return g.fit == GirthFit::Approximation ? g.convexLength : hull;
}

void measureThighGirth(const BodyInputs& body, BodyRecord& record) {
  const auto crotch = record.at("crotch");
  if (!crotch) {
    record.missing("gluteal_fold_right", "needs the crotch");
    return record.cannot("thigh_girth", "needs the crotch to find the legs: " + record.whyMissing("crotch"));
  }
  // The right thigh's tape girth at each level from well below the crotch to a little above
  // it: round the right leg's loop, or, where the thighs touch and their loops have merged,
  // round the right half of the merged loop (the tape passes between the thighs).
  std::vector<double> ys, gs;
  std::vector<Eigen::Vector2d> backs;  // the back of the right thigh at each level (x, z)
  std::vector<bool> apart;             // the right leg's own loop at that level (not merged)
  const LevelsAboveSoles band = levelsAboveSoles(body, record, crotch->y() - 0.08 * body.stature, crotch->y() + 0.02 * body.stature);
  for (const Level* at : band.levels) {
    const Level& level = *at;
    // Where a hole cuts the thigh (a depth camera does not see between the thighs), its
    // border is taken for the body's edge, as a tape spans it: a bridged loop counts as it
    // is; below the crotch, a loop that spans the midline only because the bridge joins the
    // thighs across the hole is two legs, the right one its points at x < 0. (Leaving the
    // bridged loops out hid the levels round the crotch, and the fold, 12 mm away.)
    std::vector<Eigen::Vector2d> points;
    auto leg = body.sweep.leg(level, kRight);
    // (Not a fragment: noise near the crotch can leave a small loop of its own, 102 mm round,
    // taken for the leg where the thigh has already merged with the trunk.)
    if (leg && !gs.empty() && closedPolygonLength(convexHull2d(level.loops[*leg].points)) < 0.5 * gs.back()) leg.reset();
    const auto t = leg ? std::nullopt : body.sweep.trunk(level);
    const bool joinedByHole = t && level.loops[*t].bridged && level.y < crotch->y();
    std::optional<double> ownCentre;  // x of the leg's own loop's centroid
    if (leg) {
      points = level.loops[*leg].points;
      ownCentre = level.loops[*leg].centroid.x();
    } else if (t) {
      for (const auto& p : level.loops[*t].points) {
        if (p.x() < 0.0) points.push_back(p);
      }
      if (!joinedByHole) {
        for (const double z : crossings(level.loops[*t].points, Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitY())) points.emplace_back(0.0, z);
      }
    }
    if (points.size() < 3) continue;
    ys.push_back(level.y);
    gs.push_back(leg ? thighTape(points, body.girth) : closedPolygonLength(convexHull2d(points)));
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(), back = points.front();
    for (const auto& p : points) centre += p / static_cast<double>(points.size()), back = p.y() < back.y() ? p : back;
    // (Across, the leg's own loop's area centroid: the mean of its points follows where the
    // level crosses the mesh's rows, 10 mm off on the small man's thigh under noise.)
    backs.emplace_back(ownCentre.value_or(centre.x()), back.y());
    apart.push_back(leg.has_value());
  }
  if (const auto fold = record.pinnedAt("gluteal_fold_right")) {
    // Placed by hand: the girth at its level, between the levels round it.
    for (size_t i = 0; i + 1 < ys.size(); ++i) {
      if (ys[i] <= fold->y() && fold->y() <= ys[i + 1]) {
        const double t = ys[i + 1] > ys[i] ? (fold->y() - ys[i]) / (ys[i + 1] - ys[i]) : 0.0;
        return record.put("thigh_girth", gs[i] + t * (gs[i + 1] - gs[i]), {"crotch", "gluteal_fold_right"});
      }
    }
    return record.cannot("thigh_girth", "the gluteal fold placed by hand is outside the thigh's levels (0.08 of the height below the crotch to 0.02 above)");
  }
  const double spacing = body.sweep.levels().size() > 1 ? body.sweep.levels()[1].y - body.sweep.levels()[0].y : 5.0;
  // The growth over two level spacings (noise in one level's girth moves it little). Going
  // down from above the crotch it falls from the crotch's to a thigh's taper; the fold is
  // where it first drops to kFoldGrowth, between levels linearly; the girth there.
  // A fold is a taper that holds: the growth at the level below too is a taper's (where the
  // thighs part from the trunk's loop, the growth can dip to a taper's for one level above
  // the parting, and a fold there jumped by 45 mm of girth as it came and went).
  const auto growthAt = [&](size_t i) { return (gs[i + 1] - gs[i - 1]) / (ys[i + 1] - ys[i - 1]); };
  std::optional<double> previous;
  for (size_t i = ys.size() - 1; i-- > 1;) {
    const double growth = growthAt(i);
    if (growth <= kFoldGrowth && (i < 2 || growthAt(i - 1) <= kFoldGrowth)) {
      if (!previous) break;
      const double s = (*previous - kFoldGrowth) / (*previous - growth);  // from level i + 1 down to level i
      // Where a hole hides the levels above i + 1 (a depth camera does not see between the
      // thighs), the growth there is not known: the last whole level's girth.
      const bool hidden = i + 2 < ys.size() && ys[i + 2] - ys[i + 1] > 1.5 * spacing;
      const double t = hidden ? 0.0 : s;
      // The fold's level, on the back of the thigh; across, at the middle of the thigh's own
      // loop at the nearest level below where it is apart (the right half of a merged loop
      // has its middle towards the body's midline, and noise merges thighs near each other).
      Eigen::Vector2d b = backs[i + 1] + t * (backs[i] - backs[i + 1]);
      for (size_t j = i + 1; j-- > 0;) {
        if (apart[j]) {
          b.x() = backs[j].x();
          break;
        }
      }
      record.found("gluteal_fold_right", {b.x(), ys[i + 1] + t * (ys[i] - ys[i + 1]), b.y()}, 0.5);
      record.put("thigh_girth", gs[i + 1] + t * (gs[i] - gs[i + 1]), {"crotch", "gluteal_fold_right"});
      return;
    }
    previous = growth;
  }
  record.missing("gluteal_fold_right", "the right leg's girth never turns from a thigh's taper below the crotch");
  record.cannot("thigh_girth", "no gluteal fold on the right leg below the crotch (the leg's girth never turns from a thigh's taper)");
}

void requireLegs(const BodyInputs& body, const BodyRecord& record) {
  if (record.at("crotch")) return;
  for (const Level& level : body.sweep.levels()) {
    if (level.loops.empty()) continue;
    // The lowest level with any part of the body: a standing body's feet, two loops apart
    // from the midline (or, feet together, one narrow loop).
    const auto t = body.sweep.trunk(level);
    if (t && level.loops[*t].max.x() - level.loops[*t].min.x() > 0.15 * body.stature) {
      std::ostringstream s;
      s.precision(0);
      s << std::fixed << "body measurement: no legs: the lowest section of the mesh, " << level.y << " mm above its bottom, is one piece "
        << level.loops[*t].max.x() - level.loops[*t].min.x()
        << " mm wide across the midline, and no crotch was found (a partial scan that stops above the legs, a seated body, or not a body)";
      throw InvalidInput(s.str());
    }
    return;
  }
}

void measureLowerBody(const BodyInputs& body, BodyRecord& record) {
  outsideLegLength(body, record);
  totalCrotchLength(body, record);
}

}  // namespace sartor::geom
