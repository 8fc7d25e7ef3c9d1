// The shoulders, the neck base and the armpit folds of a standing body, after the rules of
// MEASUREMENTS.md: on each shoulder's top profile in the neck's coronal plane, the side neck
// point in the fillet from the neck into the shoulder and the acromion at the bend down into
// the arm; the front neck point at the bend of the front midline into the neck; the fold
// points at the creases between arm and trunk just above the armpit. Then the measurements
// between them, as a tape lies (convex hulls of sections and profiles). Every cut is local
// (the sweep's levels, MeshSlicer::sectionNear): no pass over the whole mesh.
#include "shoulder_neck.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sartor/geom/convex_envelope.hpp"
#include "sartor/geom/convex_hull_2d.hpp"
#include "sartor/geom/straight_length.hpp"

namespace sartor::geom {
namespace {

constexpr int kLeft = 1;    // x > 0
constexpr int kRight = -1;  // x < 0

std::string side(int s) { return s == kLeft ? "left" : "right"; }

// The sweep's level nearest to height y (no new cut: a horizontal section of the whole mesh
// costs a pass over it), or none when y is outside the sweep.
const Level* nearestLevel(const BodySweep& sweep, double y) {
  const auto& levels = sweep.levels();
  if (levels.empty() || y < levels.front().y || y > levels.back().y) return nullptr;
  const auto it = std::lower_bound(levels.begin(), levels.end(), y, [](const Level& l, double h) { return l.y < h; });
  if (it == levels.end()) return &levels.back();
  if (it != levels.begin() && y - std::prev(it)->y < it->y - y) return &*std::prev(it);
  return &*it;
}

// The parameters t where the line o + t·d (plane frame) crosses the contours of `section`.
std::vector<double> lineCrossings(const std::vector<std::vector<Eigen::Vector2d>>& contours, const std::vector<bool>& closed,
                                  const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  std::vector<double> ts;
  const Eigen::Vector2d n(-d.y(), d.x());
  for (size_t c = 0; c < contours.size(); ++c) {
    const auto& p = contours[c];
    const size_t m = p.size();
    for (size_t i = 0; i + (closed[c] ? 0 : 1) < m; ++i) {
      const Eigen::Vector2d& a = p[i];
      const Eigen::Vector2d& b = p[(i + 1) % m];
      const double sa = n.dot(a - o), sb = n.dot(b - o);
      if ((sa > 0.0) == (sb > 0.0) || sa == sb) continue;
      const Eigen::Vector2d x = a + (sa / (sa - sb)) * (b - a);
      ts.push_back(d.dot(x - o));
    }
  }
  return ts;
}

struct Contours2d {
  std::vector<std::vector<Eigen::Vector2d>> points;
  std::vector<bool> closed;
};
Contours2d inPlane(const Section& section) {
  Contours2d out;
  for (const SectionContour& c : section.contours) {
    out.points.push_back(contourInPlane(c, section.plane));
    out.closed.push_back(c.isLoop());
  }
  return out;
}

// The loop of `section` that encloses `point` (even-odd rule in the plane).
std::optional<size_t> loopAround(const Section& section, const Eigen::Vector3d& point) {
  const Eigen::Vector2d q = section.plane.toPlane(point);
  for (size_t k = 0; k < section.contours.size(); ++k) {
    const SectionContour& c = section.contours[k];
    if (!c.isLoop() || c.points.size() < 8) continue;
    const auto p = contourInPlane(c, section.plane);
    bool inside = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if ((p[i].y() > q.y()) != (p[j].y() > q.y()) && q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x()) {
        inside = !inside;
      }
    }
    if (inside) return k;
  }
  return std::nullopt;
}

// The signed turn (radians, counter-clockwise positive) of a polyline at each point, over
// chords `window` long either side, after resampling it every `spacing` by arc length.
struct Bend {
  Eigen::Vector2d at;
  double turn;
};
std::vector<Bend> bends(const std::vector<Eigen::Vector2d>& polyline, double spacing, double window) {
  std::vector<Eigen::Vector2d> r;
  if (polyline.size() < 2) return {};
  r.push_back(polyline.front());
  double carry = 0.0;
  for (size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i - 1], b = polyline[i];
    const double len = (b - a).norm();
    double s = spacing - carry;
    while (s <= len) {
      r.push_back(a + (s / len) * (b - a));
      s += spacing;
    }
    carry = len - (s - spacing);
  }
  const int w = std::max(1, static_cast<int>(std::lround(window / spacing)));
  std::vector<Bend> out;
  for (int i = w; i + w < static_cast<int>(r.size()); ++i) {
    const Eigen::Vector2d u = r[i] - r[i - w], v = r[i + w] - r[i];
    out.push_back({r[i], std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v))});
  }
  return out;
}

// The middle of the peak of `sign`·turn (the points within 80 % of the extreme, weighted),
// and the extreme turn itself: noise moves a peak's top, not its middle.
std::optional<std::pair<Eigen::Vector2d, double>> peakOf(const std::vector<Bend>& b, int sign) {
  double best = 0.0;
  size_t at = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    if (sign * b[i].turn > best) best = sign * b[i].turn, at = i;
  }
  if (!(best > 0.0)) return std::nullopt;
  // The contiguous run round the extreme.
  size_t lo = at, hi = at;
  while (lo > 0 && sign * b[lo - 1].turn >= 0.8 * best) --lo;
  while (hi + 1 < b.size() && sign * b[hi + 1].turn >= 0.8 * best) ++hi;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (size_t i = lo; i <= hi; ++i) sum += sign * b[i].turn * b[i].at, weight += sign * b[i].turn;
  return std::make_pair(Eigen::Vector2d(sum / weight), best);
}

