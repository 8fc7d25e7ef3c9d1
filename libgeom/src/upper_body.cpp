// The neck and the right arm of a standing body, after the rules of MEASUREMENTS.md: the
// arm's axis from its sections, girths square to the neck and to the arm.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sartor/geom/convex_envelope.hpp"
#include "upper_body.hpp"

namespace sartor::geom {
namespace {

constexpr int kRight = -1;
// Farther than this from a limb's axis (mm) a cut square to it meets other parts of the body.
constexpr double kLimbRadius = 120.0;
// The neck's levels: raw hulls up to this many times the least, within kNeckReach (mm) of
// the raw narrowest (noise moved it by up to 15 mm; the parabola takes ±15 mm round the
// fitted narrowest), their fitted girths' envelopes over kNeckEnvelopeSamples samples of the
// curve (to choose the level the full count is not needed: the length changes by 0.01 mm).
constexpr double kNeckHulls = 4.0 / 3.0;
constexpr double kNeckReach = 30.0;
constexpr int kNeckEnvelopeSamples = 256;

// The loop of `section` that encloses `point` (a limb's section round its axis, not a finger
// beside it), with its girth in the plane (tape, convex).
std::optional<Girth> girthAround(const Section& section, const Eigen::Vector3d& point, const GirthOptions& options) {
  const Eigen::Vector2d q = section.plane.toPlane(point);
  for (const SectionContour& c : section.contours) {
    if (!c.isLoop() || c.points.size() < 8) continue;
    const auto p = contourInPlane(c, section.plane);
    bool inside = false;  // even-odd rule
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if ((p[i].y() > q.y()) != (p[j].y() > q.y()) && q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x()) {
        inside = !inside;
      }
    }
    if (inside) return measureGirth(c, section.plane, options);
  }
  return std::nullopt;
}

// The right arm's axis: followed down from the armpit, level by level, from each arm loop to
// the one nearest below it (so that the hand is reached and a leg never taken for the arm),
// then a line through their centroids.
struct ArmAxis {
  Eigen::Vector3d top;        // on the axis at the armpit's height
  Eigen::Vector3d direction;  // down the arm
  double length;              // to the last section (the hand's end)
};

std::optional<ArmAxis> rightArmAxis(const BodyInputs& body, const Eigen::Vector3d& armpit) {
  std::vector<Eigen::Vector3d> centres;
  const auto& levels = body.sweep.levels();
  for (size_t k = levels.size(); k-- > 0;) {
    const Level& level = levels[k];
    if (level.y > armpit.y() - 5.0) continue;
    std::optional<Eigen::Vector3d> next;
    for (const LoopInfo& l : level.loops) {
      const Eigen::Vector3d c(l.centroid.x(), level.y, l.centroid.y());
      if (centres.empty()) {
        if (const auto a = body.sweep.arm(level, kRight); a && &level.loops[*a] == &l) next = c;
      } else if ((c - centres.back()).head<1>().norm() < 40.0 && std::abs(c.z() - centres.back().z()) < 40.0 &&
                 (!next || (c - centres.back()).norm() < (*next - centres.back()).norm())) {
        next = c;
      }
    }
    if (!next) {
      if (centres.empty()) continue;
      break;
    }
    centres.push_back(*next);
  }
  if (centres.size() < 10) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& c : centres) mean += c;
  mean /= static_cast<double>(centres.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& c : centres) scatter += (c - mean) * (c - mean).transpose();
  Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  if (d.y() > 0.0) d = -d;  // down the arm
  // The axis point at the armpit's height, and the length to the farthest section.
  const Eigen::Vector3d top = mean + ((armpit.y() - mean.y()) / d.y()) * d;
  double end = 0.0;
  for (const auto& c : centres) end = std::max(end, (c - top).dot(d));
  return ArmAxis{top, d, end};
}

