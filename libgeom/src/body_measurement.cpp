// Landmarks and measurements of a standing body from its horizontal sections: the levels of
// the crotch (where the legs join the trunk) and the armpits (where the arms leave it) from
// the sections' topology, the other levels from the trunk's and legs' shapes between them,
// then girths by the published NURBS + convex-hull method.
#include "sartor/geom/body_measurement.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <mutex>
#include <sstream>
#include <string>

#include "armpit_hole.hpp"
#include "back_midline.hpp"
#include "body_record.hpp"
#include "body_sweep.hpp"
#include "bust_apex.hpp"
#include "chest_peak.hpp"
#include "flat_least.hpp"
#include "kneecap.hpp"
#include "lower_body.hpp"
#include "shoulder_neck.hpp"
#include "smoothed_extreme.hpp"
#include "upper_body.hpp"
#include "sartor/geom/convex_envelope.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/geom/straight_length.hpp"
#include "sartor/geom/surface_curve_length.hpp"

namespace sartor::geom {
namespace {

constexpr int kLeft = 1;    // x > 0
constexpr int kRight = -1;  // x < 0

std::string side(int s) { return s == kLeft ? "left" : "right"; }

// Bisects between a height where `test` is false (`no`) and one where it holds (`yes`).
template <class Test>
double bisect(double no, double yes, Test test, double tolerance = 0.25) {
  while (std::abs(yes - no) > tolerance) {
    const double mid = 0.5 * (no + yes);
    (test(mid) ? yes : no) = mid;
  }
  return yes;
}

class BodyMeasurer {
 public:
  BodyMeasurer(const TriangleMesh& mesh, const BodyMeasurementOptions& options, const Progress& progress)
      : options_(options), progress_(progress), mesh_(floored(mesh)), sweep_(mesh_, stature_, options.sectionSpacing) {}

  BodyMeasurement run() {
    find();
    progress_.report(0.7, "measurements");
    measure();
    progress_.report(1.0, "done");
    return record_.result;
  }

  /// The record as the landmark finders left it (before any measurement).
  void find() {
    findVertex();
    progress_.report(0.3, "landmarks");
    findCrotch();
    requireLegs(BodyInputs{mesh_, sweep_, stature_, options_.girth}, record_);
    findArmpits();
    findBustPoints();
    findWaist();
    findHip();
    findLegLevels();
    findCervicale();
    const BodyInputs inputs{mesh_, sweep_, stature_, options_.girth};
    findUpperBodyLandmarks(inputs, record_);
    findShoulderAndNeckLandmarks(inputs, record_);
    findLowerBodyLandmarks(inputs, record_);
  }

  [[nodiscard]] const BodyRecord& record() const { return record_; }
  /// No more progress reports (the caller's callback may be gone).
  void quiet() { progress_ = {}; }

  /// Every measurement taken again from `start` (the record as find() left it), with each
  /// landmark of `placed` that is not where `found` has it (nor in it) put where it is and
  /// pinned there: the sweep is the one already cut.
  /// A stage that read none of the landmarks that changed (those pinned, and those an earlier
  /// stage placed elsewhere) gives what it gave for `found` again, without running: as exact,
  /// and a drag then costs only the stages its landmark enters.
  BodyMeasurement measuredWith(const BodyRecord& start, const LandmarkSet& placed, const BodyMeasurement& found, bool everyStage) {
    record_ = start;
    for (const auto& [name, l] : placed.found) {
      const Landmark* was = found.landmarks.find(name);
      if (was && (was->position - l.position).norm() < 1e-6) continue;
      record_.result.landmarks.found[name] = l;
      record_.result.landmarks.missing.erase(name);
      record_.pinned.insert(name);
    }
    replaying_ = &found;
    everyStage_ = everyStage;
    changed_ = record_.pinned;
    measure();
    replaying_ = nullptr;
    BodyMeasurement out = std::move(record_.result);
    record_ = start;
    return out;
  }

  // The measurements, from the landmarks the record holds (those found, or placed by hand),
  // stage by stage; the first run traces what each stage reads and writes.
  void measure() {
    const BodyInputs inputs{mesh_, sweep_, stature_, options_.girth};
    stage(0, [&] { measureHeights(); });
    stage(1, [&] { measureBackNeckToWaist(); });
    stage(2, [&] { measureTrunkGirths(); });
    stage(3, [&] { measureLegGirths(); });
    stage(4, [&] { measureBreadths(); });
    stage(5, [&] { measureUpperBody(inputs, record_); });
    stage(6, [&] { measureShoulderAndNeck(inputs, record_); });
    stage(7, [&] { measureLowerBody(inputs, record_); });
    listTheRest();
  }

  template <class Run>
  void stage(size_t i, const Run& run) {
    if (traces_.size() <= i) traces_.resize(i + 1);
    if (replaying_ && traces_[i]) {
      const StageTrace& t = *traces_[i];
      const bool touched = std::any_of(t.read.begin(), t.read.end(), [&](const std::string& n) { return changed_.count(n) > 0; });
      if (!touched && !everyStage_) {
        // What it gave before, as it was.
        for (const std::string& key : t.values) {
          if (const auto v = replaying_->measurements.values.find(key); v != replaying_->measurements.values.end()) record_.result.measurements.values[key] = v->second;
          if (const auto n = replaying_->measurements.notMeasured.find(key); n != replaying_->measurements.notMeasured.end()) {
            record_.result.measurements.notMeasured[key] = n->second;
          }
        }
        for (const std::string& name : t.landmarks) {
          if (record_.pinned.count(name)) continue;
          if (const Landmark* l = replaying_->landmarks.find(name)) record_.result.landmarks.found[name] = *l;
          if (const auto m = replaying_->landmarks.missing.find(name); m != replaying_->landmarks.missing.end()) record_.result.landmarks.missing[name] = m->second;
        }
        return;
      }
      record_.trace = nullptr;
      run();
      // What it placed elsewhere than before changes the stages after it that read it.
      for (const std::string& name : t.landmarks) {
        const Landmark* now = record_.result.landmarks.find(name);
        const Landmark* was = replaying_->landmarks.find(name);
        if (!now || !was || (now->position - was->position).norm() > 1e-9) changed_.insert(name);
      }
      return;
    }
    StageTrace t;
    record_.trace = &t;
    run();
    record_.trace = nullptr;
    if (!replaying_) traces_[i] = std::move(t);
  }

