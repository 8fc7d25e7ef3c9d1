// The mannequin deformed to measurements: fitted, then measured by the same engine, it gives
// back what was asked within 2 mm for girths and 3 mm for lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>
#include <string>

#include "sartor/geom/error.hpp"
#include "sartor/geom/mannequin_fit.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/mesh_validation.hpp"

using namespace sartor::geom;

namespace {


void printFit(const char* title, const MannequinFit& fit, double ms) {
  std::printf("%s: %d builds, %.0f ms, %s; largest error after each build:", title, fit.builds, ms, fit.converged ? "converged" : "NOT converged");
  for (const auto& [key, error] : fit.largestErrors) std::printf(" %s %+.1f", key.c_str(), error);
  std::printf("\n");
  for (const auto& [key, m] : fit.measurements) {
    if (!m.requestedMm) continue;
    std::printf("  %-18s %9.1f %9.1f %+7.2f%s\n", key.c_str(), *m.requestedMm, m.achievedMm.value_or(NAN),
                m.achievedMm.value_or(NAN) - *m.requestedMm, m.steered ? "" : "  (not steered)");
  }
}

bool isGirthKey(const std::string& key) {
  const MeasurementDefinition* d = findMeasurement(key);
  return d && (d->method == MeasurementMethod::Girth || d->method == MeasurementMethod::ObliqueGirth);
}

// Fits `request`, prints the fit, and expects it converged with every key steered and within
// its tolerance (2 mm for a girth, 3 mm for a length).
void expectFitted(Sex sex, const std::map<std::string, double>& request, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  const MannequinFit fit = fitMannequin(sex, request);
  printFit(what.c_str(), fit, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  EXPECT_TRUE(fit.converged) << what;
  for (const auto& [key, value] : request) {
    EXPECT_TRUE(fit.measurements.at(key).steered) << what << " " << key;
    EXPECT_NEAR(fit.measurements.at(key).achievedMm.value_or(NAN), value, isGirthKey(key) ? 2.0 : 3.0) << what << " " << key;
  }
}

}  // namespace

TEST(MannequinFit, AWomanOfGivenStatureAndTrunkGirths) {
  const std::map<std::string, double> request{{"stature", 1700.0}, {"bust_girth", 1000.0}, {"waist_girth", 800.0}, {"hip_girth", 1050.0}};
  const auto start = std::chrono::steady_clock::now();
  const MannequinFit fit = fitMannequin(Sex::Female, request);
  printFit("female", fit, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  EXPECT_TRUE(fit.converged);
  for (const auto& [key, value] : request) EXPECT_NEAR(fit.measurements.at(key).achievedMm.value_or(NAN), value, 2.0) << key;
}

// The issue's grid: both sexes, statures from 0.92 to 1.08 of the median and girths from 0.9
// to 1.12, with the trunk's proportions varied too; every steered key asked at once.
TEST(MannequinFit, RoundTripOnAGridOfTwentyBodies) {
  std::printf("%-7s %3s %-18s %9s %9s %7s\n", "sex", "#", "key", "asked", "got", "diff");
  // What this version does not reach yet, by body: every other value is asserted.
  // - the tall, slim man with broad shoulders (4): his across back, asked shorter than the
  //   line between his armpit folds, which stand out with his arms for his shoulder width (the
  //   fit reports it out of reach).
  const std::set<std::tuple<Sex, int, std::string>> knownGaps{{Sex::Male, 4, "across_back_width"}};
  int failures = 0;
  double worstGirth = 0.0, worstLength = 0.0;
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    // What the engine measures on the default body: the grid varies round it.
    const MannequinFit base = fitMannequin(sex, {});
    for (int i = 0; i < 10; ++i) {
      const double s = 0.92 + 0.04 * (i % 5), g = i < 5 ? 0.9 + 0.02 * i : 1.0 + 0.03 * (i - 5);
      std::map<std::string, double> request;
      // The armscye, which is not steered yet, is asked too and reported.
      std::vector<std::string> keys = steeredMeasurementKeys();
      if (std::find(keys.begin(), keys.end(), "armscye_girth") == keys.end()) keys.emplace_back("armscye_girth");
      for (const std::string& key : keys) {
        const auto v = base.measurement.measurements.valueMm(key);
        if (!v || key == "inside_leg_length") continue;
        const MeasurementDefinition* d = findMeasurement(key);
        const bool girth = d->method == MeasurementMethod::Girth || d->method == MeasurementMethod::ObliqueGirth;
        // Breadths across the trunk go with its girths, lengths along the body with the stature.
        double k = girth || key == "bust_point_to_bust_point" ? g : s;
        // Across the back between the armpit folds: in ANSUR II's women it goes as chest girth^0.4
        // x biacromial breadth^0.55 (least squares of log interscye I and II over the 1,986,
        // averaged); the front, which the survey lacks, is taken to go as the back does.
        if (key == "across_back_width" || key == "across_front_width") k = std::pow(g, 0.4) * std::pow(s, 0.55);
        // The crotch length: ANSUR II's women's, from the omphalion, goes as buttock girth^0.50
        // x stature^0.41 (least squares of the logs over the 1,986).
        if (key == "total_crotch_length") k = std::pow(g, 0.5) * std::pow(s, 0.41);
        // Shape: a fuller or slimmer waist and hip for the same size.
        if (key == "waist_girth") k *= 1.0 + 0.03 * std::sin(1.7 * i);
        if (key == "hip_girth") k *= 1.0 - 0.03 * std::cos(1.3 * i);
        if (key == "waist_height") k *= 1.0 + 0.005 * std::sin(2.1 * i);
        request[key] = *v * k;
      }
      // The lengths that run from the waist go with its shift: the front neck to the waist
      // once, the crotch length (down the front and up the back) twice.
      const double waistShift = request.at("waist_height") - s * *base.measurement.measurements.valueMm("waist_height");
      request.at("front_neck_to_waist") -= waistShift;
      request.at("total_crotch_length") += 2.0 * waistShift;
      // The knee is a landmark of its own (the kneecap), steered as the other heights are.
      ASSERT_TRUE(request.count("knee_height"));
      const auto start = std::chrono::steady_clock::now();
      const MannequinFit fit = fitMannequin(sex, request);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      std::printf("%-7s %3d %d builds, %.0f ms%s; largest error after each build:", sex == Sex::Female ? "female" : "male", i, fit.builds, ms,
                  fit.converged ? "" : "  NOT converged");
      for (const auto& [key, error] : fit.largestErrors) std::printf(" %s %+.1f", key.c_str(), error);
      std::printf("\n");
      if (!fit.converged) {
        // Kept for looking at, with what the engine could not find on it.
        const std::string file = std::string("fit_") + (sex == Sex::Female ? "female_" : "male_") + std::to_string(i) + ".ply";
        std::filesystem::create_directories(SARTOR_TEST_OUTPUT_DIR);
        writeMesh(std::filesystem::path(SARTOR_TEST_OUTPUT_DIR) / file, fit.mesh);
        for (const auto& [name, why] : fit.measurement.landmarks.missing) std::printf("        %s not found: %s\n", name.c_str(), why.c_str());
      }
      for (const auto& [key, value] : request) {
        const double got = fit.measurements.at(key).achievedMm.value_or(NAN);
        const MeasurementDefinition* d = findMeasurement(key);
        const bool girth = d->method == MeasurementMethod::Girth || d->method == MeasurementMethod::ObliqueGirth;
        const double limit = girth ? 2.0 : 3.0;
        const bool known = knownGaps.count({sex, i, key}) > 0;
        if (!fit.measurements.at(key).steered) {
          // Asked with what sets it (the outside leg with the waist's height) or not steered
          // for this sex: reported only.
          std::printf("%-7s %3d %-18s %9.1f %9.1f %+7.2f  (reported)\n", "", i, key.c_str(), value, got, got - value);
          continue;
        }
        const bool ok = std::abs(got - value) <= limit;
        if (!known) (girth ? worstGirth : worstLength) = std::max(girth ? worstGirth : worstLength, std::abs(got - value));
        failures += !ok && !known;
        std::printf("%-7s %3d %-18s %9.1f %9.1f %+7.2f%s\n", "", i, key.c_str(), value, got, got - value,
                    ok ? "" : known ? "  > limit (known gap)" : "  > limit");
        if (known) continue;
        EXPECT_NEAR(got, value, limit) << (sex == Sex::Female ? "female " : "male ") << i << " " << key;
      }
    }
  }
  std::printf("worst girth error %.2f mm (limit 2), worst length error %.2f mm (limit 3), %d over; %zu known gaps\n", worstGirth, worstLength,
              failures, knownGaps.size());
}

// A knee higher or lower than the stature's proportion: the legs' sections stretch apart
// below and above it, the crotch staying where it is asked.
TEST(MannequinFit, TheKneeHeightIsSteeredApartFromTheStature) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const MannequinFit base = fitMannequin(sex, {});
    for (const double shift : {-25.0, 25.0}) {
      std::map<std::string, double> request;
      for (const char* key : {"stature", "crotch_height", "knee_height"}) request[key] = base.measurement.measurements.valueMm(key).value();
      request["knee_height"] += shift;
      const auto start = std::chrono::steady_clock::now();
      const MannequinFit fit = fitMannequin(sex, request);
      printFit(sex == Sex::Female ? "female" : "male", fit, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      for (const auto& [key, value] : request) {
        EXPECT_TRUE(fit.measurements.at(key).steered) << key;
        EXPECT_NEAR(fit.measurements.at(key).achievedMm.value_or(NAN), value, 3.0) << key << " (knee " << shift << ")";
      }
    }
  }
  // Above the crotch it is no knee.
  EXPECT_THROW((void)fitMannequin(Sex::Female, {{"stature", 1650.0}, {"crotch_height", 750.0}, {"knee_height", 760.0}}), sartor::InvalidInput);
}