void findArm(const BodyInputs& body, BodyRecord& record) {
  const auto armpit = record.at("armpit_right");
  const auto axis = armpit ? rightArmAxis(body, *armpit) : std::nullopt;
  if (!axis) {
    record.missing("wrist_right", armpit ? "the right arm could not be followed below the armpit" : "needs the right armpit");
    record.missing("elbow_right", armpit ? "the right arm could not be followed below the armpit" : "needs the right armpit");
    return;
  }
  // The wrist: going down the forearm, the smallest section square to the arm before the hand
  // widens it again (further down, the fingers are thinner still).
  // Every 0.5 % of the arm's length (3 mm): a wrist level in coarser steps would move the arm
  // length by as much at once.
  double best = 1e300, at = 0.0;
  for (double t = 0.55; t <= 0.92; t += 0.005) {
    const Eigen::Vector3d p = axis->top + t * axis->length * axis->direction;
    const auto g = girthAround(body.sweep.slicer().sectionNear(Plane(p, axis->direction), p, kLimbRadius), p, body.girth);
    if (!g) continue;
    if (g->convexLength < best) best = g->convexLength, at = t;
    if (g->convexLength > best + 10.0) break;  // the hand
  }
  if (best > 1e299) {
    record.missing("wrist_right", "no section of the forearm");
    record.missing("elbow_right", "no section of the forearm");
    return;
  }
  const Eigen::Vector3d wrist = axis->top + at * axis->length * axis->direction;
  record.found("wrist_right", wrist, 0.5);
  // The elbow at 55 % of the shoulder-to-wrist path (ANSUR II, MEASUREMENTS.md); the armpit
  // lies about a tenth of that path below the shoulder point, so 45 % of armpit-to-wrist.
  record.found("elbow_right", axis->top + 0.45 * (wrist - axis->top), 0.4);
  record.found("arm_top_right", axis->top, 0.4);
}

// A level of the neck: the trunk's loop at one of the sweep's levels between 0.80 and 0.90
// of the height where it is a neck's (its raw hull within a third of the least) near its
// narrowest.
struct NeckLevel {
  double y;
  double girth;            // the tape girth of the loop's fitted curve
  Eigen::Vector2d centre;  // the loop's centroid (x, z)
  double front;            // the fitted curve's largest z
};

// Those levels near the raw narrowest, upwards. The narrowest neck is judged on the fitted
// girths: the raw loop's hull rides a scan's noise, 20-50 mm longer under 1 mm of vertex
// noise and by a different amount at each level, which moved the narrowest level by 10 mm
// (the neck girth +6.8 mm) on the grid's small man.
std::vector<NeckLevel> neckLevels(const BodyInputs& body) {
  const double H = body.stature;
  // The raw hulls first, to fit the curve only to the neck's loops (not the shoulders' and
  // the head's) among the sweep's levels.
  std::vector<std::pair<const Level*, size_t>> loops;  // (level, trunk loop)
  std::vector<double> hulls;
  for (const Level& level : body.sweep.levels()) {
    if (level.y < 0.80 * H || level.y > 0.90 * H) continue;
    if (const auto t = body.sweep.trunk(level)) loops.emplace_back(&level, *t), hulls.push_back(convexEnvelope(level.loops[*t].points).length);
  }
  std::vector<NeckLevel> out;
  if (hulls.empty()) return out;
  const size_t narrowest = static_cast<size_t>(std::min_element(hulls.begin(), hulls.end()) - hulls.begin());
  const double least = hulls[narrowest], near = loops[narrowest].first->y;
  GirthOptions options = body.girth;
  options.envelopeSamples = std::min(options.envelopeSamples, kNeckEnvelopeSamples);
  for (size_t i = 0; i < loops.size(); ++i) {
    if (hulls[i] > kNeckHulls * least || std::abs(loops[i].first->y - near) > kNeckReach) continue;
    const Level& level = *loops[i].first;
    const LoopInfo& loop = level.loops[loops[i].second];
    const Girth g = measureGirth(level.section.contours[loop.contour], level.section.plane, options);
    double front = -1e300;
    for (const auto& c : g.envelope) front = std::max(front, c.y());
    out.push_back({level.y, g.convexLength, loop.centroid, front});
  }
  return out;
}

}  // namespace