  private:
  // The mesh moved so that its soles are at y = 0; the stature is its height.
  TriangleMesh floored(const TriangleMesh& mesh) {
    if (mesh.nFaces() == 0) throw InvalidInput("body measurement: the mesh is empty");
    checkIndices(mesh, "body measurement");
    const Eigen::AlignedBox3d box = boundingBox(mesh);
    record_.floor = box.min().y();
    stature_ = box.sizes().y();
    // The heights reported are from the soles' and crown's smoothed extremes; the sections
    // and the proportions of the height that place the levels keep the extreme vertices
    // (those of a noisy scan are 2-3 mm out, but the finders were tuned on that frame).
    const SmoothedExtreme floor = smoothedExtreme(mesh, -1), top = smoothedExtreme(mesh, 1);
    floorLift_ = floor.height - record_.floor, crown_ = top.middle, top_ = top.height - record_.floor;
    record_.floorLift = floorLift_;
    noisy_ = floor.noisy > 0.0;
    record_.noisy = noisy_;
    if (box.sizes().x() > stature_ || box.sizes().z() > stature_) {
      std::ostringstream s;
      s.precision(0);
      s << std::fixed << "body measurement: the mesh is " << box.sizes().x() << " × " << stature_ << " × " << box.sizes().z()
        << " mm (x × y × z): not a body standing up along +Y (lying down, seated, or read with the wrong --up)";
      throw InvalidInput(s.str());
    }
    if (stature_ < 500.0 || stature_ > 2500.0) {
      throw InvalidInput("body measurement: the mesh is " + std::to_string(static_cast<int>(stature_)) +
                         " mm tall, not a human stature (wrong --units?)");
    }
    TriangleMesh out = mesh;
    out.vertices.col(1).array() -= record_.floor;
    return out;
  }

  void found(const std::string& name, const Eigen::Vector3d& p, double confidence, std::string note = {}) {
    record_.found(name, p, confidence, std::move(note));
  }
  void missing(const std::string& name, const std::string& why) { record_.missing(name, why); }
  std::optional<Eigen::Vector3d> at(const std::string& name) const { return record_.at(name); }

  void findVertex() {
    found("vertex", {crown_.x(), top_, crown_.y()}, 1.0);
  }

  // The crotch: going up, the first level where the trunk spans the midline after two legs.
  void findCrotch() {
    const auto& levels = sweep_.levels();
    for (size_t k = 1; k < levels.size(); ++k) {
      const double y = levels[k].y;
      if (y < 0.30 * stature_) continue;
      if (y > 0.62 * stature_) break;
      const bool legsBelow = sweep_.leg(levels[k - 1], kLeft) && sweep_.leg(levels[k - 1], kRight) && !sweep_.trunk(levels[k - 1]);
      // The trunk must hold for three levels: thighs that nearly touch (under 2 mm apart on
      // the GarmentCode man) merge into one loop here and there under a scan's noise.
      const bool holds = k + 2 < levels.size() && sweep_.trunk(levels[k + 1]) && sweep_.trunk(levels[k + 2]);
      if (!legsBelow || !sweep_.trunk(levels[k]) || !holds) continue;
      double yc = bisect(levels[k - 1].y, y, [&](double h) { return sweep_.trunk(sweep_.levelAt(h)).has_value(); });
      double confidence = 0.9;
      const Level merged = sweep_.levelAt(yc + 1.0);
      if (const auto t = sweep_.trunk(merged); t && merged.loops[*t].bridged) {
        // A hole at the crotch (a depth camera does not see it) joins the legs too early.
        // The inner thighs meet like an arch, the gap between them closing as √(y_c − y):
        // fit gap² linearly over the last levels with two whole legs and solve gap = 0.
        if (const auto estimate = extrapolatedCrotch(k)) {
          yc = *estimate, confidence = 0.6;
        } else if (const auto inside = insideTheCrotchHole(k)) {
          yc = *inside, confidence = 0.4;
        }
      }
      // In depth, the middle of the trunk's loop 10 mm up, where it is whole (just above the
      // join it may be a sliver between the thighs, and under noise another one).
      const Level l = sweep_.levelAt(yc + 10.0);
      const auto t = sweep_.trunk(l);
      found("crotch", {0.0, yc, t ? l.loops[*t].centroid.y() : 0.0}, confidence);
      return;
    }
    missing("crotch", "no level between 0.30 and 0.62 of the height where two legs join one trunk (legs together, a seated pose, or not a body)");
  }

  // Where the legs stay well apart up to a hole at the crotch (a mannequin's thighs, lofted
  // apart and joined by the trunk's bowl), their gap does not close towards a point below
  // it: they join somewhere inside the hole, taken at its middle, between its lower border
  // (where the two legs stop being whole) and its upper one (where the trunk's loop is whole
  // again), each bisected between the sweep's levels (the levels' 5 mm steps put the middle
  // up to 5 mm off). None where the thighs nearly touch below the hole (within 8 mm: they
  // merge where it begins) or no whole trunk comes within 0.05 of the stature.
  std::optional<double> insideTheCrotchHole(size_t mergeLevel) const {
    const auto& levels = sweep_.levels();
    const auto legsWhole = [&](const Level& level) {
      const auto l = sweep_.leg(level, kLeft), r = sweep_.leg(level, kRight);
      return l && r && !level.loops[*l].bridged && !level.loops[*r].bridged && !sweep_.trunk(level);
    };
    std::optional<size_t> below;  // the highest level under the join with both legs whole
    for (size_t k = mergeLevel; k-- > 0;) {
      if (!legsWhole(levels[k])) continue;
      const auto l = sweep_.leg(levels[k], kLeft), r = sweep_.leg(levels[k], kRight);
      if (levels[k].loops[*l].min.x() - levels[k].loops[*r].max.x() < 8.0) return std::nullopt;
      below = k;
      break;
    }
    if (!below) return std::nullopt;
    const double bottom = bisect(levels[*below + 1].y, levels[*below].y, [&](double h) { return legsWhole(sweep_.levelAt(h)); });
    const auto trunkWhole = [&](const Level& level) {
      const auto t = sweep_.trunk(level);
      return t && !level.loops[*t].bridged;
    };
    for (size_t k = mergeLevel; k < levels.size() && levels[k].y < levels[mergeLevel].y + 0.05 * stature_; ++k) {
      if (!trunkWhole(levels[k])) continue;
      const double top = bisect(levels[k - 1].y, levels[k].y, [&](double h) { return trunkWhole(sweep_.levelAt(h)); });
      return 0.5 * (bottom + top);
    }
    return std::nullopt;
  }

