// The standard mannequin deformed to a user's measurements: the survey table completed by
// regression gives the first body, then Gauss–Newton steps on the section parameters, each
// checked by building the body and measuring it with the project's own engine.
#include "sartor/geom/mannequin_fit.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <cstdlib>
#include <string_view>

#include "mannequin_sections.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

// Our key and the survey column it fills in the table.
struct KeyColumn {
  const char* key;
  const char* column;
};
constexpr KeyColumn kColumns[] = {
    {"stature", "stature"},
    {"cervicale_height", "cervicaleheight"},
    {"waist_height", "waist_height_iso"},
    {"hip_height", "buttockheight"},
    {"crotch_height", "crotchheight"},
    {"inside_leg_length", "crotchheight"},
    {"knee_height", "kneeheightmidpatella"},
    {"neck_girth", "neckcircumference"},
    {"neck_base_girth", "neckcircumferencebase"},
    {"bust_girth", "chestcircumference"},  // the survey's chest is taken over the bust points
    {"underbust_girth", "underbustcircumference"},  // not in ANSUR II: estimated from the bust
    {"waist_girth", "waistcircumference"},
    {"hip_girth", "buttockcircumference"},
    {"thigh_girth", "thighcircumference"},
    {"calf_girth", "calfcircumference"},
    {"ankle_girth", "anklecircumference"},
    {"wrist_girth", "wristcircumference"},
    {"shoulder_width", "biacromialbreadth"},
};

const KeyColumn* columnOf(const std::string& key) {
  for (const KeyColumn& c : kColumns) {
    if (key == c.key) return &c;
  }
  return nullptr;
}

// A girth, by its definition's method (the tolerances and the human range differ).
bool isGirth(const std::string& key) {
  const MeasurementDefinition* d = findMeasurement(key);
  return d && (d->method == MeasurementMethod::Girth || d->method == MeasurementMethod::ObliqueGirth);
}

// A section that a girth steers, on the trunk (y), a leg (y) or the arm (along its axis).
enum class Part { Trunk, Leg, Arm };
struct SectionControl {
  Part part;
  const char* section;  // MannequinSection::name
  const char* key;      // the girth it sets; none for an anchor that keeps its size
  // Where its own girth is not steered, the girth whose change it takes: the neck's base and
  // the jaw go with the neck, or a thicker neck would bulge out past them and its narrowest
  // level (where the engine takes the girth) jump off the neck's section.
  const char* follows = nullptr;
  // Steers the section's width alone: the underbust, whose depth below the breasts makes the
  // fold where the engine takes it (a deeper section fills the fold and the level moves).
  bool widthOnly = false;
  // d girth / d (relative change of the section), of the girth, on the standard bodies: 1 for
  // a girth taken round the section itself; less where only its width changes.
  double sensitivity = 1.0;
  // Not asked for, the section goes with those round it (the underbust between the waist
  // and the bust) instead of keeping its size.
  bool freeUnlessSteered = false;
};
// The chest under the arms has a section of its own between the bust and the armpits
// (steering the armpits' section moved the armpits, and the chest's level with them); the
// thigh is steered at the gluteal fold, whose level the engine reports.
constexpr SectionControl kControls[] = {
    {Part::Trunk, "hip", "hip_girth"},       {Part::Trunk, "waist", "waist_girth"},
    {Part::Trunk, "underbust", "underbust_girth", nullptr, true, 0.55, true},
    {Part::Trunk, "bust", "bust_girth"},       {Part::Trunk, "chest", "chest_girth"},   {Part::Trunk, "armpit", nullptr},
    {Part::Trunk, "acromion", nullptr},
    {Part::Trunk, "neck_base", "neck_base_girth", "neck_girth"}, {Part::Trunk, "neck", "neck_girth"},
    {Part::Trunk, "jaw", nullptr, "neck_girth"},
    {Part::Leg, "ankle", "ankle_girth"},     {Part::Leg, "calf", "calf_girth"},       {Part::Leg, "knee", "knee_girth"},
    {Part::Leg, "thigh", "thigh_girth"},     {Part::Arm, "deltoid", nullptr},  // the arm's top stays inside the shoulder
    {Part::Arm, "upper_arm", "upper_arm_girth"}, {Part::Arm, "elbow", "elbow_girth"},
    {Part::Arm, "wrist", "wrist_girth"},  // the hand grows with the wrist: it must stay the wider
};

// The heights the fit moves: key and the landmark whose y the engine reports for it.
constexpr const char* kSteeredHeights[] = {"knee_height", "crotch_height", "hip_height", "waist_height", "cervicale_height"};
// The lengths that the shape sets (adjustShapes, adjustLengthsBetweenLevels), and those that a
// level sets where the level's own height is not asked for (key, the height that takes its place).
constexpr const char* kSteeredLengths[] = {"bust_point_to_bust_point", "shoulder_length",     "across_back_width",
                                           "across_front_width",       "total_crotch_length", "front_neck_to_waist"};
constexpr std::pair<const char*, const char*> kLevelLengths[] = {{"outside_leg_length", "waist_height"}, {"back_neck_to_waist", "cervicale_height"}};

// A man's bust points are the peaks of flat pectorals: on a broad chest they jump between
// two places 20–30 mm apart as the bust's width changes, so his bust-point breadth is reported,
// not steered.
bool steeredFor(Sex sex, std::string_view key) { return !(sex == Sex::Male && key == "bust_point_to_bust_point"); }

double tolerance(const std::string& key, const MannequinFitOptions& o) { return isGirth(key) ? o.girthTolerance : o.lengthTolerance; }

std::vector<MannequinSection>& sectionsOf(MannequinParameters& p, Part part) {
  return part == Part::Trunk ? p.trunk : part == Part::Leg ? p.leg.sections : p.arm.sections;
}

