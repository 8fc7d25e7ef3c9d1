#include "sartor/scan/calibration_file.hpp"

#include <ctime>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "calibration_opencv.hpp"
#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::scan {
namespace {

cv::FileNode required(const cv::FileStorage& fs, const std::filesystem::path& path, const char* key) {
  cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) throw FileError(path.string() + ": the calibration has no '" + key + "' field");
  return node;
}

int requiredInt(const cv::FileStorage& fs, const std::filesystem::path& path, const char* key) {
  const cv::FileNode node = required(fs, path, key);
  if (!node.isInt() || static_cast<int>(node) <= 0) throw FileError(path.string() + ": '" + key + "' must be a positive integer");
  return static_cast<int>(node);
}

cv::Mat requiredMatrix(const cv::FileStorage& fs, const std::filesystem::path& path, const char* key) {
  const cv::FileNode node = required(fs, path, key);
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty()) throw FileError(path.string() + ": '" + key + "' is not an OpenCV matrix");
  m.convertTo(m, CV_64F);
  return m;
}

std::string optionalString(const cv::FileStorage& fs, const char* key) {
  const cv::FileNode node = fs[key];
  return node.isString() ? static_cast<std::string>(node) : std::string();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  geom::writeFileAtomically(path, [&text](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) throw FileError(temporary.string() + ": cannot write");
  });
}

cv::FileStorage openForReading(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw FileError(path.string() + ": no such calibration file");
  cv::FileStorage fs;
  try {
    if (!fs.open(path.string(), cv::FileStorage::READ)) throw FileError(path.string() + ": cannot open the calibration file");
  } catch (const cv::Exception& e) {
    throw FileError(path.string() + ": not an OpenCV FileStorage file (" + e.msg + ")");
  }
  return fs;
}

/// A camera from its 3×3 matrix and 4 to 14 distortion coefficients (the first 5 kept).
CameraIntrinsics cameraFrom(const std::filesystem::path& path, const cv::Mat& k, const char* kKey, const cv::Mat& d, const char* dKey) {
  if (k.rows != 3 || k.cols != 3) throw FileError(path.string() + ": '" + kKey + "' must be 3x3");
  const int nd = static_cast<int>(d.total());
  if (nd != 4 && nd != 5 && nd != 8 && nd != 12 && nd != 14) {
    throw FileError(path.string() + ": '" + dKey + "' must have 4, 5, 8, 12 or 14 values, has " + std::to_string(nd));
  }
  CameraIntrinsics c;
  c.fx = k.at<double>(0, 0), c.fy = k.at<double>(1, 1), c.cx = k.at<double>(0, 2), c.cy = k.at<double>(1, 2);
  for (int i = 0; i < std::min(nd, 5); ++i) c.distortion[static_cast<size_t>(i)] = d.at<double>(i);
  return c;
}

cv::Mat column(const Eigen::Vector3d& v) { return (cv::Mat_<double>(3, 1) << v.x(), v.y(), v.z()); }

Eigen::Vector3d requiredVector(const cv::FileStorage& fs, const std::filesystem::path& path, const char* key) {
  const cv::Mat m = requiredMatrix(fs, path, key);
  if (m.total() != 3) throw FileError(path.string() + ": '" + key + "' must have 3 values, has " + std::to_string(m.total()));
  const Eigen::Vector3d v(m.at<double>(0), m.at<double>(1), m.at<double>(2));
  if (!v.allFinite()) throw FileError(path.string() + ": '" + key + "' must be finite");
  return v;
}

std::vector<double> optionalValues(const cv::FileStorage& fs, const char* key) {
  cv::Mat m;
  if (!fs[key].empty()) fs[key] >> m;
  m.convertTo(m, CV_64F);
  std::vector<double> values;
  for (int i = 0; i < static_cast<int>(m.total()); ++i) values.push_back(m.at<double>(i));
  return values;
}

cv::Mat values(const std::vector<double>& v) { return cv::Mat(v, true); }

}  // namespace

std::string calibrationTimeNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[128] = {};
  std::strftime(text, sizeof text - 1, "%c", &local);
  return text;
}