  std::optional<double> extrapolatedCrotch(size_t mergeLevel) const {
    const auto& levels = sweep_.levels();
    std::vector<std::pair<double, double>> samples;  // (y, gap²)
    for (size_t k = mergeLevel; k-- > 0 && samples.size() < 6;) {
      const auto l = sweep_.leg(levels[k], kLeft), r = sweep_.leg(levels[k], kRight);
      if (!l || !r || levels[k].loops[*l].bridged || levels[k].loops[*r].bridged) continue;
      const double gap = levels[k].loops[*l].min.x() - levels[k].loops[*r].max.x();
      if (gap > 0.0) samples.emplace_back(levels[k].y, gap * gap);
    }
    if (samples.size() < 3) return std::nullopt;
    const StraightLine line = fitStraightLine(samples);
    if (!(line.slope < 0.0)) return std::nullopt;
    // Only a gap that closes steadily (the line explains most of gap²'s variation) is
    // extrapolated; thighs that nearly touch all the way up (the GarmentCode man's, 2-5 mm)
    // merge where the hole begins, which is then the better estimate.
    if (!(line.unexplained < 0.3)) return std::nullopt;
    const double root = -line.intercept / line.slope;
    // Between the last two whole legs and the first whole trunk above the hole.
    return std::clamp(root, samples.front().first, samples.front().first + 0.05 * stature_);
  }

  // An armpit: going down from the shoulders, the first level where that arm is a loop of
  // its own beside the trunk.
  void findArmpits() {
    const auto& levels = sweep_.levels();
    for (int s : {kLeft, kRight}) {
      bool done = false;
      for (size_t k = levels.size() - 1; k > 0 && !done; --k) {
        const double y = levels[k].y;
        if (y > 0.86 * stature_) continue;
        if (y < 0.60 * stature_) break;
        // The arm beside a trunk here, and not above: a hole at the armpit leaves the trunk's
        // section above open (no loop) while the arm's already is one, and the arm is then
        // beside the trunk for the first time here.
        const auto beside = [&](const Level& l) { return sweep_.trunk(l) && sweep_.arm(l, s); };
        if (!beside(levels[k]) || beside(levels[k + 1 < levels.size() ? k + 1 : k])) continue;
        const double ya = bisect(levels[k + 1].y, y, [&](double h) { return beside(sweep_.levelAt(h)); });
        if (const auto above = armpitAboveHole(sweep_, k, s)) {  // a hole in the armpit
          found("armpit_" + side(s), *above, 0.6);
          done = true;
          continue;
        }
        const Level l = sweep_.levelAt(ya);
        const LoopInfo& t = l.loops[*sweep_.trunk(l)];
        found("armpit_" + side(s), {s > 0 ? t.max.x() : t.min.x(), ya, t.centroid.y()}, 0.8);
        done = true;
      }
      if (!done) missing("armpit_" + side(s), "the " + side(s) + " arm never separates from the trunk below the shoulder (arms against the body, or no arm)");
    }
  }

  // Bust points: the most forward trunk point on each side in the band below the armpits.
  void findBustPoints() {
    const auto l = at("armpit_left"), r = at("armpit_right");
    if (!l || !r) {
      missing("bust_point_left", "needs the armpits"), missing("bust_point_right", "needs the armpits");
      return;
    }
    const double top = std::min(l->y(), r->y()) - 0.01 * stature_;
    const double bottom = top - 0.12 * stature_;
    // The most forward point of each level's trunk on each side; the bust point is at the
    // middle of the heights where it is within kPeakBand of the most forward of all (a
    // breast's front is flat in height, its single highest sample is not a stable level),
    // and across the front at that level the apex of the breast (bustApex).
    std::map<int, Eigen::Vector3d> peaks;  // by side
    for (int s : {kLeft, kRight}) {
      std::vector<Eigen::Vector3d> front;
      for (const Level& level : sweep_.levels()) {
        if (level.y > top || level.y < bottom) continue;
        const auto t = sweep_.trunk(level);
        if (!t) continue;
        std::optional<Eigen::Vector3d> best;
        for (const auto& p : level.loops[*t].points) {
          if (p.x() * s > 10.0 && (!best || p.y() > best->z())) best = Eigen::Vector3d(p.x(), level.y, p.y());
        }
        if (best) front.push_back(*best);
      }
      if (!front.empty()) peaks[s] = bustApex(sweep_, peakCentre(front, +1), s);
    }
    // A chest flat across its front: a scan's noise can bring one side's most forward run in
    // to the midline while the other's stays on its pectoral (1 mm of noise did on a short
    // man, whose underbust then went 28 mm down by the flat chest's rule). The sides are
    // each other's mirror image: that side's apex is looked for again from the other's.
    const auto outOnItsSide = [&](int s) { return peaks.count(s) && std::abs(peaks.at(s).x()) >= 0.03 * stature_; };
    for (int s : {kLeft, kRight}) {
      if (peaks.count(s) && !outOnItsSide(s) && outOnItsSide(-s)) {
        const Eigen::Vector3d& other = peaks.at(-s);
        peaks[s] = bustApex(sweep_, Eigen::Vector3d(-other.x(), other.y(), other.z()), s);
      }
    }
    for (int s : {kLeft, kRight}) {
      if (!peaks.count(s)) {
        missing("bust_point_" + side(s), "no trunk section below the armpits");
        continue;
      }
      if (outOnItsSide(s)) {
        found("bust_point_" + side(s), peaks.at(s), 0.7);
        continue;
      }
      // A flat chest: "most forward" finds the belly near the midline. Take the pectoral
      // muscle's peak; without one, the chest-height proportion (ANSUR II median, 0.735 of
      // the stature) and the most forward point on this side there.
      flatChest_ = true;
      if (const auto p = pectoralPeak(sweep_, top, bottom, s)) {
        found("bust_point_" + side(s), bustApex(sweep_, *p, s), 0.4);
        continue;
      }
      // (Never above the band: a short arm pit must not put the bust among the arms.)
      const Level l = sweep_.levelAt(std::min(0.735 * stature_, top));
      const auto t = sweep_.trunk(l);
      std::optional<Eigen::Vector3d> best;
      if (t) {
        for (const auto& p : l.loops[*t].points) {
          if (p.x() * s > 0.03 * stature_ && (!best || p.y() > best->z())) best = Eigen::Vector3d(p.x(), l.y, p.y());
        }
      }
      if (best) {
        found("bust_point_" + side(s), *best, 0.3);
      } else {
        missing("bust_point_" + side(s), "a flat chest, and no trunk at the chest-height proportion");
      }
    }
  }

