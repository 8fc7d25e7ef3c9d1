#include "calibration_images.hpp"

#include <filesystem>

#include "sartor/geom/error.hpp"

namespace sartor::cli {

std::vector<scan::BoardImage> readBoardImages(const std::vector<std::string>& paths, std::vector<scan::RejectedImage>& unreadable) {
  std::vector<scan::BoardImage> images;
  for (const std::string& path : paths) {
    try {
      images.push_back(scan::readBoardImage(path));
    } catch (const sartor::FileError&) {
      unreadable.push_back({std::filesystem::path(path).filename().string(), "not an image OpenCV can read"});
    }
  }
  return images;
}

nlohmann::json listRejected(const std::vector<scan::RejectedImage>& rejected, const std::string& what, std::ostream& text) {
  nlohmann::json list = nlohmann::json::array();
  if (!rejected.empty()) text << "rejected " << rejected.size() << " " << what << (rejected.size() == 1 ? "" : "s") << ":\n";
  for (const scan::RejectedImage& r : rejected) {
    text << "  " << r.imageName << ": " << r.reason << '\n';
    list.push_back({{"image", r.imageName}, {"reason", r.reason}});
  }
  return list;
}

}  // namespace sartor::cli