void saveCalibration(const std::filesystem::path& path, const CameraCalibration& c) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "calibration_time" << (c.calibrationTime.empty() ? calibrationTimeNow() : c.calibrationTime);
  fs << "sensor_uri" << c.sensorUri << "sensor_name" << c.sensorName;
  fs << "nframes" << static_cast<int>(c.views.size());
  fs << "image_width" << c.intrinsics.width << "image_height" << c.intrinsics.height;
  fs << "board" << boardSpec(c.board);
  fs << "board_width" << c.board.columns << "board_height" << c.board.rows;
  fs << "square_size" << c.board.squareMm / 1000.0;
  if (c.board.kind == BoardKind::Charuco) fs << "marker_size" << c.board.markerMm / 1000.0 << "dictionary" << c.board.dictionary;
  fs << "flags" << c.flags;
  fs << "camera_matrix" << detail::cameraMatrix(c.intrinsics);
  fs << "distortion_coefficients" << detail::distortionCoefficients(c.intrinsics);
  fs << "avg_reprojection_error" << c.rms;
  if (!c.views.empty()) {
    cv::Mat perView(static_cast<int>(c.views.size()), 1, CV_64F);
    fs << "view_names" << "[";
    for (size_t v = 0; v < c.views.size(); ++v) {
      perView.at<double>(static_cast<int>(v)) = c.views[v].rms;
      fs << c.views[v].imageName;
    }
    fs << "]";
    fs << "per_view_reprojection_errors" << perView;
    // As OpenCV's sample writes them: per view the rotation vector and the translation, in the
    // unit of square_size (metres).
    cv::Mat extrinsics(static_cast<int>(c.views.size()), 6, CV_64F);
    for (size_t v = 0; v < c.views.size(); ++v) {
      cv::Mat r(3, 3, CV_64F), rvec;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) r.at<double>(i, j) = c.views[v].boardToCamera.linear()(i, j);
      }
      cv::Rodrigues(r, rvec);
      for (int i = 0; i < 3; ++i) {
        extrinsics.at<double>(static_cast<int>(v), i) = rvec.at<double>(i);
        extrinsics.at<double>(static_cast<int>(v), 3 + i) = c.views[v].boardToCamera.translation()(i) / 1000.0;
      }
    }
    fs << "extrinsic_parameters" << extrinsics;
  }
  writeText(path, fs.releaseAndGetString());
}

CameraCalibration loadCalibration(const std::filesystem::path& path) {
  cv::FileStorage fs = openForReading(path);
  CameraCalibration c;
  const cv::Mat k = requiredMatrix(fs, path, "camera_matrix");
  const cv::Mat d = requiredMatrix(fs, path, "distortion_coefficients");
  c.intrinsics = cameraFrom(path, k, "camera_matrix", d, "distortion_coefficients");
  c.intrinsics.width = requiredInt(fs, path, "image_width");
  c.intrinsics.height = requiredInt(fs, path, "image_height");
  const cv::FileNode error = required(fs, path, "avg_reprojection_error");
  if (!error.isReal() && !error.isInt()) throw FileError(path.string() + ": 'avg_reprojection_error' must be a number");
  c.rms = static_cast<double>(error);

  c.calibrationTime = optionalString(fs, "calibration_time");
  c.sensorUri = optionalString(fs, "sensor_uri");
  c.sensorName = optionalString(fs, "sensor_name");
  if (fs["flags"].isInt()) c.flags = static_cast<int>(fs["flags"]);
  const bool charuco = optionalString(fs, "board").starts_with("charuco:");
  if (fs["board_width"].isInt() && fs["board_height"].isInt() && fs["square_size"].isReal()) {
    c.board.kind = charuco ? BoardKind::Charuco : BoardKind::Chessboard;
    c.board.columns = static_cast<int>(fs["board_width"]);
    c.board.rows = static_cast<int>(fs["board_height"]);
    c.board.squareMm = 1000.0 * static_cast<double>(fs["square_size"]);
    if (charuco && fs["marker_size"].isReal()) c.board.markerMm = 1000.0 * static_cast<double>(fs["marker_size"]);
    if (charuco) c.board.dictionary = optionalString(fs, "dictionary");
  }
  cv::Mat perView;
  if (!fs["per_view_reprojection_errors"].empty()) fs["per_view_reprojection_errors"] >> perView;
  perView.convertTo(perView, CV_64F);
  const cv::FileNode names = fs["view_names"];
  cv::Mat extrinsics;
  if (!fs["extrinsic_parameters"].empty()) fs["extrinsic_parameters"] >> extrinsics;
  extrinsics.convertTo(extrinsics, CV_64F);
  for (int v = 0; v < static_cast<int>(perView.total()); ++v) {
    CalibratedView view;
    view.rms = perView.at<double>(v);
    if (extrinsics.cols == 6 && v < extrinsics.rows) {
      const cv::Mat rvec = extrinsics.row(v).colRange(0, 3).clone().reshape(1, 3);
      const cv::Mat tvec = extrinsics.row(v).colRange(3, 6).clone().reshape(1, 3) * 1000.0;
      view.boardToCamera = detail::pose(rvec, tvec);
    }
    if (names.isSeq() && v < static_cast<int>(names.size()) && names[v].isString()) view.imageName = static_cast<std::string>(names[v]);
    c.views.push_back(view);
  }
  return c;
}

