// The default mannequins: survey medians (resources/mannequin/*.json) turned into sections by
// fixed rules of proportion. The rules place each section at a survey height and give it the
// survey's breadth, depth and girth there; the sections between are interpolated.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "mannequin_sections.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

constexpr double kPi = std::numbers::pi;
// How far inside the acromion section's outermost point the engine finds the shoulder point
// (the corner of the shoulder's top profile), of the stature: a man's squarer shoulder
// rounds into the arm farther in.
double acromionInset(Sex sex) { return sex == Sex::Female ? 0.0068 : 0.0085; }

// A measurement of the table, or, where the table lacks the column, an estimate from the
// female ANSUR II medians' proportions (to the stature or to a girth), so that a table with
// only the main columns (MEASUREMENTS.md §4 for men) still makes a whole body.
class Table {
 public:
  explicit Table(std::map<std::string, double> values) : values_(std::move(values)) {}
  double operator()(const std::string& key, double estimate) const {
    const auto it = values_.find(key);
    return it == values_.end() ? estimate : it->second;
  }
  double operator()(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) throw FileError("mannequin proportions: the table has no \"" + key + "\", which is required");
    return it->second;
  }

 private:
  std::map<std::string, double> values_;
};

MannequinSection section(double height, double halfWidth, double halfDepth, double asymmetry = 0.0, double centreZ = 0.0) {
  MannequinSection s;
  s.height = height, s.halfWidth = halfWidth, s.halfDepth = halfDepth, s.asymmetry = asymmetry, s.centreZ = centreZ;
  return s;
}

MannequinSection withGirth(MannequinSection s, double girth) {
  s.squareness = squarenessForGirth(s, girth);
  return s;
}

// An elliptic section of the given girth and depth/width ratio.
MannequinSection oval(double height, double girth, double aspect, double asymmetry = 0.0, double centreX = 0.0, double centreZ = 0.0) {
  const Eigen::Vector2d ab = ellipseAxesForGirth(girth, aspect);
  MannequinSection s = section(height, ab.x(), ab.y(), asymmetry, centreZ);
  s.centreX = centreX;
  return s;
}

MannequinSection lerp(const MannequinSection& a, const MannequinSection& b, double t, double height) {
  const auto mix = [t](double p, double q) { return p + t * (q - p); };
  MannequinSection s;
  s.height = height;
  s.centreX = mix(a.centreX, b.centreX), s.centreZ = mix(a.centreZ, b.centreZ);
  s.halfWidth = mix(a.halfWidth, b.halfWidth), s.halfDepth = mix(a.halfDepth, b.halfDepth);
  s.asymmetry = mix(a.asymmetry, b.asymmetry), s.squareness = mix(a.squareness, b.squareness);
  s.tilt = mix(a.tilt, b.tilt), s.sag = mix(a.sag, b.sag);
  return s;
}