// Piecewise-linear hat functions over the nodes' heights (a partition of unity, constant
// beyond the end nodes): the weight of node j at height y.
double hat(const std::vector<double>& nodes, size_t j, double y) {
  const size_t n = nodes.size();
  if (y <= nodes.front()) return j == 0 ? 1.0 : 0.0;
  if (y >= nodes.back()) return j == n - 1 ? 1.0 : 0.0;
  for (size_t k = 0; k + 1 < n; ++k) {
    if (y >= nodes[k] && y <= nodes[k + 1]) {
      const double t = (y - nodes[k]) / (nodes[k + 1] - nodes[k]);
      return j == k ? 1.0 - t : j == k + 1 ? t : 0.0;
    }
  }
  return 0.0;
}

constexpr double kLargestStep = 1.0 / 6.0;  // relative change of a section's size per step
constexpr double kLargestShift = 40.0;      // of a level per step (mm)
constexpr double kDamping = 0.05;           // of JᵀJ's diagonal, added to it
constexpr double kDeadband = 0.3;           // of a key's tolerance: a residual inside it is not stepped on
constexpr int kFullSteps = 6;               // builds after which the steps are damped
constexpr double kLateReach = 0.6;          // of each residual, for a damped step
// The depth of a side of the trunk that the across widths set, and of the seat that the
// crotch length sets, of the first body's: a flatter or rounder one is no longer human.
constexpr double kFlattest = 0.55, kRoundest = 1.5;
// The neck base's girth changes 0.4 of its width's relative change and 0.6 of its depth's.
constexpr double kNeckBaseDepthPerWidth = 0.67;

class Fitter {
 public:
  Fitter(const std::map<std::string, double>& requests, const MannequinFitOptions& options) : requests_(requests), options_(options) {}

  // The share of each residual the following steps take (1 at first).
  void setReach(double reach) { reach_ = reach; }

  // One Gauss–Newton step from the body `p` that measured `m`.
  void step(MannequinParameters& p, const BodyMeasurement& m) {
    learnGains(m);
    for (Part part : {Part::Trunk, Part::Leg, Part::Arm}) scaleSections(p, m, part);
    adjustLengths(p, m);
    adjustShapes(p, m);
    moveHeights(p, m);
    adjustLengthsBetweenLevels(p, m);
    keepArmsApart(p);
    alignUpperBack(p.trunk);
  }

  // The requests that the body `m` shows this mannequin cannot reach, with the reason: an
  // across width asked shorter than the straight line between its armpit folds, which the
  // arms' place sets (the shoulder width puts the arms out), once the depth that the width
  // is steered by is down to 0.8 of the first body's: flattening the side only shortens the
  // curve towards that line (and moves the folds a little).
  // Or one whose side of the trunk is already as flat (or as round) as the fit makes it,
  // kFlattest (kRoundest) of the first body's depth there, and still short (long).
  std::map<std::string, std::string> unreachable(const BodyMeasurement& m) const {
    std::map<std::string, std::string> out;
    for (const char* key : {"across_back_width", "across_front_width"}) {
      const auto target = requested(key), measured = m.measurements.valueMm(key), line = foldLine(key, m);
      if (!target || !measured) continue;
      const std::string side = key == std::string("across_back_width") ? "back" : "front";
      std::ostringstream why;
      why.precision(0);
      if (line && *target < *line && deepened(key) < 0.8) {
        why << std::fixed << "asked shorter than the straight line between the armpit folds, " << *line
            << " mm, where this mannequin's arms stand for the shoulder width";
      } else if (const double r = *target - *measured; std::abs(r) > tolerance(key, options_) &&
                                                        (r < 0.0 ? deepened(key) <= kFlattest + 1e-9 : deepened(key) >= kRoundest - 1e-9)) {
        why.precision(2);
        why << std::fixed << "the " << side << " of the trunk at the armpit folds would have to be " << (r < 0.0 ? "flatter" : "rounder")
            << " than " << (r < 0.0 ? kFlattest : kRoundest) << " of the survey body's depth there";
      } else {
        continue;
      }
      out[key] = why.str();
    }
    return out;
  }

  // The straight line across between the armpit folds of an across width's side (mm).
  static std::optional<double> foldLine(const std::string& key, const BodyMeasurement& m) {
    const std::string side = key == "across_back_width" ? "back" : "front";
    const Landmark* l = m.landmarks.find("armpit_fold_" + side + "_left");
    const Landmark* r = m.landmarks.find("armpit_fold_" + side + "_right");
    if (!l || !r) return std::nullopt;
    return std::abs(l->position.x() - r->position.x());
  }

 private:
  // Where a landmark's level moves with the girths (a man's bust on his pectorals) a girth
  // changes more or less than its section: each row of the Jacobian is scaled by what the
  // last step did against what it predicted (a diagonal Broyden update), within 1/4–4.
  void learnGains(const BodyMeasurement& m) {
    for (const auto& [key, before] : pending_) {
      const auto now = m.measurements.valueMm(key);
      if (!now || std::abs(before.second) < 0.5) continue;
      const double ratio = (*now - before.first) / before.second;
      // At most halved or doubled a step, and halved where the step did nothing: one step
      // whose landmark jumped (the arm's length, 4 times the prediction) set the gain to 4, and
      // the steps after it were too small to move the key at all.
      // An across width's folds move with the arms, which other keys' steps move too: its gain
      // stays within 1/2–2 (learnt from those moves it went to 3, and its steps to nothing).
      const bool across = key == "across_back_width" || key == "across_front_width";
      const double lo = across ? 0.5 : 0.25, hi = across ? 2.0 : 4.0;
      if (ratio > 0.1 && ratio < 10.0) gain_[key] = std::clamp(gain(key) * std::clamp(ratio, 0.5, 2.0), lo, hi);
      else if (std::abs(ratio) <= 0.1) gain_[key] = std::clamp(gain(key) * 0.5, lo, hi);
    }
    pending_.clear();
  }
  double deepened(const std::string& key) const {
    const auto it = deepened_.find(key);
    return it == deepened_.end() ? 1.0 : it->second;
  }
  double gain(const std::string& key) const {
    const auto it = gain_.find(key);
    return it == gain_.end() ? 1.0 : it->second;
  }

