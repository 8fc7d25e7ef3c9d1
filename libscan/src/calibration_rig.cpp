#include "sartor/scan/calibration_rig.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "calibration_opencv.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / std::numbers::pi;
}

}  // namespace

Eigen::Isometry3d estimateBoardPose(const CalibrationBoard& board, const BoardObservation& observation, const CameraIntrinsics& camera) {
  if (observation.pixels.size() < 4) throw InvalidInput("view '" + observation.imageName + "': a board pose needs at least 4 corners");
  const std::vector<cv::Point3f> object = detail::objectPoints(boardCorners(board), observation);
  const std::vector<cv::Point2f> image = detail::imagePoints(observation);
  cv::Mat r, t;
  cv::solvePnP(object, image, detail::cameraMatrix(camera), detail::distortionCoefficients(camera), r, t, false, cv::SOLVEPNP_IPPE);
  cv::solvePnPRefineLM(object, image, detail::cameraMatrix(camera), detail::distortionCoefficients(camera), r, t,
                       cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  return detail::pose(r, t);
}

RigCalibration calibrateRig(const CalibrationBoard& board, const std::vector<std::vector<BoardObservation>>& observations,
                            std::span<const CameraIntrinsics> cameras) {
  if (observations.empty() || observations.size() != cameras.size()) {
    throw InvalidInput("rig calibration: " + std::to_string(observations.size()) + " sensors' observations for " + std::to_string(cameras.size()) +
                       " cameras; expected one list per camera");
  }
  const size_t placements = observations[0].size();
  for (const auto& list : observations) {
    if (list.size() != placements || placements == 0) throw InvalidInput("rig calibration: every sensor must see the board at the same placements");
  }
  std::vector<std::vector<Eigen::Isometry3d>> poses(cameras.size());
  for (size_t s = 0; s < cameras.size(); ++s) {
    for (const BoardObservation& o : observations[s]) poses[s].push_back(estimateBoardPose(board, o, cameras[s]));
  }
  RigCalibration rig;
  for (size_t s = 0; s < cameras.size(); ++s) {
    std::vector<Eigen::Isometry3d> each;
    Eigen::Vector4d quaternionSum = Eigen::Vector4d::Zero();
    Eigen::Vector3d translationSum = Eigen::Vector3d::Zero();
    for (size_t p = 0; p < placements; ++p) {
      each.push_back(poses[0][p] * poses[s][p].inverse());
      Eigen::Quaterniond q(each.back().linear());
      if (quaternionSum.dot(q.coeffs()) < 0.0) q.coeffs() *= -1.0;  // q and -q are the same turn
      quaternionSum += q.coeffs();
      translationSum += each.back().translation();
    }
    Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
    mean.linear() = Eigen::Quaterniond(quaternionSum.normalized()).toRotationMatrix();
    mean.translation() = translationSum / static_cast<double>(placements);
    double rotationSpread = 0.0, translationSpread = 0.0;
    for (const Eigen::Isometry3d& e : each) {
      rotationSpread = std::max(rotationSpread, angleDeg(e.linear(), mean.linear()));
      translationSpread = std::max(translationSpread, (e.translation() - mean.translation()).norm());
    }
    rig.sensorToFirst.push_back(mean);
    rig.rotationSpreadDeg.push_back(rotationSpread);
    rig.translationSpreadMm.push_back(translationSpread);
  }
  return rig;
}

}  // namespace sartor::scan
