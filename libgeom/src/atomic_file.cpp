#include "sartor/geom/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "sartor/geom/error.hpp"

namespace sartor::geom {
namespace {

void flushToDisk(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw FileError(path.string() + ": cannot reopen the written file to flush it");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw FileError(path.string() + ": flushing to disk failed");
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path& temporary)>& write) {
  namespace fs = std::filesystem;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw FileError(target.string() + ": the folder " + folder.string() + " does not exist");
  std::random_device random;
  // Keep the extension: some writers choose their format by it.
  const fs::path temporary =
      folder / ("." + target.stem().string() + ".tmp" + std::to_string(random()) + target.extension().string());
  try {
    write(temporary);
    if (!fs::exists(temporary, ec)) throw FileError(target.string() + ": the writer produced no file");
    flushToDisk(temporary);
    fs::rename(temporary, target, ec);
    if (ec) throw FileError(target.string() + ": cannot replace the file: " + ec.message());
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& bytes) {
  writeFileAtomically(target, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw FileError(target.string() + ": cannot be written");
  });
}

}  // namespace sartor::geom