// The neck: the narrowest trunk loop between 0.80 and 0.90 of the height, its level refined
// between the sweep's levels and its centre read at that level. The neck's girth
// is flat round its minimum and the neck leans forward, so noise that moved the narrowest
// level by one step (5 mm) would move the centre's z by as much and with it the coronal
// plane of the shoulder profiles: the level is the vertex of a parabola fitted to the girths
// within ±15 mm of the narrowest, the centre a line fitted to theirs. (The half width, where
// the shoulder profiles start, stays the narrowest level's.)
struct Neck {
  double y;
  Eigen::Vector2d centre;  // (x, z)
  double halfWidth;
};
std::optional<Neck> findNeck(const BodyInputs& body) {
  const double H = body.stature;
  struct Sample {
    double y, length, halfWidth;
    Eigen::Vector2d centroid;
  };
  std::vector<Sample> samples;
  for (const Level& level : body.sweep.levels()) {
    if (level.y < 0.80 * H || level.y > 0.90 * H) continue;
    const auto t = body.sweep.trunk(level);
    if (!t) continue;
    const LoopInfo& l = level.loops[*t];
    samples.push_back({level.y, convexEnvelope(l.points).length, 0.5 * (l.max.x() - l.min.x()), l.centroid});
  }
  if (samples.empty()) return std::nullopt;
  const auto narrowest = std::min_element(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.length < b.length; });
  std::vector<Sample> near;
  for (const Sample& x : samples) {
    if (std::abs(x.y - narrowest->y) <= 15.0 + 1e-9) near.push_back(x);
  }
  Neck neck{narrowest->y, narrowest->centroid, narrowest->halfWidth};
  if (near.size() < 5) return neck;
  // Least squares in t = y − y_narrowest: length ≈ a + b t + c t², centre ≈ p + q t.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(near.size()), 3);
  Eigen::MatrixXd rhs(static_cast<Eigen::Index>(near.size()), 3);
  for (size_t i = 0; i < near.size(); ++i) {
    const double t = near[i].y - narrowest->y;
    const auto r = static_cast<Eigen::Index>(i);
    A.row(r) << 1.0, t, t * t;
    rhs.row(r) << near[i].length, near[i].centroid.x(), near[i].centroid.y();
  }
  const Eigen::Vector3d quadratic = A.colPivHouseholderQr().solve(rhs.col(0));
  const Eigen::MatrixXd linear = A.leftCols(2).colPivHouseholderQr().solve(rhs.middleCols(1, 2));
  if (!(quadratic(2) > 0.0)) return neck;
  const double t = std::clamp(-quadratic(1) / (2.0 * quadratic(2)), near.front().y - narrowest->y, near.back().y - narrowest->y);
  neck.y = narrowest->y + t;
  neck.centre = Eigen::Vector2d(linear(0, 0) + t * linear(1, 0), linear(0, 1) + t * linear(1, 1));
  return neck;
}

// The top profile of one shoulder in the coronal plane z = neck centre: for each distance u
// out from the neck's centre, the highest crossing below the neck's narrowest level, (u, y).
// A scan's noise is correlated over a mesh edge or two (on the GarmentCode bodies 1 mm of
// vertex noise raises or lowers one plane's profile by 2-3 mm over 30-40 mm of the
// shoulder, enough to shift its bend), so the profile is the mean, at each u, of the
// profiles in five coronal planes 0.004 of the height apart (±14 mm on a 1.75 m body; the
// shoulder slopes down to the front there, about evenly, so the mean is the middle plane's
// height less its noise).
std::vector<Eigen::Vector2d> shoulderProfile(const BodyInputs& body, const Neck& neck, int s, double reach) {
  const double H = body.stature;
  constexpr int kPlanes = 5;
  const double spacing = 0.004 * H;
  const double u0 = neck.halfWidth + 2.0;
  const int n = static_cast<int>(std::floor(reach - u0)) + 1;
  std::vector<std::vector<std::pair<double, double>>> heights(static_cast<size_t>(std::max(n, 0)));  // (plane, y)
  for (int k = 0; k < kPlanes; ++k) {
    const double z = neck.centre.y() + (k - kPlanes / 2) * spacing;
    const Plane plane(Eigen::Vector3d(0.0, neck.y, z), Eigen::Vector3d::UnitZ());
    // Only the faces round this shoulder: from the neck out to `reach`, down to the armpits.
    const Eigen::Vector3d centre(neck.centre.x() + s * 0.5 * reach, neck.y - 0.04 * H, z);
    const Contours2d coronal = inPlane(body.sweep.slicer().sectionNear(plane, centre, 0.5 * reach + 0.07 * H));
    // From just outside the neck at its narrowest level, where a vertical line first meets
    // the neck's flaring side below.
    for (int i = 0; i < n; ++i) {
      const double u = u0 + i;
      // The vertical line at x = s·u, in the plane's frame.
      const Eigen::Vector3d top(neck.centre.x() + s * u, neck.y, z), bottom(top - Eigen::Vector3d::UnitY());
      const Eigen::Vector2d o = plane.toPlane(top), d = (plane.toPlane(bottom) - o).normalized();
      double best = 1e300;
      for (double t : lineCrossings(coronal.points, coronal.closed, o, d)) {
        if (t > 0.0) best = std::min(best, t);
      }
      if (best < 1e299) heights[static_cast<size_t>(i)].emplace_back(k - kPlanes / 2, neck.y - best);
    }
  }
  std::vector<Eigen::Vector2d> profile;
  for (int i = 0; i < n; ++i) {
    const auto& h = heights[static_cast<size_t>(i)];
    if (static_cast<int>(h.size()) <= kPlanes / 2) continue;  // most planes must meet the line
    // The line y(plane) fitted to them at the middle plane (their mean when all meet it).
    double sk = 0, sy = 0, skk = 0, sky = 0;
    for (const auto& [k, y] : h) sk += k, sy += y, skk += k * k, sky += k * y;
    const double m = static_cast<double>(h.size()), slope = (m * sky - sk * sy) / (m * skk - sk * sk);
    profile.emplace_back(u0 + i, (sy - slope * sk) / m);
  }
  return profile;
}

// The profile averaged over ±5 mm: a scan's noise roughens each crossing by a millimetre or
// so, which the bends over 20 mm would otherwise read as turns.
std::vector<Eigen::Vector2d> smoothed(const std::vector<Eigen::Vector2d>& profile) {
  std::vector<Eigen::Vector2d> smooth = profile;
  constexpr int k = 5;
  for (size_t i = 0; i < profile.size(); ++i) {
    const size_t lo = i >= k ? i - k : 0, hi = std::min(profile.size() - 1, i + k);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (size_t j = lo; j <= hi; ++j) sum += profile[j];
    smooth[i] = sum / static_cast<double>(hi - lo + 1);
  }
  return smooth;
}

