// The project file's zip layer: entries come back as they went in, the same entries give the
// same bytes, and the reader refuses hostile, lying or damaged archives with a clear message.
#include <gtest/gtest.h>
#include <zip.h>

#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include "error_message.hpp"
#include "raw_zip.hpp"
#include "sartor/core/zip_archive.hpp"
#include "sartor/geom/error.hpp"

namespace fs = std::filesystem;
using sartor::FileError;
using sartor::InvalidInput;
using sartor::core::ArchiveLimits;
using sartor::core::ZipReader;
using sartor::core::ZipWriter;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeFile(const fs::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string randomBytes(std::size_t n, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::string bytes(n, '\0');
  for (auto& b : bytes) b = char(generator());
  return bytes;
}

std::string repeated(std::string_view text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

using sartor::test::messageOf;

void expectMentions(const std::string& message, std::initializer_list<std::string_view> words) {
  for (const auto word : words) EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
}

using sartor::test::put;
using sartor::test::rawZip;
using sartor::test::RawEntry;

std::uint64_t get(const std::string& bytes, std::size_t at, int nBytes) {
  std::uint64_t value = 0;
  for (int i = nBytes - 1; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(bytes[at + std::size_t(i)]);
  return value;
}

/// Where the local (PK\3\4) or central (PK\1\2) header of the entry `name` starts.
std::size_t findHeader(const std::string& zip, std::string_view signature, std::string_view name) {
  const bool local = signature == "PK\3\4";
  const std::size_t lengthAt = local ? 26 : 28, nameAt = local ? 30 : 46;
  for (std::size_t at = zip.find(signature); at != std::string::npos; at = zip.find(signature, at + 1)) {
    if (get(zip, at + lengthAt, 2) == name.size() && zip.compare(at + nameAt, name.size(), name) == 0) return at;
  }
  ADD_FAILURE() << "no header of " << name;
  return 0;
}

/// Where the entry's data starts, and how many bytes of it there are.
std::pair<std::size_t, std::size_t> entryData(const std::string& zip, std::string_view name) {
  const std::size_t local = findHeader(zip, "PK\3\4", name);
  return {local + 30 + get(zip, local + 26, 2) + get(zip, local + 28, 2), get(zip, local + 18, 4)};
}

/// Each test has a folder of its own under the system's temporary folder.
class ZipArchive : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = fs::temp_directory_path() / ("sartor_zip_" + test + "_" + std::to_string(std::random_device()()));
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(folder_, ec);
  }

  /// The round trip's entries: text, 3 MB of random bytes deflated and stored, a directory, an empty one.
  fs::path writeSample(const std::string& fileName) {
    const fs::path file = folder_ / fileName;
    ZipWriter writer(file);
    writer.add("project.json", json_);
    writer.add("assets/", "");
    writer.add("assets/random.bin", random_, true, 9);
    writer.add("frames/depth.bin", random_, false);
    writer.add("empty.txt", "");
    writer.close();
    return file;
  }

  /// An archive written by libzip itself, which takes any name.
  fs::path writeWithLibzip(const std::string& name, const std::string& data) {
    const fs::path file = folder_ / "libzip.zip";
    int code = 0;
    zip_t* archive = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    EXPECT_NE(archive, nullptr);
    zip_source_t* source = zip_source_buffer(archive, data.data(), data.size(), 0);
    EXPECT_GE(zip_file_add(archive, name.c_str(), source, ZIP_FL_ENC_GUESS), 0) << name;
    EXPECT_EQ(zip_close(archive), 0) << zip_strerror(archive);
    return file;
  }

  fs::path folder_;
  const std::string json_ = "{\"format\": \"sartor\", \"version\": 1, \"girths_mm\": [812.5, 690.0, 948.25]}";
  const std::string random_ = randomBytes(3 << 20, 42);
};

TEST_F(ZipArchive, RoundTripsTextBinaryAndEmptyEntries) {
  const ZipReader reader(writeSample("P.sartor"));
  const std::vector<std::string> names{"project.json", "assets/", "assets/random.bin", "frames/depth.bin", "empty.txt"};
  ASSERT_EQ(reader.entries().size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(reader.entries()[i].name, names[i]);
  EXPECT_EQ(reader.read("project.json"), json_);
  EXPECT_EQ(reader.read("assets/random.bin"), random_);
  EXPECT_EQ(reader.read("frames/depth.bin"), random_);
  EXPECT_EQ(reader.read("empty.txt"), "");
  EXPECT_EQ(reader.read("assets/"), "");
  EXPECT_EQ(reader.entries()[1].size, 0u);
  EXPECT_EQ(reader.entries()[2].size, random_.size());
  EXPECT_EQ(reader.entries()[3].compressedSize, random_.size());  // stored
  EXPECT_TRUE(reader.contains("frames/depth.bin"));
  EXPECT_FALSE(reader.contains("frames"));
  expectMentions(messageOf<InvalidInput>([&] { (void)reader.read("frames/missing.bin"); }), {"P.sartor", "'frames/missing.bin'"});

  ZipReader first(reader.file());
  ZipReader moved(std::move(first));
  EXPECT_EQ(moved.read("project.json"), json_);
  moved = ZipReader(reader.file());
  EXPECT_EQ(moved.read("empty.txt"), "");
}

TEST_F(ZipArchive, WritesTheSameBytesForTheSameEntriesInAnyTimeZone) {
  const char* zone = std::getenv("TZ");
  const std::optional<std::string> saved = zone ? std::optional<std::string>(zone) : std::nullopt;
  setenv("TZ", "UTC", 1), tzset();
  const std::string a = readFile(writeSample("a.sartor"));
  setenv("TZ", "Pacific/Kiritimati", 1), tzset();  // UTC+14
  const std::string b = readFile(writeSample("b.sartor"));
  saved ? setenv("TZ", saved->c_str(), 1) : unsetenv("TZ");
  tzset();
  EXPECT_TRUE(a == b) << "the two archives differ";
  EXPECT_EQ(get(a, 10, 2), 0u);     // time 00:00:00
  EXPECT_EQ(get(a, 12, 2), 0x21u);  // date 1980-01-01
}

TEST_F(ZipArchive, WritesAnEmptyArchiveThatReadsBack) {
  const fs::path file = folder_ / "empty.sartor";
  ZipWriter(file).close();
  EXPECT_EQ(fs::file_size(file), 22u);
  EXPECT_TRUE(ZipReader(file).entries().empty());
}

TEST_F(ZipArchive, ReplacesAFileOnlyWhenClosed) {
  const fs::path file = folder_ / "P.sartor";
  writeFile(file, "the previous project");
  {
    ZipWriter writer(file);
    writer.add("project.json", json_);
  }  // not closed: discarded
  EXPECT_EQ(readFile(file), "the previous project");
  {
    ZipWriter unclosed(folder_ / "new.sartor");
    unclosed.add("project.json", json_);
  }
  EXPECT_FALSE(fs::exists(folder_ / "new.sartor"));

  ZipWriter writer(file);
  writer.add("project.json", json_);
  writer.close();
  EXPECT_EQ(ZipReader(file).read("project.json"), json_);
}

TEST_F(ZipArchive, CloseNamesAFileThatCannotBeWritten) {
  const fs::path file = folder_ / "no" / "such" / "folder" / "P.sartor";
  expectMentions(messageOf<FileError>([&] {
                   ZipWriter writer(file);
                   writer.add("project.json", json_);
                   writer.close();
                 }),
                 {file.string()});
}

TEST_F(ZipArchive, ReaderRefusesUnsafeNames) {
  for (const std::string name : {"../evil.txt", "/etc/passwd", "a/../../b", "C:/x", "a\\b", "a//b", "./a", "a\x1b[2Jb"}) {
    const fs::path file = writeWithLibzip(name, "evil");
    const std::string message = messageOf<InvalidInput>([&] { ZipReader reader(file); });
    const std::string shown = name == "a\x1b[2Jb" ? "'a\\x1b[2Jb'" : "'" + name + "'";
    expectMentions(message, {file.string(), shown, "relative path"});
  }
}

TEST_F(ZipArchive, WriterRefusesWhatTheReaderWould) {
  ZipWriter writer(folder_ / "P.sartor");
  for (const std::string name : {"../evil.txt", "/etc/passwd", "a/../../b", "C:/x", "a\\b", "", "a//b", "tab\there"}) {
    EXPECT_THROW(writer.add(name, "evil"), InvalidInput) << name;
  }
  writer.add("project.json", json_);
  expectMentions(messageOf<InvalidInput>([&] { writer.add("project.json", "again"); }), {"P.sartor", "'project.json'", "twice"});
  expectMentions(messageOf<InvalidInput>([&] { writer.add("frame.png", "x", true, 10); }), {"'frame.png'", "10"});
  expectMentions(messageOf<InvalidInput>([&] { writer.add("assets/", "x"); }), {"'assets/'", "directory"});
}

TEST_F(ZipArchive, ReaderRefusesTwoEntriesOfTheSameName) {
  const fs::path file = folder_ / "twice.zip";
  writeFile(file, rawZip({{"a.txt", "one", 0, 3}, {"a.txt", "two", 0, 3}}));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }), {file.string(), "'a.txt'", "twice"});
}

