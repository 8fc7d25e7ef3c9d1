#pragma once
// A file's bytes in and out, for the objects' files the project keeps (a capture's frames, a
// calibration) and hands back out (reconstruction, a customer's data).
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

#include "sartor/geom/error.hpp"

namespace sartor::core {

/// Writes `bytes` to `file`, making its folders. Throws sartor::FileError naming it.
inline void writeFileBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw FileError(file.string() + ": cannot be written");
}

}  // namespace sartor::core