std::vector<MannequinSection> trunkSections(const Table& m, Sex sex) {
  const double h = m("stature");
  const bool female = sex == Sex::Female;
  const double crotch = m("crotchheight"), hipY = m("buttockheight"), waistY = m("waist_height_iso");
  const double chestY = m("chestheight", (female ? 0.719 : 0.722) * h), axillaY = m("axillaheight", 0.758 * h);
  const double acromialY = m("acromialheight", 0.819 * h), cervicaleY = m("cervicaleheight");
  const double chestGirth = m("chestcircumference"), waistGirth = m("waistcircumference"), hipGirth = m("buttockcircumference");
  // The shoulder point is the corner of the top profile, inside the acromion section's
  // outermost point by about 0.005 of the stature.
  const double shoulder = 0.5 * m("biacromialbreadth") + acromionInset(sex) * h;
  const double chestD = 0.5 * m("chestdepth", 0.261 * chestGirth);
  const MannequinSection hip = withGirth(section(hipY, 0.5 * m("hipbreadth", 0.3466 * hipGirth), 0.5 * m("buttockdepth", 0.2268 * hipGirth), -0.1), hipGirth);
  const MannequinSection waist = withGirth(section(waistY, 0.5 * m("waistbreadth", 0.350 * waistGirth), 0.5 * m("waistdepth", 0.245 * waistGirth), female ? 0.0 : 0.05), waistGirth);
  // The survey's chest girth is taken over the bust points: the bust section. A woman's has
  // breasts standing forward of it (GarmentCode's mean woman: underbust 0.83 of the bust).
  MannequinSection chest = section(chestY, 0.5 * m("chestbreadth", 0.285 * chestGirth), chestD, female ? 0.05 : 0.05);
  // A man's pectorals stand forward a little, 0.13 of the chest's half-depth: his bust points
  // are their peaks and his underbust is taken 0.035 of the stature below them; at 0.1 a fit
  // of the tall, broad-shouldered man of the grid did not settle his underbust.
  chest.bust = (female ? 0.2 : 0.13) * chestD;
  chest = withGirth(chest, chestGirth);
  // Above the waist, whose level is the trunk's narrowest.
  const double underbustGirth = m("underbustcircumference", std::max((female ? 0.83 : 0.905) * chestGirth, waistGirth + 0.05 * chestGirth));

  std::vector<MannequinSection> t;
  // The bottom closes like a bowl between the thighs: the legs, lofted apart, fill its sides.
  t.push_back(section(crotch + 0.15 * (hipY - crotch), 0.25 * hip.halfWidth, 0.55 * hip.halfDepth, -0.1));
  t.push_back(lerp(hip, hip, 0.0, crotch + 0.55 * (hipY - crotch)));
  t.back().halfWidth *= 0.97, t.back().halfDepth *= 0.95;
  t.push_back(hip), t.back().name = "hip";
  // A section a little narrower just above the hip keeps the loft's greatest girth at the
  // hip section's own level (the next one is far above, and the loft would bulge towards it).
  MannequinSection nearHip = hip;
  nearHip.halfWidth *= 0.99, nearHip.halfDepth *= 0.95, nearHip.height = hipY + 0.45 * (hipY - crotch);
  t.push_back(nearHip);
  t.push_back(lerp(hip, waist, 0.45, 0.5 * (hipY + waistY)));
  // The natural waist is the trunk's narrowest level: a section a little wider just below and
  // above it keeps the loft's least girth at the waist section's own level.
  MannequinSection nearWaist = waist;
  nearWaist.halfWidth *= 1.012, nearWaist.halfDepth *= 1.012, nearWaist.height = waistY - 0.025 * h;
  t.push_back(nearWaist);
  t.push_back(waist), t.back().name = "waist";
  nearWaist.height = waistY + 0.025 * h;
  t.push_back(nearWaist);
  // The underbust, at the level the measurement takes it when no fold shows (0.035 of the
  // stature below the bust): a section of its own, so that a fit can set that girth alone.
  MannequinSection underbust = lerp(waist, chest, 0.5, chestY - 0.035 * h);
  underbust.bust = 0.0, underbust.name = "underbust";
  t.push_back(withGirth(underbust, underbustGirth));
  t.push_back(chest), t.back().name = "bust";
  MannequinSection armpit = chest;
  armpit.height = axillaY, armpit.halfDepth *= 0.92, armpit.asymmetry = 0.05, armpit.bust *= 0.3;
  armpit.name = "armpit";
  // The chest under the arms, where the measurement takes it (just below the armpits): a
  // section of its own between the bust and the armpits, so that a fit can set that girth.
  MannequinSection underArms = lerp(chest, armpit, 0.75, chestY + 0.75 * (axillaY - chestY));
  underArms.bust = chest.bust + 0.75 * (armpit.bust - chest.bust), underArms.name = "chest";
  t.push_back(underArms);
  t.push_back(armpit);
  // The shoulders: wide enough at the acromion that the arm's top lies inside the trunk.
  t.push_back(section(0.5 * (axillaY + acromialY), chest.halfWidth + 0.6 * (shoulder - chest.halfWidth), 0.8 * chestD, 0.0, -0.05 * chestD));
  t.back().squareness = 0.3, t.back().name = "shoulder_blades";
  // The upper back leans forward in a straight line from the shoulder blades to the neck's
  // base (alignUpperBack), whose back is the nape, where the neck stands up from it.
  const double nape = -0.5 * chestD;
  t.push_back(section(acromialY - 0.01 * h, shoulder + 0.003 * h, 0.55 * chestD, 0.0, -0.1 * chestD));
  t.back().squareness = 0.3, t.back().name = "acromion";
  // The neck's base is a tilted loop, high at the cervicale and low at the front neck point,
  // and the side neck points lie between, low in their fillets (ANSUR II's median woman:
  // cervicale 1393 mm, suprasternale 1327 mm; on the GarmentCode woman the side neck points
  // are 14 mm below the line between those two and the shoulders fall 18° from them). The
  // shoulders' top beside the neck and the neck's base are turned about the width axis so,
  // and their sides sag. (Lofted level, the neck met the shoulders at one height all round,
  // the side neck points 20 mm above the cervicale, no tilted loop ran round the neck there
  // and the shoulders fell 32°.) Each tilt is set by the levels its ends stand at, not by an
  // angle, so that a shorter body of the same girths keeps the notch under its neck.
  const double suprasternaleY = m("suprasternaleheight", cervicaleY - 0.041 * h), sag = 0.012 * h;
  // The neck upright above the cervicale, a little forward of the line: the nape's hollow
  // above it is then clearly the back's most forward point, under which the engine looks for
  // the cervicale.
  MannequinSection neck = oval(cervicaleY + 0.026 * h, m("neckcircumference"), 0.95, 0.0, 0.0, -0.03 * chestD);
  neck.name = "neck", neck.tilt = 0.2;
  moveBack(neck, nape + 0.03 * chestD);
  // The neck base's and the shoulders' fronts stand a little behind the neck's front, which
  // leans out over them to the throat; the front neck point's notch is where they meet the
  // top of the chest.
  const double neckFront = neck.centreZ + neck.halfDepth * (1.0 + neck.asymmetry) - 0.06 * chestD;
  // The top of the chest stands out 0.2 of the chest's half-depth in front of that, so that
  // its front bends into the neck at a notch: on the men, whose chest top stood no further
  // forward than the neck, the neck base's plane through the front neck point lay along the
  // top of the chest and took in 30-50 mm of it.
  {
    MannequinSection& top = t.back();
    const double front = neckFront + 0.2 * chestD;
    if (top.centreZ + top.halfDepth * (1.0 + top.asymmetry) < front) moveFront(top, front);
  }
  // The shoulders' top beside the neck: its front in line with the neck base's, the notch's
  // (a front behind that, or standing out of it, made a second notch or a bump, and the
  // front neck point jumped between them); just under the suprasternale.
  t.push_back(section(cervicaleY - 0.024 * h, 0.56 * shoulder, 0.4 * chestD, 0.0, -0.1 * chestD)), t.back().name = "neck_root";
  t.back().sag = sag;
  moveFront(t.back(), neckFront);
  t.back().tilt = std::atan2(t.back().height - (suprasternaleY - 0.004 * h), t.back().halfDepth * (1.0 + t.back().asymmetry));
  // Neck and head: the head proportions (breadth, length, girth) of the female medians.
  const double headHeight = 0.13 * h, chin = h - headHeight;
  const double headBreadth = m("headbreadth", 0.0904 * h), headLength = m("headlength", 0.1168 * h);
  const double headGirth = m("headcircumference", 0.3444 * h);
  // The neck's base from the nape, at the cervicale's level, to that front; its width gives
  // the tilted loop 0.96 of the survey's girth (the loop's depth is the section's over
  // cos(tilt); the engine's loop, through the notch below, is the rest). An oval of the
  // girth at the nape had its front recessed behind the neck's: a second notch, to which the
  // front neck point jumped.
  MannequinSection base = section(cervicaleY - 0.012 * h, 0.0, 0.0);
  base.name = "neck_base", base.sag = sag;
  {
    base.halfDepth = 0.5 * (neckFront - nape), base.centreZ = 0.5 * (neckFront + nape);
    tiltBackTo(base, cervicaleY + 0.004 * h);
    base.halfWidth = semiAxisForGirth(0.96 * m("neckcircumferencebase"), base.halfDepth / std::cos(base.tilt));
  }
  t.push_back(base);
  t.push_back(neck);
  const double jawY = std::max(chin + 0.12 * headHeight, cervicaleY + 0.04 * h);
  const double front = 0.475 * headLength, back = 0.3 * headLength;
  t.push_back(section(jawY, 0.42 * headBreadth, 0.5 * (front + back), (front - back) / (front + back), 0.0)), t.back().name = "jaw";
  const MannequinSection head = withGirth(section(chin + 0.5 * headHeight, 0.5 * headBreadth, 0.5 * headLength, 0.0, 0.1 * headLength), headGirth);
  t.push_back(head);
  t.push_back(head), t.back().height = chin + 0.78 * headHeight, t.back().halfWidth *= 0.93, t.back().halfDepth *= 0.9;
  t.back().centreZ *= 0.7;
  t.push_back(head), t.back().height = chin + 0.93 * headHeight, t.back().halfWidth *= 0.65, t.back().halfDepth *= 0.65;
  t.back().centreZ *= 0.5;
  t.push_back(head), t.back().height = h - 0.002 * h, t.back().halfWidth *= 0.2, t.back().halfDepth *= 0.2;
  t.back().centreZ *= 0.3;
  alignUpperBack(t);
  return t;
}