void findUpperBodyLandmarks(const BodyInputs& body, BodyRecord& record) {
  findArm(body, record);
}

void measureUpperBody(const BodyInputs& body, BodyRecord& record) {
  // Neck girth: the smallest tape round the neck, over planes tilted ±15° about the x axis
  // through the narrowest horizontal neck section.
  // The narrowest level refined between the sweep's levels (a parabola through the
  // girths within ±15 mm): the neck's girth is flat round its least, and noise moved the
  // narrowest sampled level by up to 10 mm.
  const std::vector<NeckLevel> levels = neckLevels(body);
  double narrowest = 1e300, y0 = 0.0;
  std::vector<std::pair<double, double>> lengths;  // (y, girth)
  for (const NeckLevel& l : levels) {
    lengths.emplace_back(l.y, l.girth);
    if (l.girth < narrowest) narrowest = l.girth, y0 = l.y;
  }
  if (narrowest < 1e299) {
    // (Where the front of the neck was placed by hand, at its level.)
    const auto placed = record.pinnedAt("neck_front");
    const double y = placed ? placed->y() : leastOfParabola(lengths, y0, 15.0);
    // The centre and front between the two levels either side of y.
    size_t k = 0;
    while (k + 2 < levels.size() && levels[k + 1].y < y) ++k;
    const NeckLevel& a = levels[k];
    const NeckLevel& b = levels[std::min(k + 1, levels.size() - 1)];
    const double t = b.y > a.y ? std::clamp((y - a.y) / (b.y - a.y), 0.0, 1.0) : 0.0;
    const Eigen::Vector2d c = a.centre + t * (b.centre - a.centre);
    const Eigen::Vector3d neckCentre(c.x(), y, c.y());
    const double front = a.front + t * (b.front - a.front);
    double best = 1e300;
    for (double degrees = -15.0; degrees <= 15.0; degrees += 5.0) {
      const double tilt = degrees * std::numbers::pi / 180.0;
      const auto g = girthAround(body.sweep.slicer().sectionNear(Plane(neckCentre, {0.0, std::cos(tilt), std::sin(tilt)}), neckCentre, kLimbRadius),
                                neckCentre, body.girth);
      if (g) best = std::min(best, g->convexLength);
    }
    // The level it is taken at, on the front of the neck.
    record.found("neck_front", {neckCentre.x(), neckCentre.y(), front}, 0.6);
    if (best < 1e299) record.put("neck_girth", best, {"neck_front"});
    else record.cannot("neck_girth", "no loop round the neck at its narrowest level, in planes within 15° of level");
  } else {
    record.missing("neck_front", "no neck between 0.80 and 0.90 of the height");
    record.cannot("neck_girth", "no neck between 0.80 and 0.90 of the height");
  }

  // The right arm's girths, square to its axis.
  const auto wrist = record.at("wrist_right"), elbow = record.at("elbow_right"), top = record.at("arm_top_right");
  if (top && wrist && elbow) {
    const Eigen::Vector3d d = (*wrist - *top).normalized();
    const auto square = [&](const Eigen::Vector3d& p) {
      return girthAround(body.sweep.slicer().sectionNear(Plane(p, d), p, kLimbRadius), p, body.girth);
    };
    if (const auto g = square(*wrist)) record.put("wrist_girth", g->convexLength, {"wrist_right"});
    if (const auto g = square(*elbow)) record.put("elbow_girth", g->convexLength, {"elbow_right"});
    // Halfway from the shoulder point to the elbow: 0.45 − 0.275 of the way from the armpit.
    if (const auto g = square(*top + (0.175 / 0.45) * (*elbow - *top))) record.put("upper_arm_girth", g->convexLength, {"elbow_right"});
  }
  for (const char* key : {"wrist_girth", "elbow_girth", "upper_arm_girth"}) {
    if (!record.result.measurements.values.count(key)) record.cannot(key, "needs the right arm's elbow and wrist");
  }

}

}  // namespace sartor::geom
