#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sartor/geom/body_measurement.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/progress.hpp"

namespace sartor::geom {

struct MannequinFitOptions {
  double girthTolerance = 2.0;   ///< mm: a fitted girth this close to its request is done
  double lengthTolerance = 3.0;  ///< mm: the same for heights, breadths and lengths
  int maxBuilds = 12;            ///< bodies built and measured at most
  double chordalTolerance = 1.0; ///< of the built body's tessellation (mm)
  double maxEdgeLength = 0.0;    ///< of the built body's lofts (mm; 0: as the tolerance needs)
  std::filesystem::path resourcesDir = defaultResourcesDir();
};

/// One measurement of the fitted body: what was asked (none where the key was not given and
/// follows from the table) and what this project's measurement engine takes on the result.
struct FittedMeasurement {
  std::optional<double> requestedMm;
  std::optional<double> achievedMm;  ///< none where the fitted body could not be measured for it
  bool steered = false;              ///< the fit adjusts the body for this key
  /// Why the engine cannot take it on the standard mannequin, where it could not on the
  /// first body built: a request it cannot steer (empty otherwise).
  std::string notMeasured;
  /// Why the fitted body shows the request out of this mannequin's reach (an across width
  /// shorter than the line between its armpit folds): the fit no longer steers it, and is
  /// not converged (empty otherwise).
  std::string unreachable;
};

struct MannequinFit {
  MannequinParameters parameters;
  TriangleMesh mesh;              ///< the built body
  BodyMeasurement measurement;    ///< of `mesh`, by measureBody
  std::map<std::string, FittedMeasurement> measurements;  ///< every key asked or measured
  int builds = 0;                 ///< bodies built and measured
  /// For each build, the steered key farthest from its request and how far (mm, signed).
  std::vector<std::pair<std::string, double>> largestErrors;
  bool converged = false;         ///< every steered request within its tolerance
  /// Why the fit stopped before its builds were spent (a step's body could not be built: the
  /// best body before it is the result); empty where it did not.
  std::string stopped;
};

/// The measurement keys that fitMannequin steers towards a request; any other given key is
/// reported next to what the body gives. outside_leg_length and back_neck_to_waist are
/// steered through the level they run from (the waist, the cervicale) where that level's
/// height (waist_height, cervicale_height) is not given too; given with it, they are reported.
[[nodiscard]] const std::vector<std::string>& steeredMeasurementKeys();

/// The survey table of a sex completed from a partial measurement set (our keys, mm): the
/// given values replace their survey columns, every other column is the median scaled by
/// regression on what is given — heights and lengths on the stature, girths on the main
/// trunk girths (bust, waist, hip) — so that a body of any size keeps the survey's
/// proportions. Throws sartor::InvalidInput for an unknown key or a value out of the human
/// range.
[[nodiscard]] std::map<std::string, double> completedSurveyTable(Sex sex, const std::map<std::string, double>& measurements,
                                                                 const std::filesystem::path& resourcesDir = defaultResourcesDir());

/// The standard mannequin deformed to a user's measurements (any subset of the body
/// measurement keys, mm): starting from the survey table completed by regression, the body
/// is built and measured with measureBody — the same engine and definitions the user's
/// numbers come from — and its section parameters corrected by Gauss–Newton steps until
/// every steered key is within its tolerance. The Jacobian comes from the sections, not from
/// rebuilding the body: a girth is homogeneous of degree one in its section's size, so its
/// derivative by a section's scale is the girth times that section's weight at the level where
/// it is taken; a height moves with the levels of the sections round it.
/// Throws sartor::InvalidInput for a request no body satisfies (heights out of order).
[[nodiscard]] MannequinFit fitMannequin(Sex sex, const std::map<std::string, double>& measurements,
                                        const MannequinFitOptions& options = {}, const Progress& progress = {});

}  // namespace sartor::geom
