#pragma once
// A file's bytes in and out, for the objects' files the project keeps (a capture's frames, a
// calibration) and hands back out (reconstruction, a customer's data).
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <system_error>

#include "sartor/geom/error.hpp"

namespace sartor::core {

/// A folder's files (a capture's session.json and frames) are at most this large each.
inline constexpr std::uintmax_t kLargestObjectFile = 1ull << 30;

/// The bytes of `file`, to keep in an object. Throws sartor::FileError naming it.
inline std::shared_ptr<const std::string> fileBytes(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw FileError(file.string() + ": cannot be read: " + ec.message());
  if (size > kLargestObjectFile) throw FileError(file.string() + ": " + std::to_string(size) + " bytes, larger than a capture's file can be");
  std::ifstream in(file, std::ios::binary);
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw FileError(file.string() + ": cannot be read");
  return std::make_shared<const std::string>(std::move(bytes));
}

/// Writes `bytes` to `file`, making its folders. Throws sartor::FileError naming it.
inline void writeFileBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw FileError(file.string() + ": cannot be written");
}

/// A file or folder of this name in the temporary directory, made unique, removed with what
/// it holds when this goes.
class TemporaryPath {
 public:
  explicit TemporaryPath(const std::string& name) {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() / ("sartor-" + std::to_string(random()) + "-" + name);
  }
  ~TemporaryPath() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace sartor::core
