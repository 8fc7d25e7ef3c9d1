#pragma once

#include <filesystem>
#include <string>

#include "sartor/scan/calibration_result.hpp"
#include "sartor/scan/calibration_stereo.hpp"
#include "sartor/scan/calibration_turntable.hpp"

namespace sartor::scan {

/// Writes a calibration as OpenCV FileStorage YAML, atomically, with the keys OpenCV's
/// calibration sample writes — `calibration_time`, `nframes`, `image_width`, `image_height`,
/// `board_width`, `board_height`, `square_size` (metres, as the sample's files have it), `flags`,
/// `camera_matrix`, `distortion_coefficients` (5×1), `avg_reprojection_error`,
/// `per_view_reprojection_errors`, `extrinsic_parameters` (per view the board's rotation vector
/// and translation, in metres like square_size) — and the sensor's identity (`sensor_uri`, `sensor_name`),
/// the board (`board`, e.g. "chessboard:9x6", and for ChArUco `marker_size`, `dictionary`) and
/// the views' names (`view_names`). An empty calibration time is written as now.
/// Throws sartor::FileError naming the file.
void saveCalibration(const std::filesystem::path& path, const CameraCalibration& calibration);

/// Reads what saveCalibration writes, or OpenCV's own sample files. Requires `camera_matrix`
/// (3×3), `distortion_coefficients` (4, 5, 8, 12 or 14 values: the first 5 kept, a missing k3
/// read as 0), `image_width`, `image_height` and `avg_reprojection_error`; the rest is read when
/// present. Throws sartor::FileError naming the file and the missing or malformed field.
[[nodiscard]] CameraCalibration loadCalibration(const std::filesystem::path& path);

/// Writes a stereo (depth-to-colour) calibration as OpenCV FileStorage YAML, atomically, with
/// the keys of OpenCV's stereo_calib sample: `M1`, `D1` (the first camera: infrared/depth),
/// `M2`, `D2` (the second: colour), `R`, `T` (X_second = R·X_first + T; T in mm), and
/// `calibration_time`, `sensor_uri`, `sensor_name`, `image_width_1`, `image_height_1`,
/// `image_width_2`, `image_height_2`, `avg_reprojection_error`, `npairs`.
void saveStereoCalibration(const std::filesystem::path& path, const StereoCalibration& calibration, const std::string& sensorUri = {},
                           const std::string& sensorName = {});

/// Reads what saveStereoCalibration writes; `M1`, `D1`, `M2`, `D2`, `R` and `T` are required.
/// Throws sartor::FileError naming the file and the missing or malformed field.
[[nodiscard]] StereoCalibration loadStereoCalibration(const std::filesystem::path& path);

/// Writes a turntable calibration as OpenCV FileStorage YAML, atomically: `axis_direction`
/// (3×1, unit, in the camera's frame; the turntable turns positively about it),
/// `axis_point_mm` (3×1, a point of the axis level with the board), `axis_rms_mm`, `nviews`,
/// `view_names`, `view_angles_deg`, `view_rms_mm`, the camera as the camera file has it
/// (`image_width`, `image_height`, `camera_matrix`, `distortion_coefficients`), the board
/// (`board`, `board_width`, `board_height`, `square_size` in metres), `calibration_time`
/// (now when empty), `sensor_uri` and `sensor_name`. Throws sartor::FileError naming the file.
void saveTurntableCalibration(const std::filesystem::path& path, const TurntableCalibration& calibration);

/// Reads what saveTurntableCalibration writes; `axis_direction` (3 values, not zero: it is
/// normalised) and `axis_point_mm` (3 values) are required, the rest read when present.
/// Throws sartor::FileError naming the file and the missing or malformed field.
[[nodiscard]] TurntableCalibration loadTurntableCalibration(const std::filesystem::path& path);

/// The time now as OpenCV's calibration sample writes it (strftime "%c", local time).
[[nodiscard]] std::string calibrationTimeNow();

}  // namespace sartor::scan