// The height of a profile (u, y) at u: the line fitted to its points within ±5 mm. None
// where fewer than 5 points are there.
std::optional<double> heightAt(const std::vector<Eigen::Vector2d>& profile, double u) {
  double n = 0, su = 0, sy = 0, suu = 0, suy = 0;
  for (const auto& p : profile) {
    if (std::abs(p.x() - u) > 5.0) continue;
    const double t = p.x() - u;
    n += 1, su += t, sy += p.y(), suu += t * t, suy += t * p.y();
  }
  if (n < 5) return std::nullopt;
  const double slope = (n * suy - su * sy) / (n * suu - su * su);
  return (sy - slope * su) / n;
}

// The acromion on a shoulder's top profile (u, y): the corner where the shoulder's top turns
// down into the arm, found as the point of the profile farthest above the chord between its
// points 0.035 and 0.095 of the height out from the side neck point (`base`), i.e. where the
// tangent is parallel to that chord; the farthest point's u is the vertex of a parabola
// fitted to the heights above the chord within ±0.012 of the height of the discrete one.
// Every step averages over tens of millimetres of the profile: on the GarmentCode bodies the
// shoulder rounds into the arm over 40-60 mm with nearly even curvature, so the sharpest
// turn (the earlier rule) wandered by up to 56 mm under 1 mm of vertex noise, and this point
// moves by at most 4.1 mm (six noise seeds, both shoulders of both bodies). The chord's ends
// put it where GarmentCode's published shoulder widths put the shoulder points (within
// 3-4 mm on both bodies). None where the profile does
// not bend down between the two points by at least 0.005 of the height.
std::optional<Eigen::Vector2d> shoulderCorner(const std::vector<Eigen::Vector2d>& profile, double base, double H) {
  if (profile.empty()) return std::nullopt;
  const double ua = base + 0.035 * H, ub = std::min(base + 0.095 * H, profile.back().x() - 5.0);
  if (!(ub - ua > 0.03 * H)) return std::nullopt;
  const auto ya = heightAt(profile, ua), yb = heightAt(profile, ub);
  if (!ya || !yb) return std::nullopt;
  const Eigen::Vector2d a(ua, *ya), e = (Eigen::Vector2d(ub, *yb) - a).normalized();
  const auto above = [&](const Eigen::Vector2d& p) { return e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()); };
  const Eigen::Vector2d* top = nullptr;
  for (const auto& p : profile) {
    if (p.x() >= ua && p.x() <= ub && (!top || above(p) > above(*top))) top = &p;
  }
  if (!top || !(above(*top) >= 0.005 * H)) return std::nullopt;
  // Least squares: above ≈ c0 + c1 t + c2 t², t = u − u_top.
  const double w = 0.012 * H;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (const auto& p : profile) {
    const double t = p.x() - top->x();
    if (std::abs(t) > w || p.x() < ua || p.x() > ub) continue;
    const Eigen::Vector3d row(1.0, t, t * t);
    A += row * row.transpose(), r += above(p) * row;
  }
  const Eigen::Vector3d c = A.ldlt().solve(r);
  const double t = c(2) < 0.0 ? std::clamp(-c(1) / (2.0 * c(2)), -w, w) : 0.0;
  const double u = std::clamp(top->x() + t, ua, ub);
  const auto y = heightAt(profile, u);
  if (!y) return std::nullopt;
  return Eigen::Vector2d(u, *y);
}

// The side neck point on a shoulder's top profile (u, y): the middle of the fillet from the
// steep side of the neck into the shallow shoulder, where the tangent (over chords 8 mm
// either side) has turned to 45°. The bend's sharpest point is not used: on a smooth
// mannequin the fillet's curvature is flat and its peak wanders to the fillet's outer end.
// Where the profile is already shallower than that at its start, the fillet is shorter than
// the chord, just outside the neck's narrowest width, and its middle is the start. (That
// case fell back on the sharpest turn, and the point jumped 10-17 mm out along the shoulder
// as the fillet grew or shrank by a millimetre past the chord's length.)
std::optional<Eigen::Vector2d> filletMiddle(const std::vector<Eigen::Vector2d>& profile) {
  if (profile.size() < 12) return std::nullopt;
  // Resampled every 1 mm along the profile.
  std::vector<Eigen::Vector2d> r{profile.front()};
  for (size_t i = 1; i < profile.size(); ++i) {
    const Eigen::Vector2d a = r.back(), b = profile[i];
    const double len = (b - a).norm();
    for (int k = 1; k <= static_cast<int>(len); ++k) r.push_back(a + (k / len) * (b - a));
  }
  constexpr int w = 8;
  for (size_t i = w; i + w < r.size(); ++i) {
    const Eigen::Vector2d t = r[i + w] - r[i - w];
    if (-t.y() <= t.x()) return r[i];
  }
  return std::nullopt;
}

void findShouldersAndSideNeck(const BodyInputs& body, BodyRecord& record, const Neck& neck) {
  const double H = body.stature;
  const double reach = 0.16 * H;
  for (int s : {kLeft, kRight}) {
    const auto armpit = record.at("armpit_" + side(s));
    const std::vector<Eigen::Vector2d> raw = shoulderProfile(body, neck, s, reach), profile = smoothed(raw);
    // The profile runs down the side of the neck, along the shoulder, and down the arm: it
    // turns counter-clockwise (in (|x|, y)) into the shoulder at the side neck point and
    // clockwise into the arm at the acromion.
    const std::vector<Bend> b = bends(profile, 1.0, 20.0);
    // Where the profile is too short for the fillet's chords, or never turns to 45°, the
    // sharpest turn into the shoulder instead.
    std::optional<Eigen::Vector2d> snp = filletMiddle(profile);
    if (!snp) {
      std::vector<Bend> neckPart;
      for (const Bend& x : b) {
        if (x.at.x() < neck.halfWidth + 0.04 * H) neckPart.push_back(x);
      }
      if (const auto peak = peakOf(neckPart, +1)) snp = peak->first;
    }
    if (!snp) {
      record.missing("side_neck_point_" + side(s), "the " + side(s) + " shoulder's top profile does not turn from the neck into the shoulder");
    } else {
      record.found("side_neck_point_" + side(s), {neck.centre.x() + s * snp->x(), snp->y(), neck.centre.y()}, 0.5);
    }
    if (!armpit) {
      record.missing("acromion_" + side(s), "needs the " + side(s) + " armpit (the arm never separates from the trunk)");
      continue;
    }
    // The acromion lies above the armpit, out from the side neck point.
    const auto acromion = shoulderCorner(raw, snp ? snp->x() : neck.halfWidth + 0.02 * H, H);
    if (!acromion || !(acromion->y() > armpit->y())) {
      record.missing("acromion_" + side(s), "the " + side(s) + " shoulder's top profile does not turn down into the arm above the armpit");
    } else {
      record.found("acromion_" + side(s), {neck.centre.x() + s * acromion->x(), acromion->y(), neck.centre.y()}, 0.5);
    }
  }
}