void saveStereoCalibration(const std::filesystem::path& path, const StereoCalibration& s, const std::string& sensorUri, const std::string& sensorName) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "calibration_time" << calibrationTimeNow() << "sensor_uri" << sensorUri << "sensor_name" << sensorName;
  fs << "image_width_1" << s.first.width << "image_height_1" << s.first.height;
  fs << "image_width_2" << s.second.width << "image_height_2" << s.second.height;
  fs << "M1" << detail::cameraMatrix(s.first) << "D1" << detail::distortionCoefficients(s.first);
  fs << "M2" << detail::cameraMatrix(s.second) << "D2" << detail::distortionCoefficients(s.second);
  cv::Mat r(3, 3, CV_64F), t(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = s.firstToSecond.linear()(i, j);
    t.at<double>(i) = s.firstToSecond.translation()(i);
  }
  fs << "R" << r << "T" << t << "avg_reprojection_error" << s.rms << "npairs" << s.nPairs;
  writeText(path, fs.releaseAndGetString());
}

StereoCalibration loadStereoCalibration(const std::filesystem::path& path) {
  cv::FileStorage fs = openForReading(path);
  StereoCalibration s;
  s.first = cameraFrom(path, requiredMatrix(fs, path, "M1"), "M1", requiredMatrix(fs, path, "D1"), "D1");
  s.second = cameraFrom(path, requiredMatrix(fs, path, "M2"), "M2", requiredMatrix(fs, path, "D2"), "D2");
  const cv::Mat r = requiredMatrix(fs, path, "R"), t = requiredMatrix(fs, path, "T");
  if (r.rows != 3 || r.cols != 3) throw FileError(path.string() + ": 'R' must be 3x3");
  if (t.total() != 3) throw FileError(path.string() + ": 'T' must have 3 values");
  s.firstToSecond = detail::pose(r, t.reshape(1, 3));
  if (fs["image_width_1"].isInt()) s.first.width = static_cast<int>(fs["image_width_1"]), s.first.height = static_cast<int>(fs["image_height_1"]);
  if (fs["image_width_2"].isInt()) s.second.width = static_cast<int>(fs["image_width_2"]), s.second.height = static_cast<int>(fs["image_height_2"]);
  if (fs["avg_reprojection_error"].isReal()) s.rms = static_cast<double>(fs["avg_reprojection_error"]);
  if (fs["npairs"].isInt()) s.nPairs = static_cast<int>(fs["npairs"]);
  return s;
}