// A pattern maker's set: lengths along the body in place of the levels they run from. The
// outside leg sets the waist's level and the back length the cervicale's.
TEST(MannequinFit, LengthsInPlaceOfHeightsSetTheirLevels) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const MannequinFit base = fitMannequin(sex, {});
    for (const auto& [s, g] : {std::pair{0.95, 1.06}, std::pair{1.05, 0.94}}) {
      std::map<std::string, double> request;
      for (const char* key : {"stature", "inside_leg_length", "outside_leg_length", "back_neck_to_waist"}) {
        request[key] = s * base.measurement.measurements.valueMm(key).value();
      }
      // A longer back than the stature alone gives, and a shorter outside leg.
      request["back_neck_to_waist"] += 12.0, request["outside_leg_length"] -= 10.0;
      for (const char* key : {"bust_girth", "waist_girth", "hip_girth"}) request[key] = g * base.measurement.measurements.valueMm(key).value();
      const auto start = std::chrono::steady_clock::now();
      const MannequinFit fit = fitMannequin(sex, request);
      printFit(sex == Sex::Female ? "female" : "male", fit, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      for (const auto& [key, value] : request) {
        EXPECT_TRUE(fit.measurements.at(key).steered) << key;
        const MeasurementDefinition* d = findMeasurement(key);
        const bool girth = d->method == MeasurementMethod::Girth || d->method == MeasurementMethod::ObliqueGirth;
        EXPECT_NEAR(fit.measurements.at(key).achievedMm.value_or(NAN), value, girth ? 2.0 : 3.0) << key;
      }
    }
  }
}