// The front midline profile z(y) of a sagittal section: the most forward crossing at y.
double frontAt(const Contours2d& sagittal, const Plane& plane, double y) {
  const Eigen::Vector2d o = plane.toPlane({0.0, y, -1e4}), d = (plane.toPlane({0.0, y, 1.0}) - plane.toPlane({0.0, y, 0.0})).normalized();
  double best = -1e300;
  for (double t : lineCrossings(sagittal.points, sagittal.closed, o, d)) best = std::max(best, t);
  return best < -1e299 ? -1e300 : best - 1e4;
}

void findFrontNeckPoint(const BodyInputs& body, BodyRecord& record, const Neck& neck) {
  const double H = body.stature;
  const auto cervicale = record.at("cervicale");
  const double top = std::min(cervicale ? cervicale->y() - 0.01 * H : 0.845 * H, 0.845 * H), bottom = 0.785 * H;
  // The front profile z(y), every 1 mm, the mean of five sagittal planes 0.004 of the height
  // apart (as for the shoulders: a scan's noise is correlated over a mesh edge or two).
  // Each cut is of the faces round a point 0.05 of the height in front of the neck's centre,
  // reaching 0.06 of the height from it at the profile's ends: the chest of the grid's large
  // woman is 0.06 of the height in front of the neck's centre at 0.785, where a cut of that
  // radius round the neck's centre took in only some of the chest's faces, and under noise a
  // crossing 90 mm behind the front at the profile's end (no notch found).
  const double forward = neck.centre.y() + 0.05 * H, reach = std::hypot(0.5 * (top - bottom), 0.06 * H);
  constexpr int kPlanes = 5;
  const double from = bottom;
  const int n = static_cast<int>(std::floor(top - from)) + 1;
  std::vector<double> sum(static_cast<size_t>(n), 0.0), centre(static_cast<size_t>(n), -1e300);
  std::vector<int> count(static_cast<size_t>(n), 0);
  for (int k = 0; k < kPlanes; ++k) {
    const double x = (k - kPlanes / 2) * 0.004 * H;
    const Plane sagittal(Eigen::Vector3d(x, neck.y, neck.centre.y()), Eigen::Vector3d::UnitX());
    const Contours2d c = inPlane(body.sweep.slicer().sectionNear(sagittal, {x, 0.5 * (top + bottom), forward}, reach));
    for (int i = 0; i < n; ++i) {
      // Only the faces near the neck are cut: low on the chest, where the front lies outside
      // them, the most forward crossing left is the back's, behind the neck's centre.
      const double z = frontAt(c, sagittal, from + i);
      if (z < neck.centre.y()) continue;
      sum[static_cast<size_t>(i)] += z, ++count[static_cast<size_t>(i)];
      if (k == kPlanes / 2) centre[static_cast<size_t>(i)] = z;
    }
  }
  const auto front = [&](double y) {
    const auto i = static_cast<size_t>(std::lround(y - from));
    return i < sum.size() && count[i] == kPlanes ? sum[i] / kPlanes : -1e300;
  };
  // Going up, the front recedes from the chest and then rises up the neck: the notch is the
  // point of the profile deepest behind the chord between its ends (0.785 of the height and
  // the top), its height the vertex of a parabola fitted to the depths within ±0.012 of the
  // height of the deepest sample. The sharpest bend (the earlier rule) moved by up to 7 mm
  // under 1 mm of noise on the GarmentCode bodies, this by at most 1.3 mm (three seeds).
  std::vector<Eigen::Vector2d> pr;  // (y, z)
  for (double y = bottom; y <= top; y += 1.0) {
    if (front(y) > -1e299) pr.emplace_back(y, front(y));
  }
  if (pr.size() < 20) {
    record.missing("front_neck_point", "no front midline profile between 0.785 and 0.845 of the height");
    return;
  }
  const Eigen::Vector2d a = pr.front(), e = (pr.back() - a).normalized();
  const auto behind = [&](const Eigen::Vector2d& q) { return e.y() * (q.x() - a.x()) - e.x() * (q.y() - a.y()); };
  size_t deepest = 0;
  for (size_t k = 0; k < pr.size(); ++k) {
    if (behind(pr[k]) > behind(pr[deepest])) deepest = k;
  }
  if (!(behind(pr[deepest]) > 0.002 * H)) {
    record.missing("front_neck_point", "the front midline does not bend into the neck between 0.785 and 0.845 of the height");
    return;
  }
  const double w = 0.012 * H;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (const auto& q : pr) {
    const double d = q.x() - pr[deepest].x();
    if (std::abs(d) > w) continue;
    const Eigen::Vector3d row(1.0, d, d * d);
    A += row * row.transpose(), r += behind(q) * row;
  }
  const Eigen::Vector3d c = A.ldlt().solve(r);
  // (Kept inside the profile: a vertex beyond its ends has no depth there to stand on.)
  const double y = std::clamp(pr[deepest].x() + (c(2) < 0.0 ? std::clamp(-c(1) / (2.0 * c(2)), -w, w) : 0.0), pr.front().x(), pr.back().x());
  // On the midline plane itself (the others lie a little behind it).
  const auto i = static_cast<size_t>(std::lround(y - from));
  record.found("front_neck_point", {0.0, y, centre[i] > -1e299 ? centre[i] : front(y)}, 0.6);
}

