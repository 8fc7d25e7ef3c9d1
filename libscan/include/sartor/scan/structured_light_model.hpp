#pragma once

#include <cstdint>

namespace sartor::scan {

/// The error model of a structured-light depth sensor (PrimeSense-like: Kinect v1, Xtion,
/// Carmine), as the synthetic sensor applies it to the exact depth of a surface. Depth z is
/// the Z coordinate in the camera frame (mm). Defaults are the issue's:
/// - axial noise, Gaussian, σ(z) = noiseAt1m · (z / 1 m)²;
/// - quantisation: steps of quantisationAt1m below 1 m, growing as (z / 1 m)² beyond (as a
///   disparity quantised in equal steps gives);
/// - no return where the surface is seen at more than maxIncidenceDeg from its normal, or
///   within silhouetteBandPx pixels of a silhouette (see below);
/// - a return only for exact depths in [minRange, maxRange].
///
/// A silhouette lies between two 4-neighbouring pixels where one sees no surface and the other
/// does, or where both see a surface but their exact depths differ by more than
/// discontinuityRatio times the nearer one (a continuous surface seen at up to maxIncidenceDeg
/// changes by under 1 % of its depth per pixel at 570 px focal length). The pixels on both
/// sides within silhouetteBandPx of that line — the first silhouetteBandPx pixels counted from
/// it, diagonally too — give no return.
///
/// Noise is deterministic: a pixel's noise is a function of seed, the frame index and the
/// pixel, so the same frame rendered twice is identical.
struct StructuredLightModel {
  double noiseAt1m = 1.5;          ///< mm, σ at 1 m; 0 for noise-free depth
  double quantisationAt1m = 1.0;   ///< mm, step below 1 m; 0 for no quantisation
  double maxIncidenceDeg = 75.0;   ///< degrees between ray and normal beyond which no return
  int silhouetteBandPx = 2;        ///< px each side of a silhouette without return; 0 for none
  double discontinuityRatio = 0.05;  ///< a neighbour's depth jump over this fraction is a silhouette
  double minRange = 500.0;         ///< mm
  double maxRange = 3500.0;        ///< mm
  std::uint64_t seed = 1;

  /// The defaults without noise (quantisation, dropouts and range kept).
  [[nodiscard]] static StructuredLightModel noiseFree();
  /// No noise, no quantisation beyond the output's 1 mm, no dropouts, the whole uint16 range:
  /// the exact depth rounded to mm.
  [[nodiscard]] static StructuredLightModel exact();

  /// σ of the axial noise at depth z (mm).
  [[nodiscard]] double sigma(double z) const;
  /// The quantisation step at depth z (mm): quantisationAt1m·max(1, (z / 1 m)²).
  [[nodiscard]] double quantisationStep(double z) const;
  /// z (mm) moved to its quantisation level: the nearest multiple of the step below 1 m; beyond,
  /// the level of the nearest multiple of quantisationAt1m / (1 m)² in 1/z, so that neighbouring
  /// levels lie quantisationStep(z) apart. Unchanged when quantisationAt1m is 0.
  [[nodiscard]] double quantise(double z) const;
  /// Whether a surface at exact depth z (mm) is in range.
  [[nodiscard]] bool inRange(double z) const { return z >= minRange && z <= maxRange; }
};

/// Throws sartor::InvalidInput naming the field when a model parameter is out of its range
/// (negative noise or step, incidence outside (0, 90], a negative band, an empty range).
void checkModel(const StructuredLightModel& model);

}  // namespace sartor::scan