// The across widths alone, apart from the trunk's girths: a wider back and a narrower front
// than the default body's at the same bust and chest.
TEST(MannequinFit, TheAcrossWidthsAreSteeredApartFromTheGirths) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const MannequinFit base = fitMannequin(sex, {});
    std::map<std::string, double> request;
    for (const char* key : {"stature", "bust_girth", "chest_girth", "across_back_width", "across_front_width"}) {
      request[key] = base.measurement.measurements.valueMm(key).value();
    }
    request["across_back_width"] += 15.0, request["across_front_width"] -= 15.0;
    expectFitted(sex, request, sex == Sex::Female ? "female" : "male");
  }
}

// The lengths between two levels, apart from those levels: a longer or shorter crotch length
// than the default body's at the same waist and crotch heights and hip girth (the seat deeper
// or flatter), and a longer or shorter front neck to the waist at the same waist and neck
// (the bust further forward or back); the heights and girths stay where they were asked.
TEST(MannequinFit, TheCrotchAndFrontLengthsAreSteeredApartFromTheirLevels) {
  for (const Sex sex : {Sex::Female, Sex::Male}) {
    const MannequinFit base = fitMannequin(sex, {});
    for (const double sign : {1.0, -1.0}) {
      std::map<std::string, double> request;
      for (const char* key : {"stature", "cervicale_height", "waist_height", "crotch_height", "hip_girth", "waist_girth", "bust_girth",
                              "total_crotch_length", "front_neck_to_waist"}) {
        request[key] = base.measurement.measurements.valueMm(key).value();
      }
      request["total_crotch_length"] += sign * 25.0, request["front_neck_to_waist"] += sign * 8.0;
      expectFitted(sex, request, std::string(sex == Sex::Female ? "female" : "male") + (sign > 0 ? ", longer" : ", shorter"));
    }
  }
}