TEST_F(ZipArchive, ReaderRefusesATenGigabyteDeclaredSize) {
  // The same hand-written ZIP64 archive, honest, reads back: so only the size is refused below.
  const fs::path honest = folder_ / "honest.zip";
  writeFile(honest, rawZip({{"assets/body.ply", "ply\n", 0, 4}}, true));
  EXPECT_EQ(ZipReader(honest).read("assets/body.ply"), "ply\n");

  const fs::path file = folder_ / "P.sartor";
  writeFile(file, rawZip({{"assets/body.ply", randomBytes(100, 1), 8, 10'000'000'000ull}}, true));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }),
                 {file.string(), "'assets/body.ply'", "declares 10000000000 bytes", "4294967296"});
}

TEST_F(ZipArchive, ReaderRefusesADeclaredSizeDeflateCannotReach) {
  // A 32-bit size patched in both headers (ZIP_CHECKCONS compares them) of a real archive.
  const fs::path file = folder_ / "P.sartor";
  {
    ZipWriter writer(file);
    writer.add("assets/body.ply", repeated("v 0.25 1.5 -0.125\n", 500));
    writer.close();
  }
  std::string zip = readFile(file);
  const std::size_t local = findHeader(zip, "PK\3\4", "assets/body.ply"), central = findHeader(zip, "PK\1\2", "assets/body.ply");
  zip.replace(local + 22, 4, "\xF0\xFF\xFF\xFF");
  writeFile(file, zip);
  expectMentions(messageOf<FileError>([&] { ZipReader reader(file); }), {file.string(), "damaged"});  // the headers disagree
  zip.replace(central + 24, 4, "\xF0\xFF\xFF\xFF");
  writeFile(file, zip);
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }),
                 {file.string(), "'assets/body.ply'", "declares 4294967280 bytes", "1100:1"});

  // 500 MB from 100 bytes: within the size limits, not within deflate's reach.
  writeFile(file, rawZip({{"frames/0001.png", randomBytes(100, 2), 8, 500'000'000}}));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }),
                 {"'frames/0001.png'", "500000000", "100 compressed bytes", "5000000:1"});
  // A stored entry cannot hold more than its compressed bytes either.
  writeFile(file, rawZip({{"frames/0001.png", "png", 0, 4}}));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }), {"'frames/0001.png'", "stored", "4 bytes in 3"});
}

