#include "sartor/scan/calibration_file.hpp"

#include <ctime>
#include <fstream>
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
  }
  const std::string text = fs.releaseAndGetString();
  geom::writeFileAtomically(path, [&text](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) throw FileError(temporary.string() + ": cannot write");
  });
}

CameraCalibration loadCalibration(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw FileError(path.string() + ": no such calibration file");
  cv::FileStorage fs;
  try {
    if (!fs.open(path.string(), cv::FileStorage::READ)) throw FileError(path.string() + ": cannot open the calibration file");
  } catch (const cv::Exception& e) {
    throw FileError(path.string() + ": not an OpenCV FileStorage file (" + e.msg + ")");
  }
  CameraCalibration c;
  const cv::Mat k = requiredMatrix(fs, path, "camera_matrix");
  if (k.rows != 3 || k.cols != 3) throw FileError(path.string() + ": 'camera_matrix' must be 3x3");
  const cv::Mat d = requiredMatrix(fs, path, "distortion_coefficients");
  const int nd = static_cast<int>(d.total());
  if (nd != 4 && nd != 5 && nd != 8 && nd != 12 && nd != 14) {
    throw FileError(path.string() + ": 'distortion_coefficients' must have 4, 5, 8, 12 or 14 values, has " + std::to_string(nd));
  }
  c.intrinsics.width = requiredInt(fs, path, "image_width");
  c.intrinsics.height = requiredInt(fs, path, "image_height");
  const cv::FileNode error = required(fs, path, "avg_reprojection_error");
  if (!error.isReal() && !error.isInt()) throw FileError(path.string() + ": 'avg_reprojection_error' must be a number");
  c.rms = static_cast<double>(error);
  c.intrinsics.fx = k.at<double>(0, 0), c.intrinsics.fy = k.at<double>(1, 1);
  c.intrinsics.cx = k.at<double>(0, 2), c.intrinsics.cy = k.at<double>(1, 2);
  for (int i = 0; i < std::min(nd, 5); ++i) c.intrinsics.distortion[static_cast<size_t>(i)] = d.at<double>(i);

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
  for (int v = 0; v < static_cast<int>(perView.total()); ++v) {
    CalibratedView view;
    view.rms = perView.at<double>(v);
    if (names.isSeq() && v < static_cast<int>(names.size()) && names[v].isString()) view.imageName = static_cast<std::string>(names[v]);
    c.views.push_back(view);
  }
  return c;
}

}  // namespace sartor::scan
