#include "sartor/core/turntable_calibration.hpp"

#include "file_bytes.hpp"
#include "sartor/core/command.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/board.hpp"
#include "sartor/scan/board_image.hpp"
#include "sartor/scan/calibration_file.hpp"

namespace sartor::core {

namespace fs = std::filesystem;

scan::TurntableCalibration calibrateTurntable(const TurntableCalibrationInput& input, const geom::Progress& progress) {
  const scan::CameraCalibration camera = scan::loadCalibration(input.camera);
  std::vector<scan::RejectedImage> unreadable;
  std::vector<scan::BoardImage> images;
  for (size_t i = 0; i < input.images.size(); ++i) {
    progress.report(0.8 * static_cast<double>(i) / static_cast<double>(input.images.size()), "reading the board's images");
    try {
      images.push_back(scan::readBoardImage(input.images[i]));
    } catch (const FileError&) {
      unreadable.push_back({input.images[i].filename().string(), "not an image OpenCV can read"});
    }
  }
  progress.report(0.8, "finding the board and the axis");
  scan::TurntableCalibration c = scan::calibrateTurntable(input.board, images, camera.intrinsics);
  c.rejected.insert(c.rejected.begin(), unreadable.begin(), unreadable.end());
  if (input.depthToColour) {
    // The images are the colour camera's: the axis goes into the depth camera's frame, where
    // the captures' frames are, with the depth camera's intrinsics.
    const scan::StereoCalibration stereo = scan::loadStereoCalibration(*input.depthToColour);
    c.axis = scan::transformedAxis(c.axis, stereo.firstToSecond.inverse(Eigen::Isometry));
    c.camera = stereo.first;
  }
  // The axis is in this camera's frame: by default the sensor is the camera file's.
  c.sensorUri = input.sensorUri.empty() ? camera.sensorUri : input.sensorUri;
  c.sensorName = input.sensorName.empty() ? camera.sensorName : input.sensorName;
  c.calibrationTime = scan::calibrationTimeNow();
  progress.report(1.0, "done");
  return c;
}

std::unique_ptr<Command> addTurntableCalibration(const Project& project, const fs::path& file, const std::string& name) {
  const scan::TurntableCalibration c = scan::loadTurntableCalibration(file);  // checks it is one
  ProjectObject o;
  o.name = name.empty() ? file.stem().string() : name;
  o.created = nowIso8601();
  o.provenance = {kCalibrateTurntable,
                  {},
                  {{"file", fs::absolute(file).string()},
                   {"axis_rms_mm", c.axis.rmsMm},
                   {"views", c.viewNames.size()},
                   {"board", scan::boardSpec(c.board)},
                   {"square_mm", c.board.squareMm}}};
  // (The reprojection error is the camera's whose frame the axis is in: a turntable's own
  // error is its axis's RMS, in the parameters.)
  const std::string device = !c.sensorName.empty() ? c.sensorName : !c.sensorUri.empty() ? c.sensorUri : "depth camera";
  o.data = Calibration{device, 0.0, {{kTurntableCalibrationFile, fileBytes(file)}}};
  return ObjectsEdit::make("Add turntable calibration " + o.name, project, [&](Project& p) {
    o.id = p.newId(ObjectKind::Calibration);
    p.insert(o);
  });
}

bool isTurntableCalibrationFile(const fs::path& file) {
  // (saveTurntableCalibration's key; a camera's file has a camera matrix instead.)
  return fileBytes(file)->find("axis_direction") != std::string::npos;
}

std::optional<scan::TurntableCalibration> turntableCalibrationOf(const ProjectObject& object) {
  const Calibration* c = object.as<Calibration>();
  if (!c) return std::nullopt;
  const auto file = c->files.find(kTurntableCalibrationFile);
  if (file == c->files.end() || !file->second) return std::nullopt;
  const TemporaryPath copy(kTurntableCalibrationFile);
  writeFileBytes(copy.path(), *file->second);
  return scan::loadTurntableCalibration(copy.path());
}

void writeTurntableCalibration(const ProjectObject& object, const fs::path& file) {
  const Calibration* c = object.as<Calibration>();
  const auto it = c ? c->files.find(kTurntableCalibrationFile) : ObjectFiles::const_iterator{};
  if (!c || it == c->files.end() || !it->second) throw InvalidInput("'" + object.id + "' holds no turntable calibration");
  writeFileBytes(file, *it->second);
}

}  // namespace sartor::core