  std::optional<double> requested(const std::string& key) const {
    const auto it = requests_.find(key);
    return it == requests_.end() ? std::nullopt : std::optional(it->second);
  }

  // Where the engine took a girth, in its part's coordinate (y, or the distance along the
  // arm's axis); none where the landmarks do not say, and the section's own level is used.
  static std::optional<double> levelOf(const std::string& key, const BodyMeasurement& m, const MannequinParameters& p) {
    const auto y = [&](const char* name) -> std::optional<Eigen::Vector3d> {
      const Landmark* l = m.landmarks.find(name);
      return l ? std::optional(l->position) : std::nullopt;
    };
    const auto along = [&](const Eigen::Vector3d& right) {  // the right arm, mirrored onto the left
      const Eigen::Vector3d left(-right.x(), right.y(), right.z());
      return (left - p.arm.origin).dot(p.arm.axis);
    };
    if (key == "hip_girth") return y("hip_back") ? std::optional(y("hip_back")->y()) : std::nullopt;
    if (key == "waist_girth") return y("waist_side_left") ? std::optional(y("waist_side_left")->y()) : std::nullopt;
    if (key == "bust_girth" && y("bust_point_left") && y("bust_point_right")) return 0.5 * (y("bust_point_left")->y() + y("bust_point_right")->y());
    if (key == "underbust_girth" && y("underbust_front")) return y("underbust_front")->y();
    if (key == "chest_girth" && y("armpit_left") && y("armpit_right")) return 0.5 * (y("armpit_left")->y() + y("armpit_right")->y()) - 15.0;
    if (key == "knee_girth" && y("knee_right")) return y("knee_right")->y();
    if (key == "thigh_girth" && y("gluteal_fold_right")) return y("gluteal_fold_right")->y();
    if (key == "neck_girth" && y("neck_front")) return y("neck_front")->y();
    if (key == "wrist_girth" && y("wrist_right")) return along(*y("wrist_right"));
    if (key == "elbow_girth" && y("elbow_right")) return along(*y("elbow_right"));
    if (key == "upper_arm_girth" && y("wrist_right") && y("arm_top_right")) {
      return along(*y("arm_top_right") + 0.175 * (*y("wrist_right") - *y("arm_top_right")));
    }
    return std::nullopt;
  }