MannequinLimb legLimb(const Table& m, const MannequinSection& hip) {
  const double h = m("stature"), crotch = m("crotchheight"), hipY = m("buttockheight"), knee = m("kneeheightmidpatella");
  const double thigh = m("thighcircumference"), calf = m("calfcircumference"), ankle = m("anklecircumference");
  const double lowerThigh = m("lowerthighcircumference", 0.65 * thigh);
  const double xTop = 0.54 * hip.halfWidth, xKnee = 0.47 * hip.halfWidth, xAnkle = 0.45 * hip.halfWidth;
  MannequinLimb leg;  // the default frame: horizontal sections, height = y
  auto& s = leg.sections;
  s.push_back(oval(0.012 * h, 0.9 * ankle, 1.1, 0.0, xAnkle));
  s.push_back(oval(m("lateralmalleolusheight", 0.0387 * h), 1.12 * ankle, 1.1, 0.0, xAnkle));
  s.push_back(oval(0.065 * h, ankle, 1.15, -0.1, xAnkle)), s.back().name = "ankle";
  s.push_back(oval(0.14 * h, 0.5 * (ankle + calf), 1.1, -0.1, 0.5 * (xAnkle + xKnee)));
  s.push_back(oval(0.21 * h, calf, 1.08, -0.15, 0.5 * (xAnkle + xKnee) + 0.3 * (xKnee - xAnkle), -0.02 * calf)), s.back().name = "calf";
  // The kneecap, by which the engine finds the knee (MEASUREMENTS.md: the bump on the leg's
  // front profile), stands 0.15 of the knee's half-depth forward (9 mm on the median bodies):
  // less, and the leg's own bend round the knee section pulls the bump that the engine finds
  // towards the median proportion (a knee 40 mm off it was found 6-7 mm towards it; now 3-4).
  // The girth of 0.97 of the calf's is the knee's without it (with it, 2 % more).
  s.push_back(oval(knee, 0.97 * calf, 1.0, 0.0, xKnee)), s.back().name = "knee";
  s.back().kneecap = 0.15 * s.back().halfDepth;
  s.push_back(oval(knee + 0.06 * h, lowerThigh, 1.05, 0.0, xKnee + 0.25 * (xTop - xKnee)));
  s.push_back(oval(knee + 0.55 * (crotch - knee), lowerThigh + 0.6 * (thigh - lowerThigh), 1.15, 0.0, xKnee + 0.6 * (xTop - xKnee)));
  // The thighs are deeper than wide so that, side by side, they stay apart below the crotch.
  s.push_back(oval(crotch - 0.03 * h, thigh, 1.25, 0.0, xTop)), s.back().name = "thigh";
  s.push_back(oval(crotch, 0.98 * thigh, 1.25, 0.0, xTop));
  // Above the crotch the leg shrinks into the trunk, where the union hides it.
  MannequinSection top = s.back();
  // Nearly full width at first, so that the thigh runs on into the hip without a notch.
  top.height = crotch + 0.5 * (hipY - crotch), top.halfWidth *= 0.92, top.halfDepth *= 0.8, top.centreX *= 0.96;
  s.push_back(top);
  top.height = hipY + 0.02 * h, top.halfWidth *= 0.55, top.halfDepth *= 0.6, top.centreX *= 0.85;
  s.push_back(top);
  return leg;
}

