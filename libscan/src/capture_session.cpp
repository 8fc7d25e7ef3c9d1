#include "sartor/scan/capture_session.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "sartor/geom/atomic_file.hpp"
#include "sartor/geom/error.hpp"
#include "sartor/scan/depth_image_io.hpp"
#include "sartor/scan/temporal_average.hpp"

namespace sartor::scan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "sartor-capture-session";
constexpr int kVersion = 1;

std::string nowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string stem(int view, std::size_t k) {
  char text[48];
  std::snprintf(text, sizeof text, "view%03d_frame%03zu", view, k);
  return text;
}

// An image written to disk and flushed before the session lists it.
void writePng(const fs::path& path, const cv::Mat& image) {
  geom::writeFileAtomically(path, [&](const fs::path& temporary) {
    if (!cv::imwrite(temporary.string(), image)) throw FileError(path.string() + ": cannot write the image");
  });
}

json toJson(const Eigen::Isometry3d& pose) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) rows.push_back(pose.matrix()(r, c));
  }
  return rows;
}

json toJson(const CaptureSession& s) {
  const CameraIntrinsics& k = s.sensor.intrinsics;
  json j{{"format", kFormat},
         {"version", kVersion},
         {"created", s.created},
         {"sensor", {{"uri", s.sensor.uri}, {"name", s.sensor.name}}},
         {"intrinsics",
          {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"distortion", k.distortion}}},
         {"depth_units", "mm"},
         {"views", json::array()}};
  if (s.oni) j["oni"] = s.oni->generic_string();
  for (const SessionView& v : s.views) {
    json view{{"camera_to_subject", toJson(v.cameraToSubject)}, {"frames", json::array()}};
    if (v.turntableAngleDeg) view["turntable_angle_deg"] = *v.turntableAngleDeg;
    if (!v.sensor.empty()) view["sensor"] = v.sensor;
    for (const SessionFrame& f : v.frames) {
      json frame{{"depth", f.depth.generic_string()}, {"timestamp_us", f.timestampUs}, {"index", f.index}};
      if (f.colour) frame["colour"] = f.colour->generic_string();
      if (f.infrared) frame["infrared"] = f.infrared->generic_string();
      view["frames"].push_back(std::move(frame));
    }
    j["views"].push_back(std::move(view));
  }
  return j;
}

// A field of `j`, named by its path for the error message.
const json& field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InvalidInput("session.json: " + where + " has no \"" + key + "\"");
  return j.at(key);
}

template <class T>
T value(const json& j, const char* key, const std::string& where) {
  try {
    return field(j, key, where).get<T>();
  } catch (const json::exception&) {
    throw InvalidInput("session.json: " + where + "." + key + " is not of the expected kind");
  }
}

Eigen::Isometry3d poseFrom(const json& j, const std::string& where) {
  const auto m = value<std::vector<double>>(j, "camera_to_subject", where);
  if (m.size() != 16) throw InvalidInput("session.json: " + where + ".camera_to_subject needs 16 numbers (a 4×4 matrix by rows)");
  Eigen::Isometry3d pose;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  }
  const Eigen::Matrix3d R = pose.linear();
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0)) {
    throw InvalidInput("session.json: " + where + ".camera_to_subject is not a rotation and a translation");
  }
  return pose;
}

// A 16-bit image of the sensor's size (depth or infrared, mm or the sensor's units as written).
DepthImage readSixteenBit(const fs::path& path, const CameraIntrinsics& c) {
  DepthImage image = readDepthImage(path);  // values as written: 1000 to the metre is no scaling
  if (image.width != c.width || image.height != c.height) {
    throw FileError(path.string() + ": " + std::to_string(image.width) + "×" + std::to_string(image.height) + ", but the sensor's images are " +
                    std::to_string(c.width) + "×" + std::to_string(c.height));
  }
  return image;
}

}  // namespace

std::size_t CaptureSession::nFrames() const {
  std::size_t n = 0;
  for (const SessionView& v : views) n += v.frames.size();
  return n;
}