  // The middle of the run of profile points within kPeakBand of the extreme z (most forward
  // for direction +1, most rearward for −1), and that point's x and z at that height.
  static Eigen::Vector3d peakCentre(const std::vector<Eigen::Vector3d>& profile, int direction) {
    constexpr double kPeakBand = 2.0;  // mm
    double extreme = profile.front().z();
    for (const auto& p : profile) extreme = direction > 0 ? std::max(extreme, p.z()) : std::min(extreme, p.z());
    double sumY = 0.0;
    int n = 0;
    for (const auto& p : profile) {
      if (std::abs(p.z() - extreme) <= kPeakBand) sumY += p.y(), ++n;
    }
    const double y = sumY / n;
    const Eigen::Vector3d* nearest = &profile.front();
    for (const auto& p : profile) {
      if (std::abs(p.y() - y) < std::abs(nearest->y() - y)) nearest = &p;
    }
    return {nearest->x(), y, nearest->z()};
  }

  // The natural waist: the level of the least trunk girth between 0.58 and 0.70 of the height.
  void findWaist() {
    std::vector<std::pair<double, double>> girths;  // (y, convex length) of each level, up the trunk
    std::vector<std::pair<const Level*, size_t>> loops;  // each level's trunk loop
    size_t least = 0;
    const auto crotch = at("crotch");
    for (const Level& level : sweep_.levels()) {
      if (level.y < 0.58 * stature_ || level.y > 0.70 * stature_) continue;
      if (crotch && level.y < crotch->y() + 0.05 * stature_) continue;
      const auto t = sweep_.trunk(level);
      if (!t) continue;
      // On a noisy scan, the loop averaged over ±2 of its points: the envelope of a noisy
      // loop rides the noise's peaks, by a different 1-2 mm at each level. (A clean
      // body's loops are kept: averaged, the fit's round trip moved by 0.2 mm over its limit.)
      const auto& raw = level.loops[*t].points;
      const size_t m = raw.size();
      std::vector<Eigen::Vector2d> loop(raw);
      if (noisy_) {
        for (size_t i = 0; i < m; ++i) loop[i] = (raw[(i + m - 2) % m] + raw[(i + m - 1) % m] + raw[i] + raw[(i + 1) % m] + raw[(i + 2) % m]) / 5.0;
      }
      girths.emplace_back(level.y, convexEnvelope(loop).length);
      loops.emplace_back(&level, *t);
      if (girths.back().second < girths[least].second) least = girths.size() - 1;
    }
    if (girths.empty()) {
      missing("waist_side_left", "no trunk between 0.58 and 0.70 of the height"), missing("waist_side_right", "no trunk between 0.58 and 0.70 of the height");
      return;
    }
    // A flat minimum (a man's waist): started at the middle of the run of levels within 1 mm
    // of the least girth, which noise does not move as it moves the least one.
    size_t lo = least, hi = least;
    const double bound = girths[least].second + 1.0;
    while (lo > 0 && girths[lo - 1].second <= bound) --lo;
    while (hi + 1 < girths.size() && girths[hi + 1].second <= bound) ++hi;
    // Then the least of the tape girths (the fitted curves' envelopes, as the waist girth is
    // taken) smoothed over ±35 mm. Noise moves a scan's girths by a different 0.4-0.8 mm at
    // each row of vertices, a drift over 10-30 mm of height; on a waist whose girth changes by
    // 1-4 mm over ±25 mm, the least level of a ±20 mm parabola moved by up to 4 mm under 1 mm of
    // noise (the total crotch length by twice that). Wider, the fit follows a woman's waist,
    // steep to the hips and gentle to the ribs, up its gentle side (5-9 mm at ±50 mm).
    std::vector<double> ys;
    for (const auto& g : girths) ys.push_back(g.first);
    const auto tape = [&](size_t i) {
      const Level& l = *loops[i].first;
      return measureGirth(l.section.contours[l.loops[loops[i].second].contour], l.section.plane, options_.girth).convexLength;
    };
    const double y = leastOfFlatProfile(ys, tape, girths[(lo + hi) / 2].first, 35.0);
    const Level level = sweep_.levelAt(y);
    const auto t = sweep_.trunk(level);
    if (!t) {
      missing("waist_side_left", "the trunk breaks at the waist level"), missing("waist_side_right", "the trunk breaks at the waist level");
      return;
    }
    const LoopInfo& loop = level.loops[*t];
    found("waist_side_left", {loop.max.x(), y, loop.centroid.y()}, 0.7);
    found("waist_side_right", {loop.min.x(), y, loop.centroid.y()}, 0.7);
  }

  // The rear of a level's buttocks: on each side of the cleft, the vertex of the parabola
  // z(x) through the points within 30 mm of that side's most rearward one, the two averaged.
  std::optional<double> buttocksRear(const std::vector<Eigen::Vector2d>& points) const {
    double sum = 0.0;
    int sides = 0;
    for (int s : {kLeft, kRight}) {
      std::optional<Eigen::Vector2d> least;
      for (const auto& p : points) {
        if (p.x() * s > 0.0 && std::abs(p.x()) < 0.06 * stature_ && (!least || p.y() < least->y())) least = p;
      }
      if (!least) continue;
      Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      int n = 0;
      for (const auto& p : points) {
        const double u = p.x() - least->x();
        if (p.x() * s <= 0.0 || std::abs(u) > 30.0 || p.y() > least->y() + 20.0) continue;
        const Eigen::Vector3d row(1.0, u, u * u);
        normal += row * row.transpose(), rhs += p.y() * row, ++n;
      }
      double z = least->y();
      if (n >= 5) {
        const Eigen::Vector3d c = normal.ldlt().solve(rhs);
        const double u = c(2) > 0.0 ? -c(1) / (2.0 * c(2)) : 1e300;
        if (std::abs(u) < 30.0) z = c(0) + c(1) * u + c(2) * u * u;
      }
      sum += z, ++sides;
    }
    if (sides == 0) return std::nullopt;
    return sum / sides;
  }