// The crease between the arm and the trunk on one side (s) of a merged section loop, on the
// front (+1) or the back (−1) of `midZ`: the pocket of the loop under its hull that is
// deepest there, and in it the depth-weighted middle of the points within 80 % of its depth
// (a flat-bottomed crease has no single deepest point).
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Crease {
  Eigen::Vector2d at;  // (x, z)
  double depth;        // below the hull (mm)
};
std::optional<Crease> crease(const std::vector<Eigen::Vector2d>& loop, int s, int frontBack, double minX, double midZ) {
  const std::vector<size_t> hull = orderPreservingGrahamScan(loop);
  std::optional<Crease> best;
  double bestDepth = 0.0;
  for (size_t h = 0; h < hull.size(); ++h) {
    const size_t i = hull[h], j = hull[(h + 1) % hull.size()];
    const Eigen::Vector2d a = loop[i], e = (loop[j] - a).normalized();
    const auto depthOf = [&](const Eigen::Vector2d& p) { return std::abs(e.x() * (p - a).y() - e.y() * (p - a).x()); };
    double deepest = 0.0;
    for (size_t k = (i + 1) % loop.size(); k != j; k = (k + 1) % loop.size()) {
      const Eigen::Vector2d& p = loop[k];
      if (s * p.x() >= minX && frontBack * (p.y() - midZ) >= 0.0) deepest = std::max(deepest, depthOf(p));
    }
    if (deepest <= bestDepth) continue;
    bestDepth = deepest;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double weight = 0.0;
    for (size_t k = (i + 1) % loop.size(); k != j; k = (k + 1) % loop.size()) {
      const Eigen::Vector2d& p = loop[k];
      const double d = depthOf(p);
      if (s * p.x() >= minX && frontBack * (p.y() - midZ) >= 0.0 && d >= 0.8 * deepest) sum += d * p, weight += d;
    }
    best = Crease{sum / weight, deepest};
  }
  return best;
}

// The armpit fold points: the tops of the creases between the arm and the trunk, front and
// back. Going up from the armpit, the crease (the pocket of the merged loop under its hull
// between arm and trunk) gets shallower, by about a third every 5 mm on the GarmentCode
// bodies; the fold point is where its depth falls to 0.004 of the height (about 7 mm): between
// the highest whole level (no hole of the mesh bridged) within 0.035 of the height above the
// armpit that is still that deep and the whole level above it, interpolated on the logarithm
// of the depth; in x and z, the median of the creases within ±0.006 of the height of there
// (just above the armpit the crease moves by up to 10 mm from one level to the next). Unlike
// a fixed height above the armpit this does not follow the armpit's height, which a hole in
// the armpit moves by up to 8 mm. Where the crease is that deep all the way up (the grid's
// mannequins), the fold is at 0.035 of the height above the armpit exactly (not the last level
// below there, 0-5 mm lower as the armpit moved). Where the crease is shallower than that on
// the lowest whole level (its top inside a hole), the crease there, the nearest seen.
constexpr double kFoldDepth = 0.004;
constexpr double kFoldReach = 0.035;
constexpr double kFoldBand = 0.006;

// The creases up from the armpit, (level y, crease), without the levels where a scan's noise
// pinched one: deep in a narrow crease its walls are a few millimetres apart, and where 1 mm
// of noise makes them cross, the section's loop cuts across the crease (40 mm deep on the
// grid's small man, read as 2 mm at one level and deep again at the next; the fold point went
// 15 mm down). Such a level is shallower than half of the level kept below it and of the
// deeper of the two above (a pinch may last two levels); a clean crease, shallower going up,
// never is.
std::vector<std::pair<double, std::optional<Crease>>> withoutPinches(const std::vector<std::pair<double, std::optional<Crease>>>& up) {
  const auto depth = [&](size_t k) { return k < up.size() && up[k].second ? up[k].second->depth : 0.0; };
  std::vector<std::pair<double, std::optional<Crease>>> kept;
  for (size_t i = 0; i < up.size(); ++i) {
    const double below = kept.empty() || !kept.back().second ? 0.0 : kept.back().second->depth;
    const double above = std::max(depth(i + 1), depth(i + 2));
    if (i + 1 < up.size() && depth(i) < 0.5 * std::min(below, above)) continue;
    kept.push_back(up[i]);
  }
  return kept;
}

void findArmpitFolds(const BodyInputs& body, BodyRecord& record) {
  const double H = body.stature;
  for (int s : {kLeft, kRight}) {
    const auto armpit = record.at("armpit_" + side(s));
    if (!armpit) {
      for (const char* fb : {"front", "back"}) {
        record.missing(std::string("armpit_fold_") + fb + "_" + side(s), "needs the " + side(s) + " armpit (the arm never separates from the trunk)");
      }
      continue;
    }
    for (int fb : {+1, -1}) {
      const std::string name = std::string("armpit_fold_") + (fb > 0 ? "front" : "back") + "_" + side(s);
      // (level y, crease) on the whole levels from the armpit up, to the first past the reach.
      const double end = armpit->y() + kFoldReach * H;
      std::vector<std::pair<double, std::optional<Crease>>> up;
      for (const Level& level : body.sweep.levels()) {
        if (level.y < armpit->y()) continue;
        if (!up.empty() && up.back().first > end) break;
        const auto t = body.sweep.trunk(level);
        if (!t || level.loops[*t].bridged) continue;
        // The loop averaged over ±2 of its points: a scan's noise would deepen every pocket.
        const auto& raw = level.loops[*t].points;
        const size_t m = raw.size();
        std::vector<Eigen::Vector2d> loop(m);
        for (size_t i = 0; i < m; ++i) loop[i] = (raw[(i + m - 2) % m] + raw[(i + m - 1) % m] + raw[i] + raw[(i + 1) % m] + raw[(i + 2) % m]) / 5.0;
        up.emplace_back(level.y, crease(loop, s, fb, 0.5 * std::abs(armpit->x()), armpit->z()));
      }
      up = withoutPinches(up);
      const double deep = kFoldDepth * H;
      std::optional<size_t> top;
      for (size_t i = 0; i + 1 < up.size(); ++i) {
        if (up[i].second && up[i].second->depth >= deep) top = i;
      }
      if (!top && !up.empty() && up.front().second && up.front().second->depth > 0.0) {
        // The crease's top is inside a hole: the lowest whole level's crease, the nearest seen.
        std::vector<double> xs, zs;
        for (const auto& [yy, c] : up) {
          if (c && std::abs(yy - up.front().first) <= kFoldBand * H) xs.push_back(c->at.x()), zs.push_back(c->at.y());
        }
        record.found(name, {median(xs), up.front().first, median(zs)}, 0.4);
        continue;
      }
      if (!top) {
        record.missing(name, "no crease between the " + side(s) + " arm and the trunk just above the armpit");
        continue;
      }
      const auto& [y0, c0] = up[*top];
      const auto& [y1, c1] = up[*top + 1];
      Eigen::Vector2d at = c0->at;
      double y = y0;
      if (c1 && c1->depth > 0.0) {
        const double f = std::clamp(std::log(c0->depth / deep) / std::log(c0->depth / c1->depth), 0.0, 1.0);
        at = (1.0 - f) * c0->at + f * c1->at, y = y0 + f * (y1 - y0);
      }
      y = std::min(y, end);
      // Its place across the levels near that height, robustly (within the reach: the crease
      // runs out along the arm above it).
      std::vector<double> xs, zs;
      for (const auto& [yy, c] : up) {
        if (c && std::abs(yy - y) <= kFoldBand * H && yy <= end) xs.push_back(c->at.x()), zs.push_back(c->at.y());
      }
      if (!xs.empty()) at = Eigen::Vector2d(median(xs), median(zs));
      record.found(name, {at.x(), y, at.y()}, 0.5);
    }
  }
}

