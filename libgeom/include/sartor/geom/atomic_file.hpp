#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace sartor::geom {

/// Writes a file so that a reader never sees half of it and a failure never destroys the old
/// one: `write` fills a temporary file beside `target`, which is then flushed to disk and
/// renamed over `target`. The temporary file is removed if `write` throws.
/// Throws sartor::FileError naming the file when the folder is not writable.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path& temporary)>& write);

/// The same for a file whose whole content is `bytes`.
void writeFileAtomically(const std::filesystem::path& target, const std::string& bytes);

}  // namespace sartor::geom
