#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sartor/scan/organised_cloud.hpp"

namespace sartor::scan {

struct SubjectOptions {
  /// Two 4-neighbouring points are connected when their depths differ by at most this fraction
  /// of their mean depth (0.03: a surface seen at up to ~86° at 570 px focal length).
  double maxDepthChange = 0.03;
  std::size_t minPoints = 500;  ///< smaller components are not subjects
  enum class Choice {
    NearestImageCentre,  ///< the component with a pixel nearest the image centre (ties: the larger)
    Largest,             ///< the component with the most points
  };
  Choice choice = Choice::NearestImageCentre;
  /// mm: other components of at least minPoints whose boxes come this near the chosen one's are
  /// the subject's too (an arm in front of the trunk, apart from it by a jump in depth); 0 for
  /// the chosen component alone.
  double joinWithin = 0.0;
};

/// The subject of a capture, as a mask over the cloud's pixels.
struct SubjectSegmentation {
  std::vector<std::uint8_t> mask;  ///< 1 for the subject's points, width·height
  std::size_t nPoints = 0;         ///< in the subject
  std::size_t nComponents = 0;     ///< components of at least minPoints
};

/// The subject: the connected components of the valid points with keep[i] != 0 (all valid
/// points when keep is empty; pass aboveFloor's mask so that the floor does not join a body to
/// its surroundings), connected through their organised 4-neighbourhood where the depth does not
/// jump, and of those with at least minPoints the one `choice` names, with those near it
/// (joinWithin). An empty mask (nPoints 0)
/// when there is none. Throws sartor::InvalidInput for a keep mask of the wrong size.
/// O(#pixels).
[[nodiscard]] SubjectSegmentation segmentSubject(const OrganisedCloud& cloud, std::span<const std::uint8_t> keep = {},
                                                 const SubjectOptions& options = {});

}  // namespace sartor::scan