// The closed curve that the girth method fits to a section loop (a least-squares curve
// where the loop is noisy), sampled densely back into the section's plane, counter-clockwise.
SectionContour fittedLoop(const SectionContour& loop, const Plane& plane, const GirthOptions& options) {
  const Girth g = measureGirth(loop, plane, options);
  std::vector<Eigen::Vector2d> q(static_cast<size_t>(options.envelopeSamples));
  const double a = g.curve.firstParameter(), b = g.curve.lastParameter();
  std::array<double, 2> xy{};
  for (size_t i = 0; i < q.size(); ++i) {
    g.curve.point(a + (b - a) * static_cast<double>(i) / static_cast<double>(q.size()), xy);
    q[i] = {xy[0], xy[1]};
  }
  double area = 0.0;
  for (size_t i = 0; i < q.size(); ++i) area += q[i].x() * q[(i + 1) % q.size()].y() - q[i].y() * q[(i + 1) % q.size()].x();
  if (area < 0.0) std::reverse(q.begin(), q.end());
  SectionContour out;
  for (const auto& p : q) out.points.push_back(plane.fromPlane(p));
  return out;
}

// Whether every landmark that `key` needs is found; if not, `key` is listed as not measured
// with the first missing one's reason.
bool have(BodyRecord& record, std::initializer_list<const char*> names, const std::string& key) {
  for (const char* n : names) {
    if (!record.at(n)) {
      record.cannot(key, record.whyMissing(n));
      return false;
    }
  }
  return true;
}

}  // namespace

void findShoulderAndNeckLandmarks(const BodyInputs& body, BodyRecord& record) {
  if (const auto neck = findNeck(body)) {
    findShouldersAndSideNeck(body, record, *neck);
    findFrontNeckPoint(body, record, *neck);
  } else {
    for (const char* n : {"side_neck_point_left", "side_neck_point_right", "acromion_left", "acromion_right", "front_neck_point"}) {
      record.missing(n, "no neck between 0.80 and 0.90 of the height");
    }
  }
  findArmpitFolds(body, record);
}

