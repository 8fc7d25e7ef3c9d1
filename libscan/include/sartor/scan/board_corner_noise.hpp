#pragma once

#include <span>
#include <vector>

#include "sartor/scan/board_detection.hpp"

namespace sartor::scan {

/// The observations with Gaussian noise added to every corner, so that the RMS of the corners'
/// 2D displacement is `rmsPx`: σ = rmsPx / √2 along each image axis — the same measure as the
/// reprojection RMS that calibration reports, so that a calibration of perfect corners with
/// 0.5 px of this noise reports an RMS a little under 0.5 px. Deterministic for a given `seed`.
/// This is how the calibration tests model detection noise: on the corners found, not on the
/// image (image noise moves sub-pixel corners by an amount that depends on the detector).
[[nodiscard]] std::vector<BoardObservation> withCornerNoise(std::span<const BoardObservation> observations, double rmsPx, unsigned seed);

}  // namespace sartor::scan
