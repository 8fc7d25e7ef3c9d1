#include "sartor/core/zip_archive.hpp"

#include <zip.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

/// A name as the messages show it: quoted, control characters escaped (a hostile name must
/// not drive the terminal that prints the message).
std::string quotedName(std::string_view name) {
  std::string out = "'";
  for (const unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "'";
}

/// Why an entry name is not a safe relative path, or nothing when it is.
std::optional<std::string> nameProblem(std::string_view name) {
  if (name.empty()) return "has an empty name";
  for (const unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) return "contains a control character";
    if (c == '\\') return "contains a backslash";
  }
  if (name.front() == '/') return "is an absolute path (it starts with '/')";
  const bool letter = (name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z');
  if (name.size() >= 2 && letter && name[1] == ':') return "starts with a drive letter";
  std::string_view rest = name;
  if (rest.back() == '/') rest.remove_suffix(1);  // a directory
  while (true) {
    const auto slash = rest.find('/');
    const std::string_view part = rest.substr(0, slash);
    if (part.empty()) return "has an empty part ('//')";
    if (part == "." || part == "..") return "has a '" + std::string(part) + "' part";
    if (slash == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(slash + 1);
  }
}

std::string nameMessage(const std::string& where, std::string_view name, const std::string& problem) {
  return where + ": the entry " + quotedName(name) + " " + problem +
         "; an entry must be a relative path of '/'-separated parts";
}

/// libzip's words for an error code from zip_open (call it at once: it reads errno).
std::string openErrorWords(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string words = zip_error_strerror(&error);
  zip_error_fini(&error);
  return words;
}

/// The first name that appears twice, found by opening without ZIP_CHECKCONS (which refuses
/// duplicates without saying which).
std::optional<std::string> duplicateName(const std::filesystem::path& file) {
  int code = 0;
  zip_t* archive = zip_open(file.c_str(), ZIP_RDONLY, &code);
  if (archive == nullptr) return std::nullopt;
  std::optional<std::string> duplicate;
  std::set<std::string, std::less<>> seen;
  const zip_int64_t n = zip_get_num_entries(archive, 0);
  for (zip_int64_t i = 0; i < n && !duplicate; ++i) {
    const char* name = zip_get_name(archive, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_RAW);
    if (name != nullptr && !seen.emplace(name).second) duplicate = name;
  }
  zip_discard(archive);
  return duplicate;
}

[[noreturn]] void throwOpenError(const std::filesystem::path& file, int code) {
  const std::string where = file.string();
  switch (code) {
    case ZIP_ER_NOENT: throw FileError(where + ": no such file");
    case ZIP_ER_NOZIP:
      throw FileError(where + ": not a zip archive, or one cut short (no end of central directory record found)");
    case ZIP_ER_INCONS:
      throw FileError(where + ": a damaged or truncated zip archive (its central directory does not match its entries)");
    case ZIP_ER_MULTIDISK: throw FileError(where + ": a zip archive split over several disks, which is not supported");
    case ZIP_ER_EXISTS: {
      const auto name = duplicateName(file);
      if (name) throw InvalidInput(where + ": the entry " + quotedName(*name) + " appears twice");
      throw InvalidInput(where + ": two entries have the same name");
    }
    default: {
      const std::string words = openErrorWords(code);
      throw FileError(where + ": cannot open as a zip archive: " + words);
    }
  }
}

/// The checks on one entry's header, before any of its data is read.
void checkEntry(const std::string& where, const ZipEntry& entry, const zip_stat_t& stat, const ArchiveLimits& limits) {
  const std::string name = "the entry " + quotedName(entry.name);
  const std::string size = std::to_string(entry.size), packed = std::to_string(entry.compressedSize);
  if (stat.encryption_method != ZIP_EM_NONE) throw InvalidInput(where + ": " + name + " is encrypted, which is not supported");
  if (stat.comp_method != ZIP_CM_STORE && stat.comp_method != ZIP_CM_DEFLATE) {
    throw InvalidInput(where + ": " + name + " is compressed by method " + std::to_string(stat.comp_method) +
                       "; only stored (0) and deflated (8) entries are read");
  }
  if (entry.name.back() == '/' && entry.size != 0) {
    throw InvalidInput(where + ": " + name + " is a directory (its name ends in '/') but declares " + size + " bytes");
  }
  if (entry.size > limits.maxEntrySize) {
    throw InvalidInput(where + ": " + name + " declares " + size + " bytes, more than the " +
                       std::to_string(limits.maxEntrySize) + " an entry may hold");
  }
  if (stat.comp_method == ZIP_CM_STORE && entry.size != entry.compressedSize) {
    throw InvalidInput(where + ": " + name + " is stored (not compressed) but declares " + size + " bytes in " + packed);
  }
  if (entry.size == 0) return;
  const double ratio = entry.compressedSize == 0 ? INFINITY : double(entry.size) / double(entry.compressedSize);
  if (ratio > limits.maxCompressionRatio) {
    const std::string words = std::isinf(ratio) ? "no compressed bytes at all" : packed + " compressed bytes, a ratio of " +
                              std::to_string(std::llround(ratio)) + ":1";
    throw InvalidInput(where + ": " + name + " declares " + size + " bytes from " + words + ", more than the " +
                       std::to_string(std::llround(limits.maxCompressionRatio)) +
                       ":1 deflate can reach (a lying header, or a zip bomb)");
  }
}

/// What went wrong reading an entry's data, in plain words.
std::string damageWords(zip_error_t* error) {
  switch (zip_error_code_zip(error)) {
    case ZIP_ER_CRC: return "its data does not match its checksum (CRC): the file is damaged";
    case ZIP_ER_COMPRESSED_DATA: return "its compressed data is invalid: the file is damaged";
    case ZIP_ER_INCONS: return "its data does not match its header: the file is damaged";
    default: return zip_error_strerror(error);
  }
}

struct CloseFile {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

}  // namespace

void ZipReader::Discard::operator()(zip* archive) const { zip_discard(archive); }

ZipReader::ZipReader(const std::filesystem::path& file, ArchiveLimits limits) : file_(file) {
  const std::string where = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw FileError(where + ": a folder, not a zip archive");
  // Clearer than libzip's "not a zip archive" (an empty archive still holds its 22-byte end record).
  if (std::filesystem::file_size(file, ec) == 0 && !ec) throw FileError(where + ": an empty file (0 bytes), not a zip archive");

  int code = 0;
  archive_.reset(zip_open(file.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code));
  if (!archive_) throwOpenError(file, code);

  const zip_int64_t n = zip_get_num_entries(archive_.get(), 0);
  if (n < 0) throw FileError(where + ": cannot count the entries: " + zip_strerror(archive_.get()));
  if (std::uint64_t(n) > limits.maxEntries) {
    throw InvalidInput(where + ": " + std::to_string(n) + " entries, more than the " + std::to_string(limits.maxEntries) +
                       " an archive may hold");
  }
  entries_.reserve(std::size_t(n));
  std::uint64_t total = 0;
  for (zip_uint64_t i = 0; i < zip_uint64_t(n); ++i) {
    // The raw bytes are what another unzip tool would write to disk: check those.
    const char* raw = zip_get_name(archive_.get(), i, ZIP_FL_ENC_RAW);
    const char* name = zip_get_name(archive_.get(), i, 0);  // as UTF-8
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (raw == nullptr || name == nullptr || zip_stat_index(archive_.get(), i, 0, &stat) < 0) {
      throw FileError(where + ": cannot read entry " + std::to_string(i) + ": " + zip_strerror(archive_.get()));
    }
    if (const auto problem = nameProblem(raw)) throw InvalidInput(nameMessage(where, raw, *problem));
    ZipEntry entry{name, stat.size, stat.comp_size};
    if (!index_.emplace(entry.name, i).second) throw InvalidInput(where + ": the entry " + quotedName(entry.name) + " appears twice");
    checkEntry(where, entry, stat, limits);
    total += entry.size;  // no overflow: each is at most maxEntrySize, checked above
    if (total > limits.maxTotalSize) {
      throw InvalidInput(where + ": the entries up to " + quotedName(entry.name) + " declare " + std::to_string(total) +
                         " bytes in all, more than the " + std::to_string(limits.maxTotalSize) + " an archive may hold");
    }
    entries_.push_back(std::move(entry));
  }
}

ZipReader::~ZipReader() = default;
ZipReader::ZipReader(ZipReader&&) noexcept = default;
ZipReader& ZipReader::operator=(ZipReader&&) noexcept = default;

const std::filesystem::path& ZipReader::file() const { return file_; }
const std::vector<ZipEntry>& ZipReader::entries() const { return entries_; }
bool ZipReader::contains(std::string_view name) const { return index_.find(name) != index_.end(); }

std::string ZipReader::read(std::string_view name) const {
  const std::string where = file_.string();
  const auto found = index_.find(name);
  if (found == index_.end()) throw InvalidInput(where + ": no entry " + quotedName(name) + " in the archive");
  const ZipEntry& entry = entries_[found->second];
  const std::string what = where + ": the entry " + quotedName(entry.name);

  std::unique_ptr<zip_file_t, CloseFile> f(zip_fopen_index(archive_.get(), found->second, 0));
  if (!f) throw FileError(what + " cannot be read: " + damageWords(zip_get_error(archive_.get())));
  std::string bytes(entry.size, '\0');  // the declared size, within the limits checked at opening
  std::uint64_t got = 0;
  while (got < entry.size) {
    const zip_int64_t n = zip_fread(f.get(), bytes.data() + got, entry.size - got);
    if (n < 0) throw FileError(what + " cannot be read: " + damageWords(zip_file_get_error(f.get())));
    if (n == 0) break;
    got += std::uint64_t(n);
  }
  // libzip checks the CRC only when a read reaches the end of the data, so read once more.
  char probe = 0;
  const zip_int64_t more = zip_fread(f.get(), &probe, 1);
  if (more < 0) throw FileError(what + " cannot be read: " + damageWords(zip_file_get_error(f.get())));
  if (got < entry.size) {
    throw FileError(what + " holds " + std::to_string(got) + " bytes but declares " + std::to_string(entry.size) +
                    ": the file is damaged");
  }
  if (more > 0) throw FileError(what + " holds more than the " + std::to_string(entry.size) + " bytes it declares: the file is damaged");
  return bytes;
}

ZipWriter::ZipWriter(const std::filesystem::path& file) : file_(file) {
  int code = 0;
  archive_ = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (archive_ == nullptr) throw FileError(file.string() + ": cannot create a zip archive: " + openErrorWords(code));
}

ZipWriter::~ZipWriter() {
  if (archive_ != nullptr) zip_discard(archive_);  // leaves `file` as it was
}

void ZipWriter::add(std::string_view name, std::string bytes, bool compress, int level) {
  const std::string where = file_.string();
  if (archive_ == nullptr) throw InvalidInput(where + ": the archive is closed; the entry " + quotedName(name) + " cannot be added");
  if (const auto problem = nameProblem(name)) throw InvalidInput(nameMessage(where, name, *problem));
  const std::string what = where + ": the entry " + quotedName(name);
  if (names_.contains(name)) throw InvalidInput(what + " is added twice");
  if (compress && (level < 1 || level > 9)) {
    throw InvalidInput(what + ": deflate level " + std::to_string(level) + ", expected 1 to 9");
  }
  const bool directory = name.back() == '/';
  if (directory && !bytes.empty()) {
    throw InvalidInput(what + " is a directory (its name ends in '/') but is given " + std::to_string(bytes.size()) + " bytes");
  }

  const std::string nameZ(name);
  zip_int64_t index = -1;
  if (directory) {
    index = zip_dir_add(archive_, nameZ.c_str(), ZIP_FL_ENC_UTF_8);
  } else {
    // A deque never moves its elements, so the pointer libzip keeps stays valid until close.
    const std::string& kept = bytes_.emplace_back(std::move(bytes));
    zip_source_t* source = zip_source_buffer(archive_, kept.data(), kept.size(), 0);
    if (source != nullptr) {
      index = zip_file_add(archive_, nameZ.c_str(), source, ZIP_FL_ENC_UTF_8);
      if (index < 0) zip_source_free(source);
    }
  }
  if (index < 0) throw FileError(what + " cannot be added: " + zip_strerror(archive_));

  // 1980-01-01 00:00 in MS-DOS form (date: years since 1980 << 9 | month << 5 | day), the
  // earliest a zip can hold: the same entries give the same bytes, in any time zone.
  const zip_uint16_t dosTime = 0, dosDate = (0 << 9) | (1 << 5) | 1;
  const bool deflate = compress && !directory;
  if (zip_file_set_dostime(archive_, zip_uint64_t(index), dosTime, dosDate, 0) < 0 ||
      zip_set_file_compression(archive_, zip_uint64_t(index), deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE,
                               deflate ? zip_uint32_t(level) : 0) < 0) {
    throw FileError(what + " cannot be added: " + zip_strerror(archive_));
  }
  names_.emplace(name);
}

void ZipWriter::close() {
  const std::string where = file_.string();
  if (archive_ == nullptr) throw InvalidInput(where + ": the archive is already closed");
  if (names_.empty()) {
    // libzip writes no file for an archive without entries (and deletes one there): write the
    // 22-byte end of central directory record that is a valid empty archive.
    zip_discard(archive_);
    archive_ = nullptr;
    std::ofstream out(file_, std::ios::binary | std::ios::trunc);
    const char empty[22] = {'P', 'K', 5, 6};
    if (!out.write(empty, sizeof empty) || !out.flush()) throw FileError(where + ": cannot write the archive");
    return;
  }
  if (zip_close(archive_) < 0) {
    const std::string words = zip_strerror(archive_);
    zip_discard(archive_);  // a failed zip_close leaves the archive open
    archive_ = nullptr;
    throw FileError(where + ": cannot write the archive: " + words);
  }
  archive_ = nullptr;
  bytes_.clear();
}

}  // namespace sartor::core