  // The hip level: the most rearward trunk point between the crotch and the waist.
  void findHip() {
    const auto crotch = at("crotch"), waist = at("waist_side_left");
    if (!crotch || !waist) {
      missing("hip_back", "needs the crotch and the waist");
      return;
    }
    std::vector<Eigen::Vector3d> back;
    for (const Level& level : sweep_.levels()) {
      if (level.y <= crotch->y() || level.y >= waist->y()) continue;
      const auto t = sweep_.trunk(level);
      if (!t) continue;
      // The most rearward z, its depth from both buttocks' fitted rears: the single most
      // rearward point is one vertex deep, and under a scan's noise the profile of those
      // points tilted by 1-2 mm over 50 mm round its flat maximum, which moved the hip level
      // by up to 6 mm. Across, the middle of the span of the points within 2 mm of that
      // depth: on a flat seat the most rearward point wanders from side to side under noise,
      // and so does the mean of the points near it, which one buttock can outnumber (18 mm
      // off the midline on the grid's large man under 1 mm of noise).
      double rear = 1e300;
      for (const auto& p : level.loops[*t].points) {
        if (std::abs(p.x()) < 0.06 * stature_) rear = std::min(rear, p.y());
      }
      if (rear == 1e300) continue;
      if (const auto fitted = buttocksRear(level.loops[*t].points)) rear = *fitted;
      double minX = 1e300, maxX = -1e300;
      for (const auto& p : level.loops[*t].points) {
        if (std::abs(p.x()) < 0.06 * stature_ && p.y() < rear + 2.0) minX = std::min(minX, p.x()), maxX = std::max(maxX, p.x());
      }
      if (minX > maxX) continue;
      const Eigen::Vector3d best(0.5 * (minX + maxX), level.y, rear);
      back.push_back(best);
    }
    if (back.empty()) {
      missing("hip_back", "no trunk between the crotch and the waist");
      return;
    }
    // The middle of the most rearward run, then between the levels: the vertex of the back
    // profile's parabola there (a hip height in 5 mm steps would be no better than the sweep).
    Eigen::Vector3d peak = peakCentre(back, -1);
    // Across, the mean over that run: each level's middle wanders by up to 10 mm under noise.
    double sumX = 0.0, rearmost = 1e300;
    int n = 0;
    for (const auto& p : back) rearmost = std::min(rearmost, p.z());
    for (const auto& p : back) {
      if (p.z() <= rearmost + 2.0) sumX += p.x(), ++n;
    }
    peak.x() = sumX / n;
    std::vector<std::pair<double, double>> profile;
    for (const auto& p : back) profile.emplace_back(p.y(), p.z());
    peak.y() = leastOfParabola(profile, peak.y(), 35.0);  // wide: the buttock's curve is gentle
    found("hip_back", peak, 0.8);
  }

  // The right knee (ISO measures the right side): the centre of the kneecap, the bump on the
  // leg's front profile in 0.22–0.32 of the height (MEASUREMENTS.md). Where the profile has
  // no bump there, the ANSUR II median proportion (0.276), said so and with a low confidence.
  void findLegLevels() {
    const Kneecap k = findKneecap(sweep_, kRight, 0.22 * stature_, 0.32 * stature_);
    if (k.found) {
      found("knee_right", {k.front.x(), k.level, k.front.y()}, k.confidence);
      return;
    }
    const double knee = 0.276 * stature_;
    const Level l = sweep_.levelAt(knee);
    if (const auto leg = sweep_.leg(l, kRight)) {
      const LoopInfo& info = l.loops[*leg];
      found("knee_right", {info.centroid.x(), knee, info.max.y()}, 0.2, "no kneecap bump on the right leg's front profile: at 0.276 of the height");
    } else {
      missing("knee_right", "no right leg between 0.22 and 0.32 of the height, where the kneecap is");
    }
  }