SessionWriter::SessionWriter(fs::path folder, SessionSensor sensor) {
  std::error_code ec;
  if (fs::exists(folder / "session.json", ec)) {
    throw FileError(folder.string() + ": holds a capture session already; choose another folder (nothing was overwritten)");
  }
  fs::create_directories(folder / "frames", ec);
  if (ec) throw FileError(folder.string() + ": cannot create the session folder: " + ec.message());
  if (!(sensor.intrinsics.width > 0 && sensor.intrinsics.height > 0)) throw InvalidInput("capture session: the sensor's image size is not set");
  session_.folder = std::move(folder);
  session_.sensor = std::move(sensor);
  session_.created = nowUtc();
  save();
}

int SessionWriter::addView(SessionView view) {
  view.frames.clear();
  session_.views.push_back(std::move(view));
  save();
  return static_cast<int>(session_.views.size()) - 1;
}

void SessionWriter::addFrame(int view, const DepthFrame& frame) {
  if (view < 0 || view >= static_cast<int>(session_.views.size())) {
    throw InvalidInput("capture session: no view " + std::to_string(view) + " (" + std::to_string(session_.views.size()) + " views)");
  }
  checkFrame(frame, "capture session frame");
  const CameraIntrinsics& k = session_.sensor.intrinsics;
  if (frame.depth.width != k.width || frame.depth.height != k.height) {
    throw InvalidInput("capture session: a " + std::to_string(frame.depth.width) + "×" + std::to_string(frame.depth.height) + " frame from a " +
                       std::to_string(k.width) + "×" + std::to_string(k.height) + " sensor");
  }
  SessionView& v = session_.views[static_cast<std::size_t>(view)];
  const std::string name = stem(view, v.frames.size());
  SessionFrame f;
  f.timestampUs = frame.timestampUs, f.index = frame.index;
  f.depth = fs::path("frames") / (name + "_depth.png");
  writeDepthPng(session_.folder / f.depth, frame.depth);
  if (frame.hasColour()) {
    cv::Mat bgr;
    cv::cvtColor(cv::Mat(frame.colour.height, frame.colour.width, CV_8UC3, const_cast<std::uint8_t*>(frame.colour.data.data())), bgr, cv::COLOR_RGB2BGR);
    f.colour = fs::path("frames") / (name + "_colour.png");
    writePng(session_.folder / *f.colour, bgr);
  }
  if (frame.hasInfrared()) {
    f.infrared = fs::path("frames") / (name + "_ir.png");
    writeDepthPng(session_.folder / *f.infrared, frame.infrared);  // a 16-bit grey PNG, as depth
  }
  v.frames.push_back(std::move(f));
  save();
}

void SessionWriter::setOni(const fs::path& relative) {
  session_.oni = relative;
  save();
}

void SessionWriter::save() const {
  const std::string text = toJson(session_).dump(2);
  geom::writeFileAtomically(session_.folder / "session.json", [&](const fs::path& temporary) {
    std::ofstream out(temporary);
    out << text << '\n';
    if (!out) throw FileError(temporary.string() + ": cannot write the session");
  });
}