  // The girths of one part: J Δ = r with J_ij = m_i φ_j(y_i), Δ_j the relative change of
  // control section j's size and φ_j its hat function over the controlled sections' levels.
  void scaleSections(MannequinParameters& p, const BodyMeasurement& m, Part part) {
    std::vector<MannequinSection>& sections = sectionsOf(p, part);
    std::vector<double> nodes;          // levels of the named sections, increasing
    std::vector<std::string> nodeKeys;  // the key each steers, empty where it stays
    std::vector<std::string> follows;   // the key whose change it takes, where it does not steer
    std::vector<const SectionControl*> controls;
    const auto steers = [&](const char* key) {
      return key && steeredFor(p.sex, key) && requested(key) && m.measurements.valueMm(key);
    };
    for (const SectionControl& c : kControls) {
      if (c.part != part) continue;
      const auto s = std::find_if(sections.begin(), sections.end(), [&](const MannequinSection& x) { return x.name == c.section; });
      if (s == sections.end() || (c.freeUnlessSteered && !steers(c.key))) continue;
      nodes.push_back(s->height), nodeKeys.push_back(steers(c.key) ? c.key : "");
      follows.push_back(!steers(c.key) && steers(c.follows) ? c.follows : "");
      controls.push_back(&c);
    }
    std::vector<size_t> unknowns;
    for (size_t j = 0; j < nodes.size(); ++j) {
      if (!nodeKeys[j].empty()) unknowns.push_back(j);
    }
    if (unknowns.empty()) return;
    // Each node's unknown: its own, that of the key it follows, or none.
    std::vector<std::optional<Eigen::Index>> owner(nodes.size());
    for (size_t j = 0; j < nodes.size(); ++j) {
      for (size_t u = 0; u < unknowns.size(); ++u) {
        const std::string& key = nodeKeys[unknowns[u]];
        if (key == nodeKeys[j] && !key.empty()) owner[j] = static_cast<Eigen::Index>(u);
        if (key == follows[j]) owner[j] = static_cast<Eigen::Index>(u);
      }
    }
    const auto n = static_cast<Eigen::Index>(unknowns.size());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::string& key = nodeKeys[unknowns[i]];
      const double measured = *m.measurements.valueMm(key);
      const double level = levelOf(key, m, p).value_or(nodes[unknowns[i]]);
      for (size_t j = 0; j < nodes.size(); ++j) {
        if (owner[j]) J(i, *owner[j]) += gain(key) * controls[unknowns[i]]->sensitivity * measured * hat(nodes, j, level);
      }
      r(i) = settled(key, *requested(key) - measured);
    }
    // Levenberg–Marquardt's damping (Marquardt's scaling, the diagonal of JᵀJ): two girths
    // taken at nearly one level (a man's chest 10 mm above his bust points, where his arms
    // leave the trunk low) make two nearly equal rows, and the undamped solve grew one section
    // and shrank its neighbour by a sixth each, the chest girth going 170 mm short.
    Eigen::MatrixXd A = J.transpose() * J;
    A.diagonal() *= 1.0 + kDamping;
    Eigen::VectorXd delta = A.ldlt().solve(J.transpose() * r);
    // A step that changes a section by more than a sixth is the linear model's guess far from
    // where it holds: take it in parts (section by section, so that one ill-conditioned
    // section does not hold back the others).
    delta = delta.cwiseMax(-kLargestStep).cwiseMin(kLargestStep);
    const Eigen::VectorXd predicted = J * delta;
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::string& key = nodeKeys[unknowns[i]];
      pending_[key] = {*m.measurements.valueMm(key), predicted(i)};
    }
    std::vector<double> nodeDelta(nodes.size(), 0.0);
    for (size_t j = 0; j < nodes.size(); ++j) {
      if (owner[j]) nodeDelta[j] = delta(*owner[j]);
    }
    const auto factor = [&](double y, bool depth = false) {
      double f = 1.0;
      for (size_t j = 0; j < nodes.size(); ++j) {
        if (!(depth && controls[j]->widthOnly)) f += nodeDelta[j] * hat(nodes, j, y);
      }
      return f;
    };
    if (part == Part::Trunk) {
      // The legs sit in the hips and the arms on the shoulders: they move out as these grow.
      const double hipFactor = factor(sectionNamed(sections, "hip").height);
      const auto acromion = std::find_if(sections.begin(), sections.end(), [](const MannequinSection& s) { return s.name == "acromion"; });
      const MannequinSection& shoulder = *(acromion - 1);
      p.arm.origin.x() += (factor(shoulder.height) - 1.0) * shoulder.halfWidth;
      for (MannequinSection& s : p.leg.sections) s.centreX *= hipFactor;
    }
    // From the neck's base up, each section grows about its back: the nape stays where it is,
    // and with it the straight upper back below it and its bend into the neck (the cervicale).
    const auto neckBase = std::find_if(sections.begin(), sections.end(), [](const MannequinSection& s) { return s.name == "neck_base"; });
    for (auto s = sections.begin(); s != sections.end(); ++s) {
      const double f = factor(s->height), fd = factor(s->height, true), back = backOf(*s);
      s->halfWidth *= f, s->halfDepth *= fd, s->bust *= fd, s->kneecap *= fd;
      if (part == Part::Trunk) s->centreZ = neckBase != sections.end() && s >= neckBase ? s->centreZ + back - backOf(*s) : s->centreZ * fd;
    }
    if (part == Part::Leg) {
      // The thighs must stay apart, or the crotch is not where the legs join.
      for (MannequinSection& s : p.leg.sections) s.centreX = std::max(s.centreX, s.halfWidth + 3.0);
      for (MannequinSection& s : p.foot.sections) s.centreX = p.leg.sections.front().centreX;
    }
  }

  static MannequinSection& sectionNamed(std::vector<MannequinSection>& sections, const char* name) {
    for (MannequinSection& s : sections) {
      if (s.name == name) return s;
    }
    throw InvalidInput(std::string("mannequin fit: the body has no section named ") + name);
  }

  // The shoulder width moves the shoulders and the arms out; the arm's length stretches the
  // arm along its axis below its top (each a derivative of one, or of the length itself).
  void adjustLengths(MannequinParameters& p, const BodyMeasurement& m) {
    const auto residual = [&](const char* key) -> std::optional<double> {
      const auto target = requested(key), measured = m.measurements.valueMm(key);
      if (!target || !measured) return std::nullopt;
      return settled(key, *target - *measured);
    };
    if (const auto r = residual("shoulder_width")) {
      const double half = 0.5 * std::clamp(*r, -40.0, 40.0);
      const auto acromion = std::find_if(p.trunk.begin(), p.trunk.end(), [](const MannequinSection& s) { return s.name == "acromion"; });
      acromion->halfWidth += half;
      (acromion - 1)->halfWidth += 0.5 * half;  // the slope of the shoulder into the armpit
      p.arm.origin.x() += half;
    }
    if (const auto r = residual("arm_length")) {
      // d length / d stretch is about 0.9 of the length (0.84–0.98 on the standard bodies,
      // their arms' girths as they are and 10 % larger): the tape also runs over the
      // shoulder, which the stretch leaves. The factor is learnt as a girth's is.
      const double length = *m.measurements.valueMm("arm_length"), slope = 0.9 * gain("arm_length") * length;
      const double stretch = std::clamp(*r / slope, -0.08, 0.08);
      pending_["arm_length"] = {length, slope * stretch};
      const double k = 1.0 + stretch;
      for (MannequinSection& s : p.arm.sections) {
        if (s.height > 0.0) s.height *= k;
      }
    }
  }

  // The across widths, over the back and the front between the armpit folds: that side's
  // depth of the two sections round the folds' level (the armpit's and the shoulder blades'),
  // the other side's as it is. A deeper back is a longer curve between the folds: 0.7 of the
  // width per relative change on the standard bodies, the front 0.6; the chest girth below
  // moves by a sixth as much, which its own section makes good.
  void acrossWidths(MannequinParameters& p, const BodyMeasurement& m) {
    for (const bool front : {false, true}) {
      const char* key = front ? "across_front_width" : "across_back_width";
      const auto target = requested(key), measured = m.measurements.valueMm(key);
      if (!target || !measured) continue;
      // Out of reach, the width is left as it is: flattening that side further only bends the
      // trunk for nothing.
      if (unreachable(m).count(key)) continue;
      const double d = (front ? 0.6 : 0.7) * gain(key) * *measured;
      double change = std::clamp(settled(key, *target - *measured) / d, -kLargestStep, kLargestStep);
      change = std::clamp(deepened(key) * (1.0 + change), kFlattest, kRoundest) / deepened(key) - 1.0;
      pending_[key] = {*measured, d * change};
      deepened_[key] = deepened(key) * (1.0 + change);
      for (const char* name : {"armpit", "shoulder_blades"}) {
        MannequinSection& s = sectionNamed(p.trunk, name);
        double f = s.halfDepth * (1.0 + s.asymmetry), b = s.halfDepth * (1.0 - s.asymmetry);
        (front ? f : b) *= 1.0 + change;
        s.halfDepth = 0.5 * (f + b), s.asymmetry = (f - b) / (f + b);
      }
    }
  }

  // One step of a key that a shape sets: `apply` gets the relative change c that moves the
  // key by its residual, less `byLevels` (what other steps already move it by), with d key /
  // d c = slope · gain · the key (the slope measured on the standard bodies, the gain learnt
  // as a girth's is), at most kLargestStep.
  template <class Apply>
  void shapeStep(const BodyMeasurement& m, const char* key, double slope, double byLevels, const Apply& apply) {
    const auto target = requested(key), measured = m.measurements.valueMm(key);
    if (!target || !measured) return;
    const double d = slope * gain(key) * *measured;
    const double change = std::clamp(settled(key, *target - *measured - byLevels) / d, -kLargestStep, kLargestStep);
    pending_[key] = {*measured + byLevels, d * change};
    apply(change);
  }

  // The shapes that no girth sets, each by one relative change of a few sections: the
  // bust section's width at the same girth (the bust-point breadth) and the width of the neck's base (the
  // shoulder length, from the side neck point at its side). Each slope, d key /
  // d change of the key, was measured on the standard bodies; it is learnt as a girth's gain
  // is; and the across widths (acrossWidths). (The armscye was tried by the arm's top and
  // by the arm and the armpit set lower: the armpit, where the arm leaves the trunk, and the
  // fold points moved by steps of 20–30 mm, the chest girth under them with them, and a
  // quarter of the grid's fits did not converge.)
  void adjustShapes(MannequinParameters& p, const BodyMeasurement& m) {
    const auto shape = [&](const char* key, double slope, const auto& apply) { shapeStep(m, key, slope, 0.0, apply); };
    const auto named = [&](const char* name) -> MannequinSection& { return sectionNamed(p.trunk, name); };
    if (steeredFor(p.sex, "bust_point_to_bust_point")) shape("bust_point_to_bust_point", 1.4, [&](double c) {
      // The bust section wider and shallower by as much, its girth about the same: the breasts
      // stand further apart. (Their prominence moved the points a quarter as much, and the
      // girths round them as much again.)
      MannequinSection& bust = named("bust");
      const double w = bust.halfWidth;
      bust.halfWidth *= 1.0 + c, bust.halfDepth -= 0.9 * w * c;
    });
    acrossWidths(p, m);
    shape("shoulder_length", -0.38, [&](double c) {
      // The side neck points stand at the sides of the neck's base, where it meets the
      // shoulders: a wider base puts them further out. Its depth (from the nape, which stays)
      // goes the other way by 2/3 as much, which keeps its girth (the girth's own step, on the
      // same section, was undone otherwise). Never narrower than the neck above it, where the
      // side neck points are the neck's own sides and stay (a short man's base went on
      // narrowing to 40 mm, 90 deep), nor wider than 0.8 of the shoulders' top beside it.
      MannequinSection& base = named("neck_base");
      const double lo = 1.05 * named("neck").halfWidth, hi = 0.8 * named("neck_root").halfWidth;
      const double width = std::clamp(base.halfWidth * (1.0 + c), std::min(lo, base.halfWidth), std::max(hi, base.halfWidth));
      c = width / base.halfWidth - 1.0;
      const double back = backOf(base), front = back + 2.0 * base.halfDepth * (1.0 - kNeckBaseDepthPerWidth * c);
      base.halfWidth = width;
      moveFront(base, front);
    });
  }

  // The lengths that run between two levels, steered by a shape once the heights have moved
  // (moveHeights): what the levels' own moves do to them (the front neck to the waist as the
  // front neck point's level less the waist's; the crotch length twice the waist's less the
  // crotch's) is taken off their residuals first, or the first step, which moves the levels
  // most, overshot by 20–40 mm.
  void adjustLengthsBetweenLevels(MannequinParameters& p, const BodyMeasurement& m) {
    const auto level = [&](const char* name) -> std::optional<double> {
      const Landmark* l = m.landmarks.find(name);
      return l ? std::optional(l->position.y()) : std::nullopt;
    };
    const auto waist = level("waist_side_left"), crotch = level("crotch"), neckFront = level("front_neck_point");
    const auto shift = [&](const std::optional<double>& y) { return y ? mapHeight(*y) - *y : 0.0; };
    const auto shape = [&](const char* key, double slope, double byLevels, const auto& apply) { shapeStep(m, key, slope, byLevels, apply); };
    const auto named = [&](const char* name) -> MannequinSection& { return sectionNamed(p.trunk, name); };
    shape("total_crotch_length", 0.6, 2.0 * (shift(waist) - shift(crotch)), [&](double c) {
      // The seat deeper and narrower at the same girths, from between the thighs up to midway
      // to the waist: the tape runs down its front and up its back. Deeper, all of it goes
      // together, so that the greatest protrusion behind (the hip level) stays at the hip
      // section; shallower, its front alone comes in, three times as far (a flatter back let the
      // sections above the hip stand out behind it, and the hip level went 140 mm up to them).
      // Within kFlattest–kRoundest of the first body's depth.
      const double depth = std::clamp(deepened("total_crotch_length") * (1.0 + c), kFlattest, kRoundest);
      const double factor = depth / deepened("total_crotch_length");
      deepened_["total_crotch_length"] = depth;
      const double limit = 0.5 * (named("hip").height + named("waist").height) + 1.0;
      for (MannequinSection& s : p.trunk) {
        if (s.height > limit) continue;
        const double back = backOf(s), front = s.centreZ + s.halfDepth * (1.0 + s.asymmetry);
        if (factor >= 1.0) {
          reshapeKeepingGirth(s, s.centreZ - factor * (s.centreZ - back), s.centreZ + factor * (front - s.centreZ));
        } else {
          reshapeKeepingGirth(s, back, s.centreZ + std::max(0.3, 3.0 * factor - 2.0) * (front - s.centreZ));
        }
      }
    });
    shape("front_neck_to_waist", 0.45, shift(neckFront) - shift(waist), [&](double c) {
      // The bust forward (or back) with its girths as they are, the sections below and above
      // it half as far: the tape from the front neck point over the bust to the waist bulges
      // further out, the neck and the waist staying (the bust and the underbust alone moved
      // the fold under the bust and a man's pectoral peaks by steps). At most a third of the
      // bust's half-depth either way; a woman's a tenth back (further back her breasts flatten
      // and the bust points run in to the midline).
      const double L = *m.measurements.valueMm("front_neck_to_waist"), most = named("bust").halfDepth / 3.0;
      const double forward = std::clamp(forward_ + c * L, p.sex == Sex::Female ? -0.3 * most : -most, most);
      named("bust").centreZ += forward - forward_;
      for (const char* name : {"underbust", "chest"}) named(name).centreZ += 0.5 * (forward - forward_);
      forward_ = forward;
    });
  }

  // The heights: a piecewise-linear map of y through (measured, requested) at each steered
  // level, from the floor to the crown, moves every horizontal section and the arms.
  // A level moves by less than the map where the shape round it changes too (the hip, the
  // greatest protrusion, moves with the girths round it): each level's shift is divided by
  // its gain, learnt as a girth's is. A length that runs from a level moves that level where
  // the level's own height is not asked for (the outside leg the waist, the back length the
  // cervicale).
  void moveHeights(MannequinParameters& p, const BodyMeasurement& m) {
    std::vector<std::pair<double, double>> points{{0.0, 0.0}};
    // The level at `measured` moves by `shift` for `key` (a height, or a length it sets),
    // which changes by its gain for each mm; at most 40 mm a step: a landmark that jumps to
    // another bend must not throw the body out of shape.
    const auto move = [&](const std::string& key, double measured, double shift) {
      shift = std::clamp(shift, -kLargestShift, kLargestShift);
      points.emplace_back(measured, measured + shift);
      if (const auto value = m.measurements.valueMm(key)) pending_[key] = {*value, shift * gain(key)};
      return shift;
    };
    const auto residual = [&](const std::string& key, std::optional<double> target) -> std::optional<double> {
      const auto measured = m.measurements.valueMm(key);
      if (!measured || !target) return std::nullopt;
      return settled(key, *target - *measured);
    };
    const auto height = [&](const std::string& key) { return m.measurements.valueMm(key); };
    // The knee between the floor and the crotch: the legs' sections below and above it stretch
    // apart (the knee section is where the engine finds the kneecap).
    for (const auto& [key, target] : {std::pair{"knee_height", requested("knee_height")},
                                      std::pair{"crotch_height", requested("crotch_height") ? requested("crotch_height") : requested("inside_leg_length")},
                                      std::pair{"hip_height", requested("hip_height")}}) {
      if (const auto r = residual(key, target)) move(key, *height(key), *r / gain(key));
    }
    double waistShift = 0.0;
    if (const auto r = residual("waist_height", requested("waist_height"))) {
      waistShift = move("waist_height", *height("waist_height"), *r / gain("waist_height"));
    } else if (const auto l = residual("outside_leg_length", requested("outside_leg_length")); l && height("waist_height")) {
      waistShift = move("outside_leg_length", *height("waist_height"), *l / gain("outside_leg_length"));
    }
    // A length down to the waist changes with its top less the waist's shift.
    if (const auto r = residual("cervicale_height", requested("cervicale_height"))) {
      move("cervicale_height", *height("cervicale_height"), *r / gain("cervicale_height"));
    } else if (const auto l = residual("back_neck_to_waist", requested("back_neck_to_waist")); l && height("cervicale_height")) {
      move("back_neck_to_waist", *height("cervicale_height"), *l / gain("back_neck_to_waist") + waistShift);
      pending_["back_neck_to_waist"].second -= waistShift * gain("back_neck_to_waist");
    }
    const double crown = m.measurements.valueMm("stature").value_or(p.stature);
    points.emplace_back(crown, requested("stature").value_or(p.stature));
    std::sort(points.begin(), points.end());
    for (size_t k = 1; k < points.size(); ++k) {
      if (!(points[k].second > points[k - 1].second + 20.0)) {
        std::ostringstream s;
        s << "mannequin fit: the requested heights are out of order (" << points[k - 1].second << " mm must be below " << points[k].second
          << " mm by the body's own order: knee, crotch, hip, waist, cervicale, stature)";
        throw InvalidInput(s.str());
      }
    }
    heightMap_ = points;
    const auto map = [&](double y) { return mapHeight(y); };
    // A tilted section's back moves with the map too, so that its tilt stays the body's (a
    // taller neck over the same girths is turned less).
    for (MannequinSection& s : p.trunk) {
      const double back = backLevelOf(s);
      s.height = map(s.height);
      if (s.tilt != 0.0) tiltBackTo(s, map(back));
    }
    for (MannequinSection& s : p.leg.sections) s.height = map(s.height);
    p.arm.origin.y() = map(p.arm.origin.y());
    p.stature = points.back().second;
  }

  // Where the last step's height map puts the level y (mm): piecewise linear through its
  // points; y itself before any step.
  double mapHeight(double y) const {
    const auto& points = heightMap_;
    if (points.size() < 2) return y;
    size_t k = 1;
    while (k + 1 < points.size() && y > points[k].first) ++k;
    const auto& [x0, y0] = points[k - 1];
    const auto& [x1, y1] = points[k];
    return y0 + (y - x0) * (y1 - y0) / (x1 - x0);
  }

  // A residual well inside its tolerance is left alone: a key that is done stays a fixed
  // point for the others' steps instead of being nudged, with them, by its own.
  double settled(const std::string& key, double r) const { return std::abs(r) < kDeadband * tolerance(key, options_) ? 0.0 : reach_ * r; }

  const std::map<std::string, double>& requests_;
  const MannequinFitOptions& options_;
  double reach_ = 1.0;                                        // of each residual, for a step
  std::map<std::string, double> gain_;                        // by key, 1 until a step says otherwise
  std::map<std::string, double> deepened_;                    // across widths, the seat: their depth, of the first body's
  std::vector<std::pair<double, double>> heightMap_;         // the last step's: (measured, requested) levels
  double forward_ = 0.0;                                      // mm: the bust moved forward for the front length
  std::map<std::string, std::pair<double, double>> pending_;  // by key: measured, predicted change
};

