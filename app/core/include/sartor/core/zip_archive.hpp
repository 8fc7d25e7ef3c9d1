#pragma once

// Zip archives, as the project file (.sartor) stores them: a reader that does not trust
// what it opens, and a writer whose output depends only on what was added.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

struct zip;  // libzip's zip_t, kept out of this header

namespace sartor::core {

/// What a reader accepts of an archive before reading any of it.
struct ArchiveLimits {
  std::uint64_t maxEntrySize = 4ull << 30;   ///< bytes, uncompressed, of one entry
  std::uint64_t maxTotalSize = 16ull << 30;  ///< bytes, uncompressed, of all entries
  std::uint64_t maxEntries = 100000;
  /// An entry's declared size over its compressed size: deflate cannot expand more than about
  /// 1032:1, so a larger ratio is a lying header (a zip bomb).
  double maxCompressionRatio = 1100.0;
};

struct ZipEntry {
  std::string name;                 ///< '/'-separated; a directory's ends with '/'
  std::uint64_t size = 0;           ///< bytes, uncompressed, as declared
  std::uint64_t compressedSize = 0; ///< bytes in the file
};

/// Reads a zip archive that it does not trust. Opening checks the whole central directory
/// (libzip's ZIP_CHECKCONS and ZIP_RDONLY): a truncated or malformed file is refused
/// (FileError); each entry's name must be a relative path of '/'-separated parts, none empty,
/// '.' or '..', no backslash, no drive letter, no leading '/', no control characters, and not
/// a duplicate; an entry must not be encrypted and must be stored or deflated; declared sizes
/// are checked against the limits before anything is allocated (InvalidInput). A directory
/// entry (name ending in '/') is allowed and listed with size 0.
/// Not thread-safe: one reader per thread.
class ZipReader {
 public:
  explicit ZipReader(const std::filesystem::path& file, ArchiveLimits limits = {});
  ~ZipReader();
  ZipReader(ZipReader&&) noexcept;
  ZipReader& operator=(ZipReader&&) noexcept;
  ZipReader(const ZipReader&) = delete;
  ZipReader& operator=(const ZipReader&) = delete;

  [[nodiscard]] const std::filesystem::path& file() const;
  [[nodiscard]] const std::vector<ZipEntry>& entries() const;  ///< in archive order
  [[nodiscard]] bool contains(std::string_view name) const;
  /// The whole entry. Throws InvalidInput for a name not in the archive; FileError when the
  /// data does not match its declared size or CRC (a damaged file), naming the entry.
  [[nodiscard]] std::string read(std::string_view name) const;

 private:
  struct Discard {
    void operator()(zip* archive) const;
  };
  std::filesystem::path file_;
  std::unique_ptr<zip, Discard> archive_;
  std::vector<ZipEntry> entries_;
  std::map<std::string, std::uint64_t, std::less<>> index_;  ///< name -> position in entries_
};

/// Writes a new archive at `file` (replacing one there): entries are added from memory and
/// written when close() is called. Not atomic by itself (the caller writes to a temporary
/// file and renames). Entries carry a fixed time (1980-01-01 00:00), so the same entries give
/// the same bytes.
class ZipWriter {
 public:
  explicit ZipWriter(const std::filesystem::path& file);
  /// Discards an archive not closed: nothing is written at `file` unless close() succeeded.
  ~ZipWriter();
  ZipWriter(const ZipWriter&) = delete;
  ZipWriter& operator=(const ZipWriter&) = delete;

  /// Adds an entry; `compress` false stores it (for data that does not compress, e.g. PNG
  /// frames), true deflates it at `level` 1..9. A name ending in '/' adds a directory (its
  /// bytes must be empty). Throws InvalidInput for a name the reader would refuse or a duplicate.
  void add(std::string_view name, std::string bytes, bool compress = true, int level = 6);
  /// Throws FileError naming the file if writing fails.
  void close();

 private:
  std::filesystem::path file_;
  zip* archive_ = nullptr;
  std::deque<std::string> bytes_;  ///< libzip reads them only at close (zip_source_buffer does not copy)
  std::set<std::string, std::less<>> names_;
};

}  // namespace sartor::core