MannequinLimb footLimb(const Table& m, double xAnkle) {
  const double h = m("stature"), length = m("footlength", 0.1513 * h), breadth = m("footbreadthhorizontal", 0.0572 * h);
  MannequinLimb foot;
  foot.axis = Eigen::Vector3d::UnitZ(), foot.widthAxis = Eigen::Vector3d::UnitX(), foot.depthAxis = Eigen::Vector3d::UnitY();
  // (position along the foot, half-breadth, sole height, top height), as fractions of length
  // and breadth, heel to toe; the depth axis runs up, so centreZ is the height of the centre.
  const double rows[][4] = {{-0.22, 0.2, 0.06, 0.16}, {-0.17, 0.33, 0.01, 0.3},  {-0.05, 0.36, 0.004, 0.39},
                            {0.2, 0.45, 0.004, 0.26}, {0.45, 0.5, 0.004, 0.18}, {0.65, 0.48, 0.004, 0.12},
                            {0.74, 0.38, 0.012, 0.1}, {0.78, 0.2, 0.03, 0.075}};
  for (const auto& r : rows) {
    MannequinSection s = section(r[0] * length, r[1] * breadth, 0.5 * (r[3] - r[2]) * length);
    s.centreX = xAnkle, s.centreZ = 0.5 * (r[2] + r[3]) * length, s.squareness = 0.3;
    foot.sections.push_back(s);
  }
  return foot;
}