CaptureSession readSession(const fs::path& folder) {
  const fs::path file = folder / "session.json";
  std::ifstream in(file);
  if (!in) throw FileError(folder.string() + ": no session.json (not a capture session folder)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InvalidInput(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (value<std::string>(j, "format", "the file") != kFormat) throw InvalidInput(file.string() + ": not a capture session");
  if (value<int>(j, "version", "the file") > kVersion) throw InvalidInput(file.string() + ": written by a newer version of this program");
  CaptureSession s;
  s.folder = folder;
  s.created = value<std::string>(j, "created", "the file");
  const json& sensor = field(j, "sensor", "the file");
  s.sensor.uri = value<std::string>(sensor, "uri", "sensor");
  s.sensor.name = value<std::string>(sensor, "name", "sensor");
  const json& k = field(j, "intrinsics", "the file");
  CameraIntrinsics& c = s.sensor.intrinsics;
  c.width = value<int>(k, "width", "intrinsics"), c.height = value<int>(k, "height", "intrinsics");
  c.fx = value<double>(k, "fx", "intrinsics"), c.fy = value<double>(k, "fy", "intrinsics");
  c.cx = value<double>(k, "cx", "intrinsics"), c.cy = value<double>(k, "cy", "intrinsics");
  c.distortion = value<std::array<double, 5>>(k, "distortion", "intrinsics");
  if (!(c.width > 0 && c.height > 0 && c.fx > 0.0 && c.fy > 0.0)) throw InvalidInput(file.string() + ": the intrinsics have no size or focal length");
  if (j.contains("oni")) s.oni = value<std::string>(j, "oni", "the file");
  const json& views = field(j, "views", "the file");
  if (!views.is_array()) throw InvalidInput("session.json: views is not a list");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string where = "views[" + std::to_string(v) + "]";
    SessionView view;
    view.cameraToSubject = poseFrom(views[v], where);
    if (views[v].contains("turntable_angle_deg")) view.turntableAngleDeg = value<double>(views[v], "turntable_angle_deg", where);
    if (views[v].contains("sensor")) view.sensor = value<std::string>(views[v], "sensor", where);
    const json& frames = field(views[v], "frames", where);
    if (!frames.is_array()) throw InvalidInput("session.json: " + where + ".frames is not a list");
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const std::string at = where + ".frames[" + std::to_string(f) + "]";
      SessionFrame frame;
      frame.depth = value<std::string>(frames[f], "depth", at);
      if (frames[f].contains("colour")) frame.colour = value<std::string>(frames[f], "colour", at);
      if (frames[f].contains("infrared")) frame.infrared = value<std::string>(frames[f], "infrared", at);
      frame.timestampUs = value<std::int64_t>(frames[f], "timestamp_us", at);
      frame.index = value<std::int64_t>(frames[f], "index", at);
      for (const auto& p : {std::optional(frame.depth), frame.colour, frame.infrared}) {
        if (p && !fs::exists(folder / *p)) throw InvalidInput(file.string() + ": " + at + " lists " + p->generic_string() + ", which is missing");
      }
      view.frames.push_back(std::move(frame));
    }
    s.views.push_back(std::move(view));
  }
  return s;
}

DepthFrame loadFrame(const CaptureSession& session, int view, int k) {
  if (view < 0 || view >= static_cast<int>(session.views.size()) || k < 0 ||
      k >= static_cast<int>(session.views[static_cast<std::size_t>(view)].frames.size())) {
    throw InvalidInput("capture session: no frame " + std::to_string(k) + " in view " + std::to_string(view));
  }
  const SessionFrame& f = session.views[static_cast<std::size_t>(view)].frames[static_cast<std::size_t>(k)];
  const CameraIntrinsics& c = session.sensor.intrinsics;
  DepthFrame frame;
  frame.intrinsics = c;
  frame.timestampUs = f.timestampUs, frame.index = f.index;
  frame.depth = readSixteenBit(session.folder / f.depth, c);
  if (f.colour) {
    const fs::path path = session.folder / *f.colour;
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (bgr.empty()) throw FileError(path.string() + ": cannot read the image");
    if (bgr.type() != CV_8UC3 || bgr.cols != c.width || bgr.rows != c.height) {
      throw FileError(path.string() + ": not an 8-bit colour image of the sensor's size " + std::to_string(c.width) + "×" + std::to_string(c.height));
    }
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    frame.colour = ColourImage::filled(c.width, c.height);
    for (int v = 0; v < c.height; ++v) {
      const auto* row = rgb.ptr<std::uint8_t>(v);
      std::copy(row, row + 3 * c.width, frame.colour.data.begin() + static_cast<std::ptrdiff_t>(v) * 3 * c.width);
    }
  }
  if (f.infrared) frame.infrared = readSixteenBit(session.folder / *f.infrared, c);
  return frame;
}

DepthFrame loadViewFrame(const CaptureSession& session, int view) {
  if (view < 0 || view >= static_cast<int>(session.views.size())) {
    throw InvalidInput("capture session: no view " + std::to_string(view) + " (" + std::to_string(session.views.size()) + " views)");
  }
  const auto n = static_cast<int>(session.views[static_cast<size_t>(view)].frames.size());
  if (n == 0) throw InvalidInput("capture session: view " + std::to_string(view) + " has no frames");
  if (n == 1) return loadFrame(session, view, 0);
  std::vector<DepthFrame> frames;
  for (int k = 0; k < n; ++k) frames.push_back(loadFrame(session, view, k));
  return averageFrames(frames);
}

}  // namespace sartor::scan