void checkRequests(const std::map<std::string, double>& measurements) {
  for (const auto& [key, value] : measurements) {
    if (!findMeasurement(key)) throw InvalidInput("mannequin: \"" + key + "\" is not a body measurement key (sartor-cli measure lists them)");
    const double lo = isGirth(key) ? 50.0 : 20.0;
    if (!(value >= lo && value <= 2500.0)) {
      throw InvalidInput("mannequin: " + key + " = " + std::to_string(value) + " mm is not a human measurement (" + std::to_string(static_cast<int>(lo)) +
                         "–2500 mm)");
    }
  }
}

}  // namespace

const std::vector<std::string>& steeredMeasurementKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k{"stature", "inside_leg_length", "shoulder_width", "arm_length"};
    k.insert(k.end(), std::begin(kSteeredHeights), std::end(kSteeredHeights));
    k.insert(k.end(), std::begin(kSteeredLengths), std::end(kSteeredLengths));
    for (const auto& [length, height] : kLevelLengths) k.emplace_back(length);
    for (const SectionControl& c : kControls) {
      if (c.key) k.emplace_back(c.key);
    }
    return k;
  }();
  return keys;
}

std::map<std::string, double> completedSurveyTable(Sex sex, const std::map<std::string, double>& measurements, const std::filesystem::path& resourcesDir) {
  checkRequests(measurements);
  std::map<std::string, double> table = surveyTable(sex, resourcesDir);
  const auto given = [&](const char* key) {
    const auto it = measurements.find(key);
    return it == measurements.end() ? std::nullopt : std::optional(it->second);
  };
  // Regression through the medians: the ratio of what is given to the median.
  const double stature = table.at("stature");
  const double byStature = given("stature") ? *given("stature") / stature : 1.0;
  const auto ratio = [&](const char* key, const char* column) -> std::optional<double> {
    const auto it = table.find(column);
    if (!given(key) || it == table.end()) return std::nullopt;
    return *given(key) / it->second;
  };
  const auto bust = ratio("bust_girth", "chestcircumference"), waist = ratio("waist_girth", "waistcircumference"),
             hip = ratio("hip_girth", "buttockcircumference");
  double sum = 0.0;
  int n = 0;
  for (const auto& r : {bust, waist, hip}) {
    if (r) sum += *r, ++n;
  }
  const double byGirths = n ? sum / n : byStature;
  std::map<std::string, double> out;
  for (const auto& [column, value] : table) {
    const bool girth = column.find("circumference") != std::string::npos;
    const auto starts = [&](const char* prefix) { return column.rfind(prefix, 0) == 0 && column.find("height") == std::string::npos; };
    double k = girth ? byGirths : byStature;
    // A trunk breadth or depth goes with its own girth, so that its section keeps its shape.
    if (starts("chest")) k = bust.value_or(byGirths);
    if (starts("waist") && column != "waistbacklength") k = waist.value_or(byGirths);
    if (starts("hip") || starts("buttock")) k = hip.value_or(byGirths);
    if (column == "chestcircumference") k = bust.value_or(byGirths);
    if (column == "waistcircumference") k = waist.value_or(byGirths);
    if (column == "buttockcircumference") k = hip.value_or(byGirths);
    out[column] = value * k;
  }
  for (const auto& [key, value] : measurements) {
    if (const KeyColumn* c = columnOf(key); c && !(key == "inside_leg_length" && given("crotch_height"))) out[c->column] = value;
  }
  // The body's levels in their order, given or completed: no body has its waist below its hip.
  const std::pair<const char*, const char*> levels[] = {{"knee_height", "kneeheightmidpatella"}, {"crotch_height", "crotchheight"}, {"hip_height", "buttockheight"},
                                                        {"waist_height", "waist_height_iso"}, {"cervicale_height", "cervicaleheight"},
                                                        {"stature", "stature"}};
  for (size_t k = 1; k < std::size(levels); ++k) {
    const double below = out.at(levels[k - 1].second), above = out.at(levels[k].second);
    if (!(above > below + 20.0)) {
      std::ostringstream s;
      s.precision(0);
      s << std::fixed << "mannequin: the heights are out of order: " << levels[k - 1].first << " " << below << " mm must be below "
        << levels[k].first << " " << above << " mm" << (given(levels[k - 1].first) && given(levels[k].first) ? "" : " (one of them completed from the survey table)");
      throw InvalidInput(s.str());
    }
  }
  return out;
}

