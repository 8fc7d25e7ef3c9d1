// Measurements re-taken after a landmark is moved by hand, against closed forms on a sphere:
// a surface curve between two points of a great circle changes by R·δ when one moves δ along
// it; a height by the landmark's rise; a breadth is |Δx|; a girth at a new level is the
// circle's there.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_shapes.hpp"

#include "sartor/geom/landmark_remeasure.hpp"

using namespace sartor::geom;

namespace {

Eigen::Vector3d onMeridian(double r, double polar) { return {r * std::sin(polar), r * std::cos(polar), 0.0}; }

TEST(LandmarkRemeasure, EachMethodAgainstTheSpheresClosedForms) {
  constexpr double R = 150.0;
  const TriangleMesh ball = sartor::testing::uvSphere(R, 120, 240);
  // The points on rings of the sphere's vertices: the engine's tape runs between section
  // points (3.9 mm apart here), so points between them would be off by up to half of that.
  const double ring = std::numbers::pi / 120;
  LandmarkSet landmarks;
  landmarks.found["a"] = {onMeridian(R, 16 * ring), 1.0, {}};
  landmarks.found["b"] = {onMeridian(R, 50 * ring), 1.0, {}};
  MeasurementSet set;
  set.values["shoulder_length"] = {500.0, MeasurementMethod::SurfaceCurve, {"a", "b"}, {}};  // the engine's value, whatever its rule
  set.values["stature"] = {1700.0, MeasurementMethod::Height, {"b"}, {}};
  set.values["shoulder_width"] = {std::abs(landmarks.found["a"].position.x() - landmarks.found["b"].position.x()), MeasurementMethod::Breadth, {"a", "b"}, {}};
  // A girth round the sphere at b's level, with its tape.
  std::vector<Eigen::Vector3d> tape;
  const double yb = landmarks.found["b"].position.y(), rb = std::sqrt(R * R - yb * yb);
  for (int i = 0; i <= 64; ++i) tape.emplace_back(rb * std::cos(2 * std::numbers::pi * i / 64), yb, rb * std::sin(2 * std::numbers::pi * i / 64));
  set.values["waist_girth"] = {2 * std::numbers::pi * rb, MeasurementMethod::Girth, {"b"}, tape};
  set.values["neck_base_girth"] = {400.0, MeasurementMethod::ObliqueGirth, {"b"}, {}};

  // b moves δ along the meridian, away from a.
  const double delta = 8 * ring;
  const std::map<std::string, Eigen::Vector3d> previous{{"b", landmarks.found["b"].position}};
  LandmarkSet corrected = landmarks;
  corrected.found["b"].position = onMeridian(R, 50 * ring + delta);
  const Remeasurement r = remeasureAfterMoves(ball, set, corrected, previous);

  const double curve = r.values.at("shoulder_length").valueMm - 500.0;
  std::printf("surface curve %+.3f mm (truth R·δ %+.3f), ", curve, R * delta);
  EXPECT_NEAR(curve, R * delta, 0.001 * R * delta);  // the facets' chords
  const double rise = corrected.found["b"].position.y() - yb;
  std::printf("height %+.3f (rise %+.3f), ", r.values.at("stature").valueMm - 1700.0, rise);
  EXPECT_NEAR(r.values.at("stature").valueMm - 1700.0, rise, 1e-9);
  EXPECT_NEAR(r.values.at("shoulder_width").valueMm, std::abs(corrected.found["a"].position.x() - corrected.found["b"].position.x()), 1e-9);
  const double y = corrected.found["b"].position.y(), truth = 2 * std::numbers::pi * std::sqrt(R * R - y * y);
  std::printf("girth at the new level %.3f (truth %.3f)\n", r.values.at("waist_girth").valueMm, truth);
  EXPECT_NEAR(r.values.at("waist_girth").valueMm, truth, 0.002 * truth);
  EXPECT_EQ(r.notRemeasured, std::vector<std::string>{"neck_base_girth"});
  // A measurement of landmarks that did not move is not in the result.
  EXPECT_EQ(r.values.size(), 4u);
}

}  // namespace