  // Cervicale: on the back midline, the sharpest bend between the neck and the back.
  void findCervicale() {
    // The sagittal section (x = 0), kept for the back's tape down from cervicale.
    sagittal_ = sweep_.slicer().section(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
    const Section& sagittal = sagittal_;
    // The profile fitted to the vertices round the midline (backMidline): read off the cut
    // alone, 1 mm of vertex noise moved cervicale by up to 9 mm.
    constexpr double kWindow = 20.0;  // mm either side: the slope over a vertebra or two
    // (1 mm past the nape's range: the profile is known only between its samples.)
    const BackMidline midline = backMidline(mesh_, sagittal, 0.80 * stature_ - kWindow, 0.92 * stature_ + 1.0);
    const auto profileAt = [&](double y) { return midline.at(y); };
    // Going up the back, the profile leans forward until the nape's hollow under the skull
    // (its most forward point, 0.84–0.92 H); cervicale is below it, at the sharpest bend from
    // the sloping upper back into the upright neck (not the most rearward point).
    double nape = 0.0, napeZ = -1e300;
    for (double y = 0.84 * stature_; y <= 0.92 * stature_; y += 2.0) {
      const double z = profileAt(y);
      if (z < 1e299 && z > napeZ) napeZ = z, nape = y;
    }
    std::vector<std::pair<double, double>> bends;  // (y, change of slope)
    double bestBend = -1e300;
    for (double y = 0.80 * stature_; y + kWindow <= nape; y += 2.0) {
      const double below = profileAt(y - kWindow), here = profileAt(y), above = profileAt(y + kWindow);
      if (below > 1e299 || here > 1e299 || above > 1e299) continue;
      bends.emplace_back(y, (here - below) / kWindow - (above - here) / kWindow);
      bestBend = std::max(bestBend, bends.back().second);
    }
    if (bends.empty() || !(bestBend > 0.0)) {
      missing("cervicale", "no bend of the back midline into the neck between 0.80 and 0.92 of the height");
      return;
    }
    // The middle of the peak (within 80 % of the sharpest bend): noise moves its top, not it.
    double sumY = 0.0, sumW = 0.0;
    for (const auto& [y, bend] : bends) {
      if (bend >= 0.8 * bestBend) sumY += y * bend, sumW += bend;
    }
    const double best = sumY / sumW;
    found("cervicale", {0.0, best, profileAt(best)}, 0.6);
  }

  // The back midline's most rearward crossing of the sagittal section at y (1e300 where the
  // section does not reach y).
  double backOnMidline(double y) const {
    double back = 1e300;
    for (const SectionContour& c : sagittal_.contours) {
      for (size_t i = 0; i < c.points.size(); ++i) {
        const Eigen::Vector3d& a = c.points[i];
        const Eigen::Vector3d& b = c.points[(i + 1) % c.points.size()];
        if ((a.y() - y) * (b.y() - y) > 0.0 || a.y() == b.y()) continue;
        back = std::min(back, a.z() + (y - a.y()) / (b.y() - a.y()) * (b.z() - a.z()));
      }
    }
    return back;
  }

  // Down the spine from cervicale to the waist: the hull of the back midline profile (the
  // cut's most rearward crossing every 2 mm), bridging the hollow of the lower back as a tape
  // does. (Read off the crossings rather than one loop of the section: a hole at the crown or
  // the crotch opens the loop.)
  void measureBackNeckToWaist() {
    const auto cervicale = at("cervicale"), waist = at("waist_side_left");
    if (!cervicale) return cannot("back_neck_to_waist", record_.whyMissing("cervicale"));
    if (!waist) return cannot("back_neck_to_waist", "no waist level");
    const Eigen::Vector2d from(cervicale->y(), cervicale->z()), to(waist->y(), backOnMidline(waist->y()));  // (y, z)
    std::vector<Eigen::Vector2d> profile{to};
    for (double y = waist->y() + 2.0; y < from.x(); y += 2.0) {
      const double z = backOnMidline(y);
      if (z > 1e299) return cannot("back_neck_to_waist", "the back midline has a gap between the waist and cervicale");
      profile.emplace_back(y, z);
    }
    profile.push_back(from);
    if (to.y() > 1e299 || profile.size() < 3) return cannot("back_neck_to_waist", "no back midline between the waist and cervicale");
    // In (s, t): s up the chord, t out of the back (−z).
    const Eigen::Vector2d e = (from - to).normalized();
    Eigen::Vector2d n(-e.y(), e.x());
    if (n.y() > 0.0) n = -n;
    std::vector<Eigen::Vector2d> st;
    for (const auto& p : profile) st.emplace_back(e.dot(p - to), n.dot(p - to));
    put("back_neck_to_waist", tapeOverProfile(st), {"cervicale", "waist_side_left"});
  }

  void put(const std::string& key, double value, std::vector<std::string> landmarks, std::vector<Eigen::Vector3d> path = {}) {
    record_.put(key, value, std::move(landmarks), std::move(path));
  }
  void cannot(const std::string& key, const std::string& why) { record_.cannot(key, why); }

  void measureHeights() {
    // From the smoothed floor (floorLift_ above the lowest vertex).
    const double lift = floorLift_;
    // (From the vertex where it was placed by hand.)
    const auto vertex = record_.pinnedAt("vertex");
    put("stature", (vertex ? vertex->y() : top_) - lift, {"vertex"});
    if (const auto c = at("crotch")) {
      put("crotch_height", c->y() - lift, {"crotch"});
      put("inside_leg_length", c->y() - lift, {"crotch"});
    } else {
      cannot("crotch_height", record_.whyMissing("crotch")), cannot("inside_leg_length", record_.whyMissing("crotch"));
    }
    if (const auto w = at("waist_side_left")) put("waist_height", w->y() - lift, {"waist_side_left", "waist_side_right"});
    else cannot("waist_height", "no waist level");
    if (const auto h = at("hip_back")) put("hip_height", h->y() - lift, {"hip_back"});
    else cannot("hip_height", "no hip level");
    if (const auto k = at("knee_right")) put("knee_height", k->y() - lift, {"knee_right"});
    else cannot("knee_height", record_.whyMissing("knee_right"));
    if (const auto c = at("cervicale")) put("cervicale_height", c->y() - lift, {"cervicale"});
    else cannot("cervicale_height", "no cervicale");
  }

  // A girth as taken: the tape's length and where it lies (the convex envelope, closed).
  struct Tape {
    double length = 0.0;
    std::vector<Eigen::Vector3d> path;
  };
  static Tape tapeOf(const Girth& g, const Plane& plane) {
    Tape t{g.convexLength, {}};
    for (const Eigen::Vector2d& c : g.envelope) t.path.push_back(plane.fromPlane(c));
    if (!t.path.empty()) t.path.push_back(t.path.front());
    return t;
  }

  // The tape girth of the trunk at height y.
  std::optional<Tape> trunkGirth(double y) const {
    const Level l = sweep_.levelAt(y);
    const auto t = sweep_.trunk(l);
    if (!t) return std::nullopt;
    return tapeOf(measureGirth(l.section.contours[l.loops[*t].contour], l.section.plane, options_.girth), l.section.plane);
  }
  // The leg's girth at y; with `wholeOnly`, none where a hole had to be bridged (a widest or
  // smallest girth must not come from a loop that a hole cut short).
  std::optional<Tape> legGirth(double y, int s, bool wholeOnly = false) const {
    const Level l = sweep_.levelAt(y);
    const auto leg = sweep_.leg(l, s);
    if (!leg || (wholeOnly && l.loops[*leg].bridged)) return std::nullopt;
    return tapeOf(measureGirth(l.section.contours[l.loops[*leg].contour], l.section.plane, options_.girth), l.section.plane);
  }

  // The chest girth at y, between the armpits' sides (x). The level is 10-20 mm below the
  // armpits, inside a scan's holes under the arms: where one breaks the trunk's loop there,
  // the tape over the trunk's pieces of the section as the mesh gives them (bridging may
  // join the trunk's open ends to an arm's across the hole, or leave them open), those whose
  // middle lies between the armpits' sides.
  std::optional<Tape> chestGirth(double y, double right, double left) const {
    const Level l = sweep_.levelAt(y);
    if (const auto t = sweep_.trunk(l); t && !l.loops[*t].bridged) {
      return tapeOf(measureGirth(l.section.contours[l.loops[*t].contour], l.section.plane, options_.girth), l.section.plane);
    }
    const Section pieces = sweep_.slicer().section(l.section.plane, {.maxGap = 0.0});
    std::vector<Eigen::Vector2d> points;
    double length = 0.0;  // of the pieces kept
    for (const SectionContour& c : pieces.contours) {
      const std::vector<Eigen::Vector2d> p = contourInPlane(c, pieces.plane);
      double x = 0.0;
      for (const auto& q : p) x += q.x() / static_cast<double>(p.size());
      if (x > right && x < left) points.insert(points.end(), p.begin(), p.end()), length += contourLength(c);
    }
    // (Most of the way round: a hole or two, not a trunk seen from one side only.)
    if (points.size() < 16 || !(length > 0.8 * convexEnvelope(points).length)) return std::nullopt;
    return tapeOf(measureGirth2d(orderByAngle(points), options_.girth), pieces.plane);
  }

  void girthAt(const std::string& key, double y, std::vector<std::string> landmarks) {
    if (const auto g = trunkGirth(y)) {
      put(key, g->length, std::move(landmarks), g->path);
    } else {
      cannot(key, "no trunk section at its level");
    }
  }

  void measureTrunkGirths() {
    const auto al = at("armpit_left"), ar = at("armpit_right");
    if (al && ar) {
      // At the armpits, under the arms: just below where they leave the trunk.
      if (const auto g = chestGirth(0.5 * (al->y() + ar->y()) - 15.0, ar->x(), al->x())) put("chest_girth", g->length, {"armpit_left", "armpit_right"}, g->path);
      else cannot("chest_girth", "no trunk section at its level");
    } else {
      cannot("chest_girth", "needs both armpits");
    }
    const auto bl = at("bust_point_left"), br = at("bust_point_right");
    if (bl && br) {
      girthAt("bust_girth", 0.5 * (bl->y() + br->y()), {"bust_point_left", "bust_point_right"});
      const auto placed = record_.pinnedAt("underbust_front");  // its level, where placed by hand
      if (const auto under = placed ? std::optional(placed->y()) : underbustLevel()) {
        markUnderbust(*under);
        girthAt("underbust_girth", *under, {"underbust_front"});
      } else {
        missing("underbust_front", "no trunk below the bust");
        cannot("underbust_girth", "no trunk below the bust");
      }
    } else {
      cannot("bust_girth", "needs both bust points"), cannot("underbust_girth", "needs both bust points");
      missing("underbust_front", "needs both bust points");
    }
    if (const auto w = at("waist_side_left")) girthAt("waist_girth", w->y(), {"waist_side_left", "waist_side_right"});
    else cannot("waist_girth", "no waist level");
    if (const auto h = at("hip_back")) girthAt("hip_girth", h->y(), {"hip_back"});
    else cannot("hip_girth", "no hip level");
  }

  // Below the bust: down the front at the bust point's x to where the front stops receding.
  // The underbust level as a landmark: the front of the trunk's section on the midline.
  void markUnderbust(double y) {
    const Level& l = sweep_.levelAt(y);
    const auto t = sweep_.trunk(l);
    if (!t) return missing("underbust_front", "no trunk at the underbust level");
    std::optional<Eigen::Vector2d> front;
    for (const auto& p : l.loops[*t].points) {
      if (std::abs(p.x()) < 30.0 && (!front || p.y() > front->y())) front = p;
    }
    if (!front) return missing("underbust_front", "the trunk's section has no front near the midline at the underbust level");
    found("underbust_front", {0.0, y, front->y()}, 0.5);
  }

  std::optional<double> underbustLevel() const {
    const auto bl = at("bust_point_left"), br = at("bust_point_right");
    if (!bl || !br) return std::nullopt;
    const double x = 0.5 * (std::abs(bl->x()) + std::abs(br->x()));
    const double start = 0.5 * (bl->y() + br->y());
    // A flat chest has no fold under it: halfway down to the natural waist (where the fold
    // is on the GarmentCode woman, 0.682 of her stature).
    if (const auto w = at("waist_side_left"); flatChest_ && w) return 0.5 * (start + w->y());
    // The front at each level going down, (y, z), within 0.06 of the stature below the bust
    // points (the fold lies 0.035-0.036 below them on the GarmentCode bodies; further down,
    // the belly's own turn forward over the natural waist).
    constexpr double kFoldBand = 0.06;
    std::vector<std::pair<double, double>> fronts;
    for (auto it = sweep_.levels().rbegin(); it != sweep_.levels().rend(); ++it) {
      const Level& l = *it;
      if (l.y >= start || l.y <= start - kFoldBand * stature_) continue;
      const auto t = sweep_.trunk(l);
      if (!t) return std::nullopt;
      double front = -1e300;
      for (const auto& p : l.loops[*t].points) {
        if (std::abs(std::abs(p.x()) - x) < 15.0) front = std::max(front, p.y());
      }
      if (front > -1e299) fronts.emplace_back(l.y, front);
    }
    // The fold: the level of the least front once the front comes forward again by kTurn
    // (more than a smooth loft's ripple), counted only below the breast's flat top (kBelow
    // under the first level: there a scan's noise turns the front forward and stopped the
    // descent one level below the bust), then between the levels the vertex of the parabola
    // through the fronts within ±10 mm (the fold's level in the sweep's 5 mm steps moved the
    // girth by up to 8 mm under noise). The front must stay forward at the next level too:
    // on a front that only recedes (the grid's mannequins have no fold) 1 mm of noise brought
    // one level forward by 1.7 mm, and the large woman's underbust went 36 mm down (-30 mm).
    constexpr double kTurn = 1.0, kBelow = 5.0;  // mm
    double least = 1e300, leastY = 0.0;
    for (size_t i = 0; i < fronts.size(); ++i) {
      const double front = fronts[i].second;
      if (front > least + kTurn && i + 1 < fronts.size() && fronts[i + 1].second > least + kTurn && least < fronts.front().second - kBelow) {
        return leastOfParabola(fronts, leastY, 10.0);
      }
      if (front < least) least = front, leastY = fronts[i].first;
    }
    return start - 0.035 * stature_;  // no fold: the proportion below the bust
  }

  // The sweep level in [lo, hi] where the right leg's whole (not bridged) loop is widest or
  // narrowest, judged by its raw convex hull; the girth is then taken there once.
  std::optional<double> legLevel(double lo, double hi, bool widest) const {
    std::optional<double> at;
    double best = widest ? -1.0 : 1e300;
    for (const Level& level : sweep_.levels()) {
      if (level.y < lo || level.y > hi) continue;
      const auto leg = sweep_.leg(level, kRight);
      if (!leg || level.loops[*leg].bridged) continue;
      const double length = convexEnvelope(level.loops[*leg].points).length;
      if (widest ? length > best : length < best) best = length, at = level.y;
    }
    return at;
  }

  void measureLegGirths() {
    const auto crotch = at("crotch");
    if (!crotch) {
      for (const char* k : {"thigh_girth", "knee_girth", "calf_girth", "ankle_girth"}) cannot(k, "needs the crotch to find the legs");
      return;
    }
    measureThighGirth(BodyInputs{mesh_, sweep_, stature_, options_.girth}, record_);
    const auto knee = at("knee_right") ? legGirth(at("knee_right")->y(), kRight) : std::nullopt;
    if (knee) put("knee_girth", knee->length, {"knee_right"}, knee->path);
    else cannot("knee_girth", at("knee_right") ? "no right leg loop at the knee" : record_.whyMissing("knee_right"));
    std::optional<Tape> calf, ankle;
    if (const auto y = legLevel(0.16 * stature_, 0.24 * stature_, true)) calf = legGirth(*y, kRight);
    if (const auto a = at("ankle_right")) ankle = legGirth(a->y(), kRight);
    if (calf) put("calf_girth", calf->length, {}, calf->path);
    else cannot("calf_girth", "no right leg at calf height");
    if (ankle) put("ankle_girth", ankle->length, {"ankle_right"}, ankle->path);
    else cannot("ankle_girth", "no right leg at ankle height");
  }

  void measureBreadths() {
    const auto bl = at("bust_point_left"), br = at("bust_point_right");
    if (bl && br) put("bust_point_to_bust_point", straightLength(*bl, *br, StraightLength::Breadth), {"bust_point_left", "bust_point_right"}, {*bl, *br});
    else cannot("bust_point_to_bust_point", "needs both bust points");
  }

  // What this version does not take yet is said so, key by key.
  void listTheRest() {
    for (const MeasurementDefinition& d : bodyMeasurementKeys()) {
      const std::string key(d.key);
      if (!record_.result.measurements.values.count(key) && !record_.result.measurements.notMeasured.count(key)) {
        cannot(key, "not measured yet by this version");
      }
    }
  }

  BodyMeasurementOptions options_;
  Progress progress_;
  BodyRecord record_;
  double stature_ = 0.0;
  Eigen::Vector2d crown_ = Eigen::Vector2d::Zero();  // (x, z) of the vertex
  double top_ = 0.0;        // the crown's smoothed height, floored
  double floorLift_ = 0.0;  // the soles' smoothed height, floored
  bool noisy_ = false;      // the soles' vertices are noisy (a scan's)
  bool flatChest_ = false;  ///< the bust points are the pectoral peaks
  TriangleMesh mesh_;
  BodySweep sweep_;
  Section sagittal_{Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), {}};  ///< the cut by the midline plane x = 0
  std::vector<std::optional<StageTrace>> traces_;  ///< each stage's, from the first measure()
  const BodyMeasurement* replaying_ = nullptr;     ///< what the first measure() gave, while measuredWith() runs
  std::set<std::string> changed_;                  ///< landmarks not where they were for it
  bool everyStage_ = false;                        ///< no stage given again without running
};

void requireAStandingBody(const BodyMeasurement& result) {
  if (result.landmarks.missing.count("crotch") && result.landmarks.missing.count("armpit_left") &&
      result.landmarks.missing.count("armpit_right")) {
    throw InvalidInput("body measurement: neither the crotch nor the armpits were found: the mesh is not a standing body in A-pose (" +
                       result.landmarks.missing.at("crotch") + ")");
  }
}

}  // namespace

BodyMeasurement measureBody(const TriangleMesh& mesh, const BodyMeasurementOptions& options, const Progress& progress) {
  progress.report(0.0, "sections");
  BodyMeasurer measurer(mesh, options, progress);
  BodyMeasurement result = measurer.run();
  requireAStandingBody(result);
  return result;
}

struct MeasuredBody::Impl {
  Impl(const TriangleMesh& mesh, const BodyMeasurementOptions& options, const Progress& progress)
      : measurer(mesh, options, progress), source(&mesh) {}

