#include "sartor/scan/calibration_turntable.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <numbers>

#include "sartor/geom/error.hpp"
#include "sartor/scan/calibration_rig.hpp"

namespace sartor::scan {
namespace {

/// The angle of rotation `r` about the unit `direction` (radians, in (−π, π]).
double angleAbout(const Eigen::Matrix3d& r, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d u = direction.unitOrthogonal();
  const Eigen::Vector3d ru = r * u;
  return std::atan2(direction.dot(u.cross(ru)), u.dot(ru));
}

double wrapped(double radians) { return std::remainder(radians, 2.0 * std::numbers::pi); }

}  // namespace

TurntableAxis fitTurntableAxis(std::span<const Eigen::Isometry3d> boardToCamera, std::span<const Eigen::Vector3d> corners) {
  const size_t n = boardToCamera.size();
  if (n < 2) throw InvalidInput("turntable axis: needs the board at 2 angles at least, has " + std::to_string(n));
  std::vector<Eigen::Isometry3d> motions;
  for (size_t k = 1; k < n; ++k) motions.push_back(boardToCamera[k] * boardToCamera[0].inverse());

  // Direction: the vector every R_k leaves in place.
  Eigen::MatrixXd stacked(3 * motions.size(), 3);
  for (size_t k = 0; k < motions.size(); ++k) stacked.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = motions[k].linear() - Eigen::Matrix3d::Identity();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeFullV);
  if (svd.singularValues()(1) < 1e-6) throw InvalidInput("turntable axis: the board does not turn between the views");
  Eigen::Vector3d direction = svd.matrixV().col(2).normalized();
  // Oriented so that the board turns positively from view to view: the steps, each under half
  // a turn, say which way even when the views go round more than half a turn.
  double turned = 0.0;
  for (size_t k = 1; k < n; ++k) turned += angleAbout((boardToCamera[k] * boardToCamera[k - 1].inverse()).linear(), direction);
  if (turned < 0.0) direction = -direction;

  // Point: (I - R_k) p = t_k for every k, and d·p = d·(the board's mean position).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Isometry3d& t : boardToCamera) centre += t.translation();
  centre /= static_cast<double>(n);
  Eigen::MatrixXd a(3 * motions.size() + 1, 3);
  Eigen::VectorXd b(3 * motions.size() + 1);
  for (size_t k = 0; k < motions.size(); ++k) {
    a.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = Eigen::Matrix3d::Identity() - motions[k].linear();
    b.segment<3>(3 * static_cast<Eigen::Index>(k)) = motions[k].translation();
  }
  a.row(a.rows() - 1) = direction.transpose();
  b(b.rows() - 1) = direction.dot(centre);
  TurntableAxis axis;
  axis.direction = direction;
  axis.point = a.colPivHouseholderQr().solve(b);

  // Angles about the fitted axis, and how well a pure rotation about it explains each view.
  const std::vector<Eigen::Vector3d> origin{Eigen::Vector3d::Zero()};
  const std::span<const Eigen::Vector3d> probe = corners.empty() ? std::span<const Eigen::Vector3d>(origin) : corners;
  axis.anglesDeg.push_back(0.0);
  axis.viewRmsMm.push_back(0.0);
  double sum = 0.0, previous = 0.0;
  for (size_t k = 0; k < motions.size(); ++k) {
    // Unwrapped: each angle within half a turn of the one before.
    const double angle = previous + wrapped(angleAbout(motions[k].linear(), direction) - previous);
    previous = angle;
    axis.anglesDeg.push_back(angle * 180.0 / std::numbers::pi);
    const Eigen::AngleAxisd turn(angle, direction);
    double view = 0.0;
    for (const Eigen::Vector3d& c : probe) {
      const Eigen::Vector3d at0 = boardToCamera[0] * c;
      const Eigen::Vector3d predicted = turn * (at0 - axis.point) + axis.point;
      view += (predicted - boardToCamera[k + 1] * c).squaredNorm();
    }
    sum += view;
    axis.viewRmsMm.push_back(std::sqrt(view / static_cast<double>(probe.size())));
  }
  axis.rmsMm = std::sqrt(sum / static_cast<double>(motions.size() * probe.size()));
  return axis;
}

TurntableCalibration calibrateTurntable(const CalibrationBoard& board, std::span<const BoardImage> images, const CameraIntrinsics& camera) {
  TurntableCalibration result;
  result.camera = camera;
  result.board = board;
  std::vector<Eigen::Isometry3d> poses;
  for (const BoardImage& image : images) {
    if (image.width != camera.width || image.height != camera.height) {
      result.rejected.push_back({image.name, "is " + std::to_string(image.width) + "x" + std::to_string(image.height) + ", the camera's calibration " +
                                                 std::to_string(camera.width) + "x" + std::to_string(camera.height)});
      continue;
    }
    const std::optional<BoardObservation> seen = detectBoard(board, image);
    if (!seen) {
      result.rejected.push_back({image.name, "no " + boardSpec(board) + " found"});
      continue;
    }
    poses.push_back(estimateBoardPose(board, *seen, camera));
    result.viewNames.push_back(image.name);
  }
  if (poses.size() < 2) {
    throw InvalidInput("turntable calibration: the board was found in " + std::to_string(poses.size()) + " of " + std::to_string(images.size()) +
                       " images; needs 2 at least, at different angles");
  }
  const std::vector<Eigen::Vector3d> corners = boardCorners(board);
  result.axis = fitTurntableAxis(poses, corners);
  return result;
}

TurntableAxis transformedAxis(const TurntableAxis& axis, const Eigen::Isometry3d& cameraToOther) {
  TurntableAxis moved = axis;
  moved.direction = (cameraToOther.linear() * axis.direction).normalized();
  moved.point = cameraToOther * axis.point;
  return moved;
}

Eigen::Isometry3d cameraToTurntable(const TurntableAxis& axis) {
  const Eigen::Vector3d& p = axis.point;
  // The camera's Y is down in its image: the turntable's up is the direction against it.
  const Eigen::Vector3d y = axis.direction.y() <= 0.0 ? axis.direction.normalized() : Eigen::Vector3d(-axis.direction.normalized());
  const Eigen::Vector3d towardsCamera = -p - (-p).dot(y) * y;  // the camera is at the origin of its frame
  if (towardsCamera.norm() < 1.0) throw InvalidInput("turntable: the camera is on the turntable's axis; the turntable's frame is undefined");
  const Eigen::Vector3d z = towardsCamera.normalized();
  Eigen::Matrix3d axes;  // the turntable's axes in the camera's frame, as columns
  axes << y.cross(z), y, z;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = axes.transpose();
  t.translation() = -(axes.transpose() * p);
  return t;
}

Eigen::Isometry3d cameraPoseOnTurntable(const TurntableAxis& axis, double angleDeg) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angleDeg * std::numbers::pi / 180.0, axis.direction.normalized()).toRotationMatrix();
  motion.translation() = axis.point - motion.linear() * axis.point;
  return cameraToTurntable(axis) * motion.inverse(Eigen::Isometry);
}

}  // namespace sartor::scan
