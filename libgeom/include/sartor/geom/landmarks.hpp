#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

namespace sartor::geom {

/// A body landmark found on a mesh (mm, project frame), with how sure the finder is: 1 where
/// a surface feature fixes it, lower where it falls back on a proportion of the stature.
struct Landmark {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double confidence = 1.0;
  /// How it was placed where that is not by its surface feature (a proportion of the stature
  /// in place of a bump that is not there); empty otherwise.
  std::string note;
};

/// The landmarks of a body by name, and for those that could not be found, why.
struct LandmarkSet {
  std::map<std::string, Landmark> found;
  std::map<std::string, std::string> missing;

  [[nodiscard]] const Landmark* find(const std::string& name) const {
    const auto it = found.find(name);
    return it == found.end() ? nullptr : &it->second;
  }
};

}  // namespace sartor::geom