  BodyMeasurer measurer;
  BodyRecord afterFinding;
  BodyMeasurement found;
  const TriangleMesh* source;
  std::mutex mutex;  // the measurer's record is its working state
};

MeasuredBody::MeasuredBody(const TriangleMesh& mesh, const BodyMeasurementOptions& options, const Progress& progress) {
  progress.report(0.0, "sections");
  impl_ = std::make_unique<Impl>(mesh, options, progress);
  impl_->measurer.find();
  impl_->afterFinding = impl_->measurer.record();
  progress.report(0.7, "measurements");
  impl_->measurer.measure();
  impl_->found = impl_->measurer.record().result;
  impl_->measurer.quiet();
  progress.report(1.0, "done");
  requireAStandingBody(impl_->found);
}

MeasuredBody::~MeasuredBody() = default;
MeasuredBody::MeasuredBody(MeasuredBody&&) noexcept = default;
MeasuredBody& MeasuredBody::operator=(MeasuredBody&&) noexcept = default;

const BodyMeasurement& MeasuredBody::found() const { return impl_->found; }

bool MeasuredBody::isOf(const TriangleMesh& mesh) const { return impl_->source == &mesh; }

BodyMeasurement MeasuredBody::remeasured(const LandmarkSet& landmarks, bool everyStage) const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->measurer.measuredWith(impl_->afterFinding, landmarks, impl_->found, everyStage);
}

}  // namespace sartor::geom