TEST_F(ZipArchive, ReaderRefusesEncryptedAndUnsupportedEntries) {
  const fs::path file = folder_ / "P.sartor";
  writeFile(file, rawZip({{"secret.json", std::string(20, 'x'), 0, 20, 1}}));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }), {file.string(), "'secret.json'", "encrypted"});
  writeFile(file, rawZip({{"mesh.bz2", std::string(20, 'x'), 12, 100}}));
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file); }), {"'mesh.bz2'", "method 12"});
}

TEST_F(ZipArchive, ReaderRefusesMoreThanTheLimits) {
  const fs::path file = folder_ / "P.sartor";
  {
    ZipWriter writer(file);
    for (const char* name : {"a.bin", "b.bin", "c.bin", "d.bin"}) writer.add(name, randomBytes(1000, 3));
    writer.close();
  }
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file, {.maxEntries = 3}); }), {file.string(), "4 entries", "3"});
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file, {.maxTotalSize = 2500}); }),
                 {file.string(), "'c.bin'", "3000 bytes", "2500"});
  expectMentions(messageOf<InvalidInput>([&] { ZipReader reader(file, {.maxEntrySize = 500}); }),
                 {file.string(), "'a.bin'", "1000 bytes", "500"});
  EXPECT_EQ(ZipReader(file, {.maxTotalSize = 4000}).entries().size(), 4u);
}

TEST_F(ZipArchive, ReaderRefusesATruncatedArchive) {
  const std::string zip = readFile(writeSample("whole.sartor"));
  for (const std::size_t length : {zip.size() / 2, zip.size() - 10}) {
    const fs::path file = folder_ / "cut.sartor";
    writeFile(file, std::string_view(zip).substr(0, length));
    expectMentions(messageOf<FileError>([&] { ZipReader reader(file); }), {file.string()});
  }
}

TEST_F(ZipArchive, ReaderRefusesWhatIsNotAZip) {
  const fs::path text = folder_ / "notes.sartor", empty = folder_ / "empty.sartor", missing = folder_ / "missing.sartor";
  writeFile(text, repeated("A body's girths, in mm.\n", 10));
  writeFile(empty, "");
  expectMentions(messageOf<FileError>([&] { ZipReader reader(text); }), {text.string(), "not a zip"});
  expectMentions(messageOf<FileError>([&] { ZipReader reader(empty); }), {empty.string(), "empty"});
  expectMentions(messageOf<FileError>([&] { ZipReader reader(missing); }), {missing.string(), "no such file"});
  expectMentions(messageOf<FileError>([&] { ZipReader reader(folder_); }), {folder_.string(), "folder"});
}

TEST_F(ZipArchive, ReadRefusesADamagedEntry) {
  const fs::path file = writeSample("P.sartor");
  const std::string zip = readFile(file);
  for (const std::string name : {"frames/depth.bin", "assets/random.bin", "project.json"}) {
    std::string damaged = zip;
    const auto [at, n] = entryData(zip, name);
    damaged[at + n / 2] = char(damaged[at + n / 2] ^ 0x10);
    writeFile(file, damaged);
    const ZipReader reader(file);  // the headers are intact
    expectMentions(messageOf<FileError>([&] { (void)reader.read(name); }), {file.string(), "'" + name + "'", "damaged"});
    EXPECT_EQ(reader.read("empty.txt"), "");
  }
}

}  // namespace
