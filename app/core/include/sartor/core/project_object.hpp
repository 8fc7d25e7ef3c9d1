#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sartor/geom/landmarks.hpp"
#include "sartor/geom/measurement_set.hpp"
#include "sartor/geom/mesh.hpp"
#include "sartor/geom/pattern/pattern.hpp"

namespace sartor::core {

/// The kinds of object a project holds. Garments join as they are built.
enum class ObjectKind { Customer, Calibration, CaptureSession, Body, LandmarkSet, MeasurementSet, Pattern };
/// "customer", "calibration", "capture_session", "body", "landmark_set", "measurement_set",
/// "pattern".
[[nodiscard]] std::string_view toString(ObjectKind kind);
[[nodiscard]] std::optional<ObjectKind> parseObjectKind(std::string_view name);
/// For people: "Customer", "Capture session", ...
[[nodiscard]] std::string_view labelOf(ObjectKind kind);

/// What an object was derived from, by which operation and with which parameters: what
/// recompute runs again when a source changes.
struct Provenance {
  /// "import", "capture", "calibrate", "reconstruct", "find_landmarks", "measure",
  /// "mannequin"; empty for an object the user made (a customer).
  std::string operation;
  std::vector<std::string> sources;  ///< ids of the objects it was derived from, in the operation's order
  nlohmann::json parameters = nlohmann::json::object();

  bool operator==(const Provenance&) const = default;
};

/// Files that belong to one object (a calibration's file, a capture's frames), by their path
/// under the object's folder in the project file. Shared and immutable: copying an object, as
/// undo does, copies no image.
using ObjectFiles = std::map<std::string, std::shared_ptr<const std::string>>;
[[nodiscard]] bool sameFiles(const ObjectFiles& a, const ObjectFiles& b);

/// A customer's consent to the capture and keeping of their body data.
struct Consent {
  std::string date;   ///< ISO 8601 (a day or a time)
  std::string scope;  ///< what it covers, in the customer's words or the store's form
  bool operator==(const Consent&) const = default;
};

struct Customer {
  std::optional<Consent> consent;  ///< none: not recorded yet (no capture may start)
  std::string notes;
  bool operator==(const Customer&) const = default;
};

/// A depth camera's calibration: the calibration file (`calibration.json`, as `sartor-cli
/// calibrate` writes it) and what a list shows of it.
struct Calibration {
  std::string device;        ///< the camera's URI or name
  double rmsErrorPx = 0.0;   ///< the calibration's reprojection error
  ObjectFiles files;
  bool operator==(const Calibration& o) const { return device == o.device && rmsErrorPx == o.rmsErrorPx && sameFiles(files, o.files); }
};

/// A capture session's folder (session.json and its frames) as the capture wrote it.
struct CaptureSession {
  std::string sensor;  ///< the sensor's name
  int views = 0;
  int frames = 0;
  ObjectFiles files;
  bool operator==(const CaptureSession& o) const {
    return sensor == o.sensor && views == o.views && frames == o.frames && sameFiles(files, o.files);
  }
};

enum class BodyKind { Scan, Reconstruction, Mannequin };
/// "scan", "reconstruction", "mannequin".
[[nodiscard]] std::string_view toString(BodyKind kind);
[[nodiscard]] std::optional<BodyKind> parseBodyKind(std::string_view name);

/// A body mesh in the project frame (mm, Y up, facing +Z). Immutable and shared: a change is
/// a new mesh.
struct Body {
  BodyKind kind = BodyKind::Scan;
  std::shared_ptr<const geom::TriangleMesh> mesh;
  /// The same kind and the same mesh: the same one shared, or equal vertex for vertex.
  bool operator==(const Body& o) const;
};

/// A body's landmarks; those the user moved by hand are named, and recompute keeps them.
struct Landmarks {
  geom::LandmarkSet set;
  std::set<std::string> moved;
  bool operator==(const Landmarks& o) const;
};

/// A body's measurements: those the engine computed and those the user entered in their
/// place, kept apart (an override never loses the computed value).
struct Measurements {
  geom::MeasurementSet computed;
  std::map<std::string, double> overrides;  ///< by key, mm
  /// The value a report gives: the override where there is one, else the computed value.
  [[nodiscard]] std::optional<double> valueMm(const std::string& key) const;
  /// The values a report gives, as one set: the computed ones with the overrides in their
  /// place (an override of a key not computed added with its definition's method).
  [[nodiscard]] geom::MeasurementSet withOverrides() const;
  bool operator==(const Measurements& o) const;
};

/// A garment's 2D pattern: its pieces and the seams between them (drafted from a
/// measurement set, or read from a file). Immutable and shared: a change is a new pattern.
struct Pattern {
  std::shared_ptr<const geom::pattern::Pattern> pattern;
  /// The same one shared, or the same pattern JSON.
  bool operator==(const Pattern& o) const;
};

using ObjectData = std::variant<Customer, Calibration, CaptureSession, Body, Landmarks, Measurements, Pattern>;

/// One object of a project: what every kind has, and its kind's data.
struct ProjectObject {
  std::string id;       ///< unique in the project, stable: "body-3"
  std::string name;     ///< for people; need not be unique
  std::string created;  ///< ISO 8601, UTC
  Provenance provenance;
  bool stale = false;  ///< a source changed since it was derived
  /// Why its last recompute failed; kept on the object and shown, never swallowed.
  std::optional<std::string> error;
  ObjectData data;
  /// Fields a newer minor version of the file format wrote, kept through a save: beside the
  /// common ones, and in the kind's own part.
  nlohmann::json unknown = nlohmann::json::object();
  nlohmann::json unknownData = nlohmann::json::object();

  [[nodiscard]] ObjectKind kind() const { return static_cast<ObjectKind>(data.index()); }
  template <class T>
  [[nodiscard]] const T* as() const { return std::get_if<T>(&data); }
  template <class T>
  [[nodiscard]] T* as() { return std::get_if<T>(&data); }

  bool operator==(const ProjectObject& o) const;
};

/// The current time as ISO 8601 UTC to the second: "2026-12-14T09:30:00Z".
[[nodiscard]] std::string nowIso8601();

}  // namespace sartor::core
