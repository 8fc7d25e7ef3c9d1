// Scenes for floor removal and subject segmentation: the standard woman standing on a floor
// seen by the synthetic sensor, and PCL's real capture of five people in a corridor.
#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>

#include "pcd_oracle.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/scan/floor_plane.hpp"
#include "sartor/scan/organised_cloud.hpp"
#include "sartor/scan/synthetic_sensor.hpp"

namespace sartor::scan::test {

/// The standard woman (feet on y = 0, facing +Z) on a 6 m × 6 m floor at y = 0: two triangles
/// facing up.
inline const geom::TriangleMesh& mannequinOnFloor() {
  static const geom::TriangleMesh scene = [] {
    geom::TriangleMesh m = geom::buildMannequin(geom::defaultMannequin(geom::Sex::Female));
    const Eigen::Index nv = m.nVertices(), nf = m.nFaces();
    m.vertices.conservativeResize(nv + 4, 3);
    m.vertices.bottomRows(4) << -3000, 0, -3000, -3000, 0, 3000, 3000, 0, 3000, 3000, 0, -3000;
    m.faces.conservativeResize(nf + 2, 3);
    m.faces.bottomRows(2) << nv, nv + 1, nv + 2, nv, nv + 2, nv + 3;  // (−Z→+Z) × (→+X): up
    m.normals.resize(0, 3);
    m.colours.resize(0, 3);
    return m;
  }();
  return scene;
}

/// A sensor 1.1 m high, 2.4 m in front of the body, looking down at its middle: the floor fills
/// the lower part of the image.
inline Eigen::Isometry3d floorScenePose() { return lookAt({0.0, 1100.0, 2400.0}, {0.0, 800.0, 0.0}); }

/// The floor y = 0 in the camera frame of `cameraToWorld`, its normal up.
inline Plane worldFloorInCamera(const Eigen::Isometry3d& cameraToWorld) {
  const Eigen::Isometry3d worldToCamera = cameraToWorld.inverse();
  const Eigen::Vector3d n = worldToCamera.linear() * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d p = worldToCamera * Eigen::Vector3d::Zero();
  return {n, -n.dot(p)};
}

inline const std::filesystem::path kFivePeople = std::filesystem::path(SARTOR_SHARED_DATA_DIR) / "pcl-kinect" / "five_people.pcd";

/// A PCL cloud (metres) as an organised cloud in millimetres.
inline OrganisedCloud cloudFromPcd(const std::filesystem::path& file) {
  const PcdCloud pcd = readPcdXyz(file);
  OrganisedCloud cloud;
  cloud.width = pcd.width;
  cloud.height = pcd.height;
  cloud.points.reserve(pcd.points.size());
  for (const auto& p : pcd.points) cloud.points.push_back(1000.0f * p);  // NaN stays NaN
  return cloud;
}

inline double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979323846;
}

}  // namespace sartor::scan::test
