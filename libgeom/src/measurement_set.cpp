#include "sartor/geom/measurement_set.hpp"

#include <array>

namespace sartor::geom {
namespace {

constexpr std::array<std::pair<MeasurementMethod, std::string_view>, 6> kMethodNames{{
    {MeasurementMethod::Height, "height"},
    {MeasurementMethod::Breadth, "breadth"},
    {MeasurementMethod::Straight, "straight"},
    {MeasurementMethod::Girth, "girth"},
    {MeasurementMethod::ObliqueGirth, "oblique_girth"},
    {MeasurementMethod::SurfaceCurve, "surface_curve"},
}};

using M = MeasurementMethod;

// Names and definitions paraphrased after ISO 8559-1, with the clause where known.
const std::vector<MeasurementDefinition> kKeys{
    {"stature", M::Height, "Stature", "5.1.1", "floor to the vertex, the highest point of the head"},
    {"cervicale_height", M::Height, "Cervicale height", "", "floor to the back neck point, the 7th cervical vertebra"},
    {"waist_height", M::Height, "Waist height", "", "floor to the waist level"},
    {"hip_height", M::Height, "Hip height", "", "floor to the hip level, the greatest rearward protrusion of the buttocks"},
    {"crotch_height", M::Height, "Crotch height", "", "floor to the crotch point"},
    {"knee_height", M::Height, "Knee height", "", "floor to the middle of the kneecap"},
    {"neck_girth", M::ObliqueGirth, "Neck girth", "5.3.2", "round the neck just below the Adam's apple, square to the neck"},
    {"neck_base_girth", M::ObliqueGirth, "Neck base girth", "5.3.3", "round the base of the neck through the back, side and front neck points"},
    {"chest_girth", M::Girth, "Chest girth", "5.3.6", "horizontally at armpit level, over the shoulder blades and under the arms"},
    {"bust_girth", M::Girth, "Bust girth", "5.3.4", "horizontally over the bust points"},
    {"underbust_girth", M::Girth, "Underbust girth", "5.3.8", "horizontally just below the breasts"},
    {"waist_girth", M::Girth, "Waist girth", "5.3.10", "horizontally at the waist level"},
    {"hip_girth", M::Girth, "Hip girth", "5.3.13", "horizontally at the hip level"},
    {"thigh_girth", M::Girth, "Thigh girth", "5.3.20", "the right thigh's widest girth just below the gluteal fold"},
    {"knee_girth", M::Girth, "Knee girth", "", "round the knee at the middle of the kneecap"},
    {"calf_girth", M::Girth, "Calf girth", "", "the largest girth of the calf"},
    {"ankle_girth", M::Girth, "Ankle girth", "", "the smallest girth just above the ankle bones"},
    {"upper_arm_girth", M::ObliqueGirth, "Upper arm girth", "5.3.16", "halfway from the shoulder point to the elbow, square to the arm"},
    {"elbow_girth", M::ObliqueGirth, "Elbow girth", "", "round the elbow over the olecranon"},
    {"wrist_girth", M::ObliqueGirth, "Wrist girth", "5.3.19", "round the wrist at the wrist point"},
    {"armscye_girth", M::ObliqueGirth, "Armscye girth", "5.3.15", "round the armhole over the shoulder point and under the arm"},
    {"shoulder_width", M::Breadth, "Shoulder width (biacromial)", "", "straight between the two shoulder points (biacromial breadth)"},
    {"shoulder_length", M::SurfaceCurve, "Shoulder length", "5.4.1", "from the side neck point to the shoulder point"},
    {"across_back_width", M::SurfaceCurve, "Across back width", "", "across the back between the back armpit fold points"},
    {"across_front_width", M::SurfaceCurve, "Across front width", "5.4.7", "across the front between the front armpit fold points"},
    {"bust_point_to_bust_point", M::Breadth, "Bust point to bust point", "", "horizontal distance between the bust points"},
    {"back_neck_to_waist", M::SurfaceCurve, "Back neck point to waist", "5.4.5", "from the back neck point down the spine to the waist"},
    {"front_neck_to_waist", M::SurfaceCurve, "Front neck point to waist", "5.4.8", "from the front neck point down the front midline to the waist"},
    {"arm_length", M::SurfaceCurve, "Arm length", "5.7.8", "from the shoulder point over the elbow to the wrist"},
    {"inside_leg_length", M::Height, "Inside leg length", "5.1.15", "from the crotch to the floor, vertically"},
    {"outside_leg_length", M::SurfaceCurve, "Outside leg length", "", "from the side waist point over the hip down to the floor"},
    {"total_crotch_length", M::SurfaceCurve, "Total crotch length", "5.4.18", "from the front waist through the crotch to the back waist"},
};

}  // namespace

std::string_view toString(MeasurementMethod method) {
  for (const auto& [m, name] : kMethodNames) {
    if (m == method) return name;
  }
  return "?";
}

std::optional<MeasurementMethod> parseMeasurementMethod(std::string_view name) {
  for (const auto& [m, n] : kMethodNames) {
    if (n == name) return m;
  }
  return std::nullopt;
}

std::optional<double> MeasurementSet::valueMm(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end()) return std::nullopt;
  return it->second.valueMm;
}

const std::vector<MeasurementDefinition>& bodyMeasurementKeys() { return kKeys; }

const MeasurementDefinition* findMeasurement(std::string_view key) {
  for (const auto& d : kKeys) {
    if (d.key == key) return &d;
  }
  return nullptr;
}

}  // namespace sartor::geom