void measureShoulderAndNeck(const BodyInputs& body, BodyRecord& record) {
  const double H = body.stature;
  const MeshSlicer& slicer = body.sweep.slicer();

  if (have(record, {"acromion_left", "acromion_right"}, "shoulder_width")) {
    record.put("shoulder_width", straightLength(*record.at("acromion_left"), *record.at("acromion_right"), StraightLength::Breadth),
               {"acromion_left", "acromion_right"}, {*record.at("acromion_left"), *record.at("acromion_right")});
  }

  // Side neck point to acromion over the top of the right shoulder: the vertical plane
  // through both.
  if (have(record, {"side_neck_point_right", "acromion_right"}, "shoulder_length")) {
    const Eigen::Vector3d a = *record.at("side_neck_point_right"), b = *record.at("acromion_right");
    const Eigen::Vector3d n = (b - a).cross(Eigen::Vector3d::UnitY());
    const Plane plane(a, n);
    const auto tape = tapeOverSection(slicer.sectionNear(plane, 0.5 * (a + b), 0.5 * (b - a).norm() + 60.0), a, b, Eigen::Vector3d::UnitY());
    if (tape) record.put("shoulder_length", tape->length, {"side_neck_point_right", "acromion_right"});
    else record.cannot("shoulder_length", "the section over the right shoulder does not reach from the neck to the acromion");
  }

  // Across the back and the front: the hull arc of the level of the fold points between them,
  // on the loop's fitted girth curve (a scan's noise would lengthen the raw one),
  // counter-clockwise in (x, z): from the left round the front to the right, from the right
  // round the back to the left; the tape spans the hollows between.
  {
    const char* names[] = {"armpit_fold_front_left", "armpit_fold_front_right", "armpit_fold_back_left", "armpit_fold_back_right"};
    std::optional<double> y;
    for (const char* n : names) {
      if (const auto p = record.at(n)) y = y ? 0.5 * (*y + p->y()) : p->y();
    }
    const Level* level = y ? nearestLevel(body.sweep, *y) : nullptr;
    const auto t = level ? body.sweep.trunk(*level) : std::nullopt;
    const std::optional<SectionContour> loop =
        t ? std::optional(fittedLoop(level->section.contours[level->loops[*t].contour], level->section.plane, body.girth)) : std::nullopt;
    for (const char* fb : {"front", "back"}) {
      const std::string key = std::string("across_") + fb + "_width";
      const std::string left = std::string("armpit_fold_") + fb + "_left", right = std::string("armpit_fold_") + fb + "_right";
      if (!have(record, {left.c_str(), right.c_str()}, key)) continue;
      if (!loop) {
        record.cannot(key, "no trunk section at the level of the armpit folds");
        continue;
      }
      const Eigen::Vector3d l = *record.at(left), r = *record.at(right);
      const bool front = std::string(fb) == "front";
      const Eigen::Vector3d from(front ? l : r), to(front ? r : l);
      record.put(key, sectionArcLength(*loop, level->section.plane, {from.x(), level->y, from.z()}, {to.x(), level->y, to.z()}, true).length,
                 {left, right});
    }
  }

  // Neck base: the tape pinned at the back and front neck points and held level across the
  // side neck points, i.e. the plane through cervicale and the front neck point that holds
  // the line between the side neck points' direction. (The plane fitted to the four points
  // runs below the front neck point where the side neck points lie low in their fillets,
  // below the line from cervicale to the front neck point: 6 mm on the GarmentCode bodies,
  // 19 mm on MakeHuman's, whose loop then ran out over the top of the chest, 409 mm against
  // 356 mm round the neck.)
  if (have(record, {"cervicale", "side_neck_point_left", "side_neck_point_right", "front_neck_point"}, "neck_base_girth")) {
    const Eigen::Vector3d back = *record.at("cervicale"), front = *record.at("front_neck_point");
    const Eigen::Vector3d across = *record.at("side_neck_point_left") - *record.at("side_neck_point_right");
    const Eigen::Vector3d normal = (front - back).cross(across).normalized();
    const double halfWidth = 0.5 * across.norm();
    // The loop at `lift` mm above, where it stays round the neck (no wider than the side neck
    // points allow); where it does not, the plane grazes the shoulders.
    const auto roundTheNeck = [&](double lift) -> std::optional<double> {
      const Eigen::Vector3d centre = 0.5 * (back + front) + lift * Eigen::Vector3d::UnitY();
      const Section section = slicer.sectionNear(Plane(centre, normal), centre, 0.10 * H);
      const auto loop = loopAround(section, centre);
      if (!loop) return std::nullopt;
      const Girth g = measureGirth(section.contours[*loop], section.plane, body.girth);
      const Eigen::Vector2d o = section.plane.toPlane(centre), side = (section.plane.toPlane(centre + across) - o).normalized();
      double width = 0.0;
      for (const auto& c : g.envelope) width = std::max(width, std::abs((c - o).dot(side)));
      return width > halfWidth ? std::nullopt : std::optional(g.convexLength);
    };
    // Raised 2 mm at a time (up to 20 mm) until the loop stays round the neck, then the lift
    // bisected down to 1/8 mm between the last lift that ran out and the first that did not:
    // the girth falls by 3-5 mm per mm of lift there, so a 2 mm step changed it by up to 8 mm
    // under noise.
    std::optional<double> girth;
    for (double lift = 0.0; lift <= 20.0 && !girth; lift += 2.0) {
      girth = roundTheNeck(lift);
      if (!girth || lift == 0.0) continue;
      double out = lift - 2.0, in = lift;
      while (in - out > 0.125) {
        const double mid = 0.5 * (out + in);
        if (const auto g = roundTheNeck(mid)) in = mid, girth = g;
        else out = mid;
      }
    }
    if (girth) {
      record.put("neck_base_girth", *girth, {"cervicale", "side_neck_point_left", "side_neck_point_right", "front_neck_point"});
    } else {
      record.cannot("neck_base_girth", "no loop round the neck in the plane of the neck points (it runs out over the shoulders)");
    }
  }

  // Armscye: round the arm's root in the plane through the acromion and the point under the
  // arm that holds the front-to-back direction; below the armpit that plane runs into the
  // trunk, so the tape is the hull of the section above the armpit's level and that point.
  if (have(record, {"acromion_right", "armpit_right"}, "armscye_girth")) {
    const Eigen::Vector3d a = *record.at("acromion_right");
    // Under the arm at the armpit's height, but midway between the fold points in x and z:
    // over a hole in the armpit its estimate moves by up to 6 mm sideways, which turned the
    // plane and changed the girth by up to 15 mm; the fold points move by less than 2 mm there.
    Eigen::Vector3d p = *record.at("armpit_right");
    std::vector<std::string> used{"acromion_right", "armpit_right"};
    const auto ff = record.at("armpit_fold_front_right"), fb = record.at("armpit_fold_back_right");
    if (ff && fb) {
      p = Eigen::Vector3d(0.5 * (ff->x() + fb->x()), p.y(), 0.5 * (ff->z() + fb->z()));
      used.insert(used.end(), {"armpit_fold_front_right", "armpit_fold_back_right"});
    }
    const Eigen::Vector3d normal = (a - p).cross(Eigen::Vector3d::UnitZ());
    std::optional<double> girth;
    if (normal.norm() > 1e-6) {
      const Plane plane(0.5 * (a + p), normal);
      const Eigen::Vector3d centre = 0.5 * (a + p);
      const double reach = 0.5 * (a - p).norm() + 0.04 * H;
      const Section section = slicer.sectionNear(plane, centre, reach + 0.01 * H);
      // The section's points above the armpit and near the arm's root (over the shoulder
      // from the front to the back), closed under the arm by the armpit, in order round
      // their centroid: the tape's fitted curve and its envelope, as for any girth.
      std::vector<Eigen::Vector2d> points{plane.toPlane(p)};
      for (const SectionContour& c : section.contours) {
        for (const auto& x : c.points) {
          if (x.y() >= p.y() && (x - centre).norm() < reach) points.push_back(plane.toPlane(x));
        }
      }
      if (points.size() >= 8) {
        const Girth g = measureGirth2d(orderByAngle(points), body.girth);
        girth = g.convexLength;
      }
    }
    if (girth) record.put("armscye_girth", *girth, used);
    else record.cannot("armscye_girth", "no section round the right arm's root between the acromion and the armpit");
  }

  // Arm length: acromion down the outside of the arm over the elbow to the wrist, in the
  // plane through the acromion and the arm's axis (elbow and wrist lie on it).
  if (have(record, {"acromion_right", "elbow_right", "wrist_right"}, "arm_length")) {
    const Eigen::Vector3d a = *record.at("acromion_right"), e = *record.at("elbow_right"), w = *record.at("wrist_right");
    const Eigen::Vector3d axis = (w - e).normalized();
    Eigen::Vector3d out = (a - e) - (a - e).dot(axis) * axis;  // from the axis towards the acromion's side
    const Eigen::Vector3d normal = axis.cross(out);
    std::optional<SurfaceCurve> tape;
    if (out.norm() > 1.0 && normal.norm() > 1e-6) {
      out.normalize();
      const Plane plane(e, normal);
      const Section section = slicer.sectionNear(plane, 0.5 * (a + w), 0.5 * (w - a).norm() + 60.0);
      // The wrist's point on the outside: the crossing of the section along `out` from the axis.
      const Contours2d c = inPlane(section);
      const Eigen::Vector2d o = plane.toPlane(w), d = (plane.toPlane(w + out) - o).normalized();
      double best = 1e300;
      for (double t : lineCrossings(c.points, c.closed, o, d)) {
        if (t > 0.0) best = std::min(best, t);
      }
      if (best < 0.2 * H) tape = tapeOverSection(section, a, w + best * out, out);
    }
    if (tape) record.put("arm_length", tape->length, {"acromion_right", "elbow_right", "wrist_right"});
    else record.cannot("arm_length", "the section down the outside of the right arm does not reach from the acromion to the wrist");
  }

  // Front neck to waist: down the front midline as a tape lies, over the bust (each level's
  // hull at x = 0 bridges the cleavage, the profile's hull the fold under the bust).
  if (have(record, {"front_neck_point", "waist_side_left"}, "front_neck_to_waist")) {
    const Eigen::Vector3d f = *record.at("front_neck_point");
    const double waist = record.at("waist_side_left")->y();
    std::vector<Eigen::Vector2d> profile;  // (y, z)
    // From the level below the waist, so that the tape can start at the waist itself (from
    // the first level above it, it moved by a level's 5 mm when noise moved the waist by 1).
    const Level* below = nearestLevel(body.sweep, waist);
    if (below && below->y > waist && below != &body.sweep.levels().front()) --below;
    for (const Level& level : body.sweep.levels()) {
      if (level.y < (below ? below->y : waist) || level.y >= f.y()) continue;
      const auto t = body.sweep.trunk(level);
      if (!t) continue;
      const ConvexEnvelope hull = convexEnvelope(level.loops[*t].points);
      double z = -1e300;
      for (size_t i = 0; i < hull.points.size(); ++i) {
        const Eigen::Vector2d& p = hull.points[i];
        const Eigen::Vector2d& q = hull.points[(i + 1) % hull.points.size()];
        if ((p.x() > 0.0) == (q.x() > 0.0) || p.x() == q.x()) continue;
        z = std::max(z, p.y() + (0.0 - p.x()) / (q.x() - p.x()) * (q.y() - p.y()));
      }
      if (z > -1e299) profile.emplace_back(level.y, z);
    }
    // The first point at the waist, between the two levels round it.
    if (profile.size() >= 2 && profile[0].x() < waist && profile[1].x() >= waist) {
      const double u = (waist - profile[0].x()) / (profile[1].x() - profile[0].x());
      profile[0] = Eigen::Vector2d(waist, profile[0].y() + u * (profile[1].y() - profile[0].y()));
    } else if (!profile.empty() && profile[0].x() < waist) {
      profile.erase(profile.begin());
    }
    if (profile.size() < 3) {
      record.cannot("front_neck_to_waist", "no trunk sections between the waist and the front neck point");
    } else {
      // The tape ends at the front neck point.
      profile.emplace_back(f.y(), f.z());
      // In (s, t) = (y, z) the chord runs up the front; the hull is on the +z side.
      const Eigen::Vector2d a = profile.front(), e = (profile.back() - a).normalized();
      Eigen::Vector2d n(-e.y(), e.x());
      if (n.y() < 0.0) n = -n;  // towards the front, +z
      std::vector<Eigen::Vector2d> st;
      for (const auto& p : profile) st.emplace_back(e.dot(p - a), n.dot(p - a));
      record.put("front_neck_to_waist", tapeOverProfile(st), {"front_neck_point", "waist_side_left"});
    }
  }
}