MannequinFit fitMannequin(Sex sex, const std::map<std::string, double>& measurements, const MannequinFitOptions& options, const Progress& progress) {
  if (options.maxBuilds < 1) throw InvalidInput("mannequin fit: at least one build is needed");
  const std::map<std::string, double> table = completedSurveyTable(sex, measurements, options.resourcesDir);
  const std::vector<std::string>& steeredKeys = steeredMeasurementKeys();
  const auto steered = [&](const std::string& key) {
    for (const auto& [length, height] : kLevelLengths) {
      if (key == length && measurements.count(height)) return false;  // the height sets the level
    }
    if (!steeredFor(sex, key)) return false;
    return std::find(steeredKeys.begin(), steeredKeys.end(), key) != steeredKeys.end();
  };
  // Requests the engine could not take on the first body: this mannequin's shape does not
  // give them, and they are reported with the reason instead of holding the fit back.
  std::map<std::string, std::string> unmeasurable;
  MannequinFit fit;
  fit.parameters = mannequinFromSurveyTable(sex, table);
  Fitter fitter(measurements, options);
  // The best body so far by the sum of squared errors in tolerances: where the steps do not
  // reach every tolerance (a landmark that jumps between levels), the best one is kept.
  std::optional<MannequinFit> best;
  double bestCost = std::numeric_limits<double>::infinity(), cost = 0.0;
  for (int build = 1;; ++build) {
    const Progress stage = progress.subRange(static_cast<double>(build - 1) / options.maxBuilds, static_cast<double>(build) / options.maxBuilds);
    stage.report(0.0, "building the body");
    // A step whose body cannot be built (one part run into another, a section shrunk to
    // nothing) or is no standing body any more ends the fit at the best body built before it:
    // what was reached is kept, not lost with an error.
    std::string failed;
    try {
      fit.mesh = buildMannequin(fit.parameters, options.chordalTolerance, options.maxEdgeLength);
    } catch (const InvalidInput& e) {
      failed = std::string("no body of these proportions can be built (") + e.what() + ")";
    }
    if (failed.empty()) {
      stage.report(0.7, "measuring it");
      try {
        fit.measurement = measureBody(fit.mesh);
      } catch (const InvalidInput& e) {
        failed = std::string("the body built cannot be measured (") + e.what() + ")";
      }
    }
    if (!failed.empty()) {
      if (!best) throw InvalidInput("mannequin: " + failed + ": check the requested measurements against each other");
      auto errors = std::move(fit.largestErrors);
      fit = std::move(*best);
      fit.builds = build - 1, fit.largestErrors = std::move(errors), fit.converged = false;
      fit.stopped = "build " + std::to_string(build) + ": " + failed + "; the best body before it is kept";
      best.reset();
      break;
    }
    if (build == 1) {
      for (const auto& [key, why] : fit.measurement.measurements.notMeasured) {
        if (measurements.count(key)) unmeasurable[key] = why;
      }
    }
    fit.builds = build;
    const std::map<std::string, std::string> held = fitter.unreachable(fit.measurement);
    fit.converged = true;
    cost = 0.0;
    std::pair<std::string, double> largest{"", 0.0};
    for (const auto& [key, value] : measurements) {
      if (!steered(key) || unmeasurable.count(key) || held.count(key)) continue;
      const auto achieved = fit.measurement.measurements.valueMm(key);
      const double error = achieved ? *achieved - value : std::numeric_limits<double>::infinity();
      if (!(std::abs(error) <= tolerance(key, options))) fit.converged = false;
      cost += achieved ? std::pow(error / tolerance(key, options), 2) : 1e6;
      if (std::abs(error) > std::abs(largest.second) || largest.first.empty()) largest = {key, error};
    }
    fit.largestErrors.push_back(largest);
    if (fit.converged || build == options.maxBuilds) break;
    if (cost <= bestCost) best = fit, bestCost = cost;
    // A fit still short of every tolerance after kFullSteps builds is circling the answer, its
    // landmarks moving by steps (a bust level by a sweep level, a fold with the shape round
    // it): the steps from there take kLateReach of each residual, and settle (the grid's
    // broad-shouldered man, whose bust went on missing by 3 mm, is reached; the builds stay
    // 4.9 a body on average).
    if (build >= kFullSteps) fitter.setReach(kLateReach);
    fitter.step(fit.parameters, fit.measurement);
  }
  if (best && !fit.converged && bestCost < cost) {
    // The last step made it worse: keep the best body.
    const int builds = fit.builds;
    auto errors = std::move(fit.largestErrors);
    fit = std::move(*best);
    fit.builds = builds, fit.largestErrors = std::move(errors);
  }
  progress.report(1.0, "done");
  for (const auto& [key, value] : measurements) fit.measurements[key].requestedMm = value;
  for (const auto& [key, value] : fit.measurement.measurements.values) fit.measurements[key].achievedMm = value.valueMm;
  for (auto& [key, m] : fit.measurements) m.steered = steered(key) && m.requestedMm.has_value() && !unmeasurable.count(key);
  for (const auto& [key, why] : unmeasurable) fit.measurements[key].notMeasured = why;
  for (const auto& [key, why] : fitter.unreachable(fit.measurement)) fit.measurements[key].unreachable = why, fit.converged = false;
  return fit;
}

}  // namespace sartor::geom