// An across back asked much narrower than the default body's at its shoulder width: the back
// would have to be flatter than a human one, and the fit says it is out of reach, and why,
// and fits the rest.
TEST(MannequinFit, AnAcrossBackNarrowerThanTheArmsAllowIsReportedOutOfReach) {
  const MannequinFit base = fitMannequin(Sex::Female, {});
  std::map<std::string, double> request;
  for (const char* key : {"stature", "bust_girth", "waist_girth", "shoulder_width", "across_back_width"}) {
    request[key] = base.measurement.measurements.valueMm(key).value();
  }
  request["across_back_width"] *= 0.7;
  const auto start = std::chrono::steady_clock::now();
  const MannequinFit fit = fitMannequin(Sex::Female, request);
  printFit("female", fit, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  EXPECT_FALSE(fit.converged);
  const FittedMeasurement& back = fit.measurements.at("across_back_width");
  EXPECT_NE(back.unreachable.find("armpit folds"), std::string::npos) << back.unreachable;
  EXPECT_GT(back.achievedMm.value_or(NAN), request["across_back_width"] + 10.0);
  for (const char* key : {"stature", "bust_girth", "waist_girth", "shoulder_width"}) {
    EXPECT_TRUE(fit.measurements.at(key).unreachable.empty()) << key;
    EXPECT_NEAR(fit.measurements.at(key).achievedMm.value_or(NAN), request[key], std::string(key).find("girth") != std::string::npos ? 2.0 : 3.0) << key;
  }
}

// The rest of a partial measurement set from the survey table: lengths with the stature,
// a trunk breadth with its own girth, the other girths with the main girths' mean ratio.
TEST(MannequinFit, APartialSetIsCompletedByRegressionOnTheStatureAndTheMainGirths) {
  const auto median = surveyTable(Sex::Female);
  const auto table = completedSurveyTable(Sex::Female, {{"stature", 1.1 * median.at("stature")}, {"waist_girth", 1.2 * median.at("waistcircumference")}});
  EXPECT_DOUBLE_EQ(table.at("stature"), 1.1 * median.at("stature"));
  EXPECT_DOUBLE_EQ(table.at("crotchheight"), 1.1 * median.at("crotchheight"));
  EXPECT_DOUBLE_EQ(table.at("acromionradialelength"), 1.1 * median.at("acromionradialelength"));
  EXPECT_DOUBLE_EQ(table.at("waistbreadth"), 1.2 * median.at("waistbreadth"));  // with its girth
  EXPECT_DOUBLE_EQ(table.at("buttockcircumference"), 1.2 * median.at("buttockcircumference"));  // the main girths' ratio
  EXPECT_DOUBLE_EQ(table.at("wristcircumference"), 1.2 * median.at("wristcircumference"));
  EXPECT_THROW((void)completedSurveyTable(Sex::Female, {{"waist_size", 800.0}}), sartor::InvalidInput);
  EXPECT_THROW((void)completedSurveyTable(Sex::Female, {{"waist_girth", -5.0}}), sartor::InvalidInput);
  EXPECT_THROW((void)completedSurveyTable(Sex::Female, {{"hip_height", 1100.0}}), sartor::InvalidInput);  // above the table's waist
}

// A bust-point breadth far wider than a woman's bust can be made (260 mm against her 156):
// widening the bust section step by step shrinks its depth to nothing at the sixth build,
// which cannot be built. The fit ends there with the best body built before it, and says why.
TEST(MannequinFit, AStepThatCannotBeBuiltEndsTheFitAtTheBestBodyBeforeIt) {
  const std::map<std::string, double> request{{"bust_point_to_bust_point", 260.0}};
  const auto start = std::chrono::steady_clock::now();
  const MannequinFit fit = fitMannequin(Sex::Female, request);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  printFit("female", fit, ms);
  std::printf("stopped: %s\n", fit.stopped.c_str());
  EXPECT_FALSE(fit.converged);
  ASSERT_FALSE(fit.stopped.empty());
  EXPECT_NE(fit.stopped.find("no body of these proportions can be built"), std::string::npos) << fit.stopped;
  EXPECT_LT(fit.builds, MannequinFitOptions{}.maxBuilds);
  EXPECT_EQ(static_cast<int>(fit.largestErrors.size()), fit.builds);
  // The body kept is a whole one, measured, and the best of those built: no farther from the
  // request than the first.
  EXPECT_TRUE(validateMesh(fit.mesh).watertight());
  const double achieved = fit.measurements.at("bust_point_to_bust_point").achievedMm.value();
  EXPECT_LE(std::abs(achieved - 260.0), std::abs(fit.largestErrors.front().second) + 1e-9);
  EXPECT_DOUBLE_EQ(achieved, fit.measurement.measurements.valueMm("bust_point_to_bust_point").value());
}