std::optional<Girth> obliqueGirthThrough(const MeshSlicer& slicer, std::span<const Eigen::Vector3d> points, double radius,
                                         const GirthOptions& options) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  const Section section = slicer.sectionNear(Plane(centroid, normal), centroid, radius);
  const auto loop = loopAround(section, centroid);
  if (!loop) return std::nullopt;
  return measureGirth(section.contours[*loop], section.plane, options);
}

std::optional<SurfaceCurve> tapeOverSection(const Section& section, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                            const Eigen::Vector3d& outward, double step) {
  const Plane& plane = section.plane;
  const Eigen::Vector2d A = plane.toPlane(a), B = plane.toPlane(b);
  const double L = (B - A).norm();
  if (!(L > step)) return std::nullopt;
  const Eigen::Vector2d e = (B - A) / L;
  Eigen::Vector2d n(-e.y(), e.x());
  const Eigen::Vector2d out2 = plane.toPlane(a + outward) - A;
  if (n.dot(out2) < 0.0) n = -n;
  const Contours2d c = inPlane(section);
  std::vector<Eigen::Vector2d> st{{0.0, 0.0}};
  int samples = 0;
  for (double s = step; s < L; s += step) {
    ++samples;
    double best = 1e300;
    for (double t : lineCrossings(c.points, c.closed, A + s * e, n)) {
      if (std::abs(t) < std::abs(best)) best = t;
    }
    if (std::abs(best) < 0.5 * L) st.emplace_back(s, best);
  }
  if (static_cast<int>(st.size()) - 1 < samples / 2) return std::nullopt;
  st.emplace_back(L, 0.0);
  // The samples' offsets averaged over ±3 neighbours (the ends kept): a hull over a scan's
  // noisy crossings would ride on the noise's peaks and come out long.
  std::vector<Eigen::Vector2d> smooth = st;
  for (size_t i = 1; i + 1 < st.size(); ++i) {
    const size_t lo = i >= 3 ? i - 3 : 0, hi = std::min(st.size() - 1, i + 3);
    double sum = 0.0;
    for (size_t j = lo; j <= hi; ++j) sum += st[j].y();
    smooth[i].y() = sum / static_cast<double>(hi - lo + 1);
  }
  st = std::move(smooth);
  SurfaceCurve curve;
  curve.length = tapeOverProfile(st);
  for (const auto& q : st) curve.points.push_back(plane.fromPlane(A + q.x() * e + q.y() * n));
  return curve;
}

double tapeOverProfile(std::vector<Eigen::Vector2d> profile) {
  if (profile.size() < 2) return 0.0;
  const Eigen::Vector2d first = profile.front(), last = profile.back();
  std::vector<Eigen::Vector2d> inner;
  for (size_t i = 1; i + 1 < profile.size(); ++i) {
    if (profile[i].x() > first.x() && profile[i].x() < last.x()) inner.push_back(profile[i]);
  }
  std::sort(inner.begin(), inner.end(), [](const auto& p, const auto& q) { return p.x() < q.x(); });
  // The upper hull (Andrew's monotone chain) from the first point to the last.
  std::vector<Eigen::Vector2d> hull{first};
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  inner.push_back(last);
  for (const auto& p : inner) {
    while (hull.size() >= 2 && cross(hull[hull.size() - 2], hull.back(), p) >= 0.0) hull.pop_back();
    hull.push_back(p);
  }
  double length = 0.0;
  for (size_t i = 1; i < hull.size(); ++i) length += (hull[i] - hull[i - 1]).norm();
  return length;
}

}  // namespace sartor::geom