void saveTurntableCalibration(const std::filesystem::path& path, const TurntableCalibration& c) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "calibration_time" << (c.calibrationTime.empty() ? calibrationTimeNow() : c.calibrationTime);
  fs << "sensor_uri" << c.sensorUri << "sensor_name" << c.sensorName;
  fs.writeComment("The turntable's axis in the camera's frame (OpenCV's axes: X right, Y down, Z forward; mm).");
  fs.writeComment("The turntable turns positively (right-handed) about axis_direction from one view to the next.");
  fs << "axis_direction" << column(c.axis.direction.normalized());
  fs << "axis_point_mm" << column(c.axis.point);
  fs << "axis_rms_mm" << c.axis.rmsMm;
  fs << "nviews" << static_cast<int>(c.axis.anglesDeg.size());
  fs << "view_names" << "[";
  for (const std::string& name : c.viewNames) fs << name;
  fs << "]";
  if (!c.axis.anglesDeg.empty()) fs << "view_angles_deg" << values(c.axis.anglesDeg);
  if (!c.axis.viewRmsMm.empty()) fs << "view_rms_mm" << values(c.axis.viewRmsMm);
  fs << "image_width" << c.camera.width << "image_height" << c.camera.height;
  fs << "camera_matrix" << detail::cameraMatrix(c.camera);
  fs << "distortion_coefficients" << detail::distortionCoefficients(c.camera);
  fs << "board" << boardSpec(c.board);
  fs << "board_width" << c.board.columns << "board_height" << c.board.rows;
  fs << "square_size" << c.board.squareMm / 1000.0;
  if (c.board.kind == BoardKind::Charuco) fs << "marker_size" << c.board.markerMm / 1000.0 << "dictionary" << c.board.dictionary;
  writeText(path, fs.releaseAndGetString());
}

TurntableCalibration loadTurntableCalibration(const std::filesystem::path& path) {
  cv::FileStorage fs = openForReading(path);
  TurntableCalibration c;
  const Eigen::Vector3d direction = requiredVector(fs, path, "axis_direction");
  if (direction.norm() < 1e-9) throw FileError(path.string() + ": 'axis_direction' must not be zero");
  c.axis.direction = direction.normalized();
  c.axis.point = requiredVector(fs, path, "axis_point_mm");
  if (fs["axis_rms_mm"].isReal()) c.axis.rmsMm = static_cast<double>(fs["axis_rms_mm"]);
  c.axis.anglesDeg = optionalValues(fs, "view_angles_deg");
  c.axis.viewRmsMm = optionalValues(fs, "view_rms_mm");
  const cv::FileNode names = fs["view_names"];
  if (names.isSeq()) {
    for (const cv::FileNode& name : names) {
      if (name.isString()) c.viewNames.push_back(static_cast<std::string>(name));
    }
  }
  if (!fs["camera_matrix"].empty()) {
    c.camera = cameraFrom(path, requiredMatrix(fs, path, "camera_matrix"), "camera_matrix", requiredMatrix(fs, path, "distortion_coefficients"),
                          "distortion_coefficients");
  }
  if (fs["image_width"].isInt() && fs["image_height"].isInt()) {
    c.camera.width = static_cast<int>(fs["image_width"]), c.camera.height = static_cast<int>(fs["image_height"]);
  }
  if (fs["board_width"].isInt() && fs["board_height"].isInt() && fs["square_size"].isReal()) {
    c.board.kind = optionalString(fs, "board").starts_with("charuco:") ? BoardKind::Charuco : BoardKind::Chessboard;
    c.board.columns = static_cast<int>(fs["board_width"]);
    c.board.rows = static_cast<int>(fs["board_height"]);
    c.board.squareMm = 1000.0 * static_cast<double>(fs["square_size"]);
    if (c.board.kind == BoardKind::Charuco && fs["marker_size"].isReal()) c.board.markerMm = 1000.0 * static_cast<double>(fs["marker_size"]);
    if (c.board.kind == BoardKind::Charuco) c.board.dictionary = optionalString(fs, "dictionary");
  }
  c.calibrationTime = optionalString(fs, "calibration_time");
  c.sensorUri = optionalString(fs, "sensor_uri");
  c.sensorName = optionalString(fs, "sensor_name");
  return c;
}

}  // namespace sartor::scan