MannequinLimb armLimb(const Table& m, double shoulder, double acromialY) {
  const double h = m("stature");
  const double biceps = m("bicepscircumferenceflexed"), forearm = m("forearmcircumferenceflexed", 0.865 * biceps);
  const double wrist = m("wristcircumference");
  const double upper = m("acromionradialelength", 0.1913 * h), lower = m("radialestylionlength", 0.1479 * h);
  const double handLength = m("handlength", 0.1107 * h), handBreadth = m("handbreadth", 0.048 * h);
  constexpr double kAngle = 38.0 * kPi / 180.0;  // A-pose: the arm's angle from the vertical
  MannequinLimb arm;
  arm.origin = {shoulder - 0.025 * h, acromialY - 0.04 * h, -0.01 * h};
  arm.axis = {std::sin(kAngle), -std::cos(kAngle), 0.0};
  arm.widthAxis = {std::cos(kAngle), std::sin(kAngle), 0.0};
  arm.depthAxis = Eigen::Vector3d::UnitZ();
  const double deltoid = 1.15 * biceps / (2.0 * kPi);
  auto& s = arm.sections;
  s.push_back(section(-0.3 * deltoid, 0.7 * deltoid, 0.7 * deltoid));
  s.push_back(section(0.0, deltoid, 0.95 * deltoid)), s.back().name = "deltoid";
  s.push_back(oval(0.25 * upper, 0.95 * biceps, 1.05)), s.back().name = "upper_arm";  // relaxed: below the flexed girth
  s.push_back(oval(0.55 * upper, 0.92 * biceps, 1.05));
  s.push_back(oval(upper, 0.8 * biceps, 1.1)), s.back().name = "elbow";
  s.push_back(oval(upper + 0.3 * lower, forearm, 1.15));
  s.push_back(oval(upper + lower, wrist, 1.3)), s.back().name = "wrist";
  // A mitt hand, palm towards the thigh: thin along the width axis, broad along z.
  const double wristT = upper + lower;
  const double hand[][3] = {{0.25, 0.16, 0.5}, {0.55, 0.15, 0.5}, {0.85, 0.12, 0.42}, {0.95, 0.09, 0.32}, {1.0, 0.04, 0.14}};
  for (const auto& r : hand) {
    s.push_back(section(wristT + r[0] * handLength, r[1] * handBreadth, r[2] * handBreadth));
    s.back().squareness = 0.3;
  }
  s[s.size() - 5].name = "hand";
  return arm;
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError("mannequin proportions: cannot open " + path.string() + " (the resources directory is wrong or incomplete)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw FileError("mannequin proportions: " + path.string() + " is not valid JSON: " + e.what());
  }
}

}  // namespace

std::filesystem::path defaultResourcesDir() {
  // SARTOR_RESOURCES moves them (an installed or copied program); else the source tree's.
  if (const char* dir = std::getenv("SARTOR_RESOURCES"); dir && *dir) return dir;
  return SARTOR_RESOURCES_DIR;
}

std::map<std::string, double> surveyTable(Sex sex, const std::filesystem::path& resourcesDir) {
  const std::filesystem::path path = resourcesDir / "mannequin" / (sex == Sex::Female ? "female.json" : "male.json");
  const nlohmann::json doc = readJson(path);
  std::map<std::string, double> values;
  try {
    for (const auto& [key, value] : doc.at("measurements").items()) values[key] = value.get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw FileError("mannequin proportions: " + path.string() + ": \"measurements\" must map column names to numbers (" + e.what() + ")");
  }
  return values;
}

MannequinParameters defaultMannequin(Sex sex, const std::filesystem::path& resourcesDir) {
  return mannequinFromSurveyTable(sex, surveyTable(sex, resourcesDir));
}

MannequinParameters mannequinFromSurveyTable(Sex sex, const std::map<std::string, double>& values) {
  const Table m(values);
  MannequinParameters p;
  p.sex = sex;
  p.stature = m("stature");
  p.sourceMeasurements = values;
  p.trunk = trunkSections(m, sex);
  const MannequinSection& hip = *std::find_if(p.trunk.begin(), p.trunk.end(), [](const MannequinSection& s) { return s.name == "hip"; });
  p.leg = legLimb(m, hip);
  p.foot = footLimb(m, p.leg.sections.front().centreX);
  p.arm = armLimb(m, 0.5 * m("biacromialbreadth") + acromionInset(sex) * p.stature, m("acromialheight", 0.819 * p.stature));
  keepArmsApart(p);
  return p;
}

namespace {

// The body's half-breadth at height y: the trunk's and the leg's outer side, each linear
// between its sections.
double outerHalfBreadth(const MannequinParameters& p, double y) {
  const auto across = [y](const std::vector<MannequinSection>& sections, bool offset) {
    for (size_t k = 0; k + 1 < sections.size(); ++k) {
      const MannequinSection& a = sections[k];
      const MannequinSection& b = sections[k + 1];
      if (y < a.height || y > b.height) continue;
      const double t = (y - a.height) / (b.height - a.height);
      const double outerA = (offset ? a.centreX : 0.0) + a.halfWidth, outerB = (offset ? b.centreX : 0.0) + b.halfWidth;
      return outerA + t * (outerB - outerA);
    }
    return 0.0;
  };
  return std::max(across(p.trunk, false), across(p.leg.sections, true));
}

// The least gap (mm) between the arm's inner side and the body beside it, from the elbow down.
double armGap(const MannequinParameters& p) {
  double gap = 1e300;
  const MannequinLimb& arm = p.arm;
  const auto elbow = std::find_if(arm.sections.begin(), arm.sections.end(), [](const MannequinSection& s) { return s.name == "elbow"; });
  for (auto s = elbow == arm.sections.end() ? arm.sections.begin() : elbow; s != arm.sections.end(); ++s) {
    const Eigen::Vector3d c = arm.origin + s->height * arm.axis + s->centreX * arm.widthAxis + s->centreZ * arm.depthAxis;
    gap = std::min(gap, c.x() - s->halfWidth * std::abs(arm.widthAxis.x()) - outerHalfBreadth(p, c.y()));
  }
  return gap;
}

}  // namespace

void keepArmsApart(MannequinParameters& p, double gap) {
  // Turn the arm out about its origin (in the frontal plane) a degree at a time.
  const Eigen::AngleAxisd step(std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ());
  for (int degrees = 0; degrees < 30 && armGap(p) < gap; ++degrees) {
    p.arm.axis = step * p.arm.axis, p.arm.widthAxis = step * p.arm.widthAxis;
  }
}

MannequinParameters scaledToStature(const MannequinParameters& parameters, double stature) {
  if (!(stature > 0.0)) throw InvalidInput("mannequin: a stature must be positive, not " + std::to_string(stature));
  const double k = stature / parameters.stature;
  MannequinParameters p = parameters;
  p.stature = stature;
  const auto scale = [k](std::vector<MannequinSection>& sections) {
    for (auto& s : sections) s.height *= k, s.centreX *= k, s.centreZ *= k, s.halfWidth *= k, s.halfDepth *= k, s.kneecap *= k;
  };
  scale(p.trunk);
  for (MannequinLimb* limb : {&p.leg, &p.foot, &p.arm}) limb->origin *= k, scale(limb->sections);
  return p;
}

}  // namespace sartor::geom
