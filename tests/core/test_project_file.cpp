// The project file: what is saved loads back as it was, byte for byte; a save killed at any
// moment leaves the previous file whole; older files are migrated, newer minor versions keep
// what this version does not know, and hostile archives are refused with a clear message.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "error_message.hpp"
#include "raw_zip.hpp"
#include "sample_project.hpp"
#include "sartor/core/project_file.hpp"
#include "sartor/core/project_json.hpp"
#include "sartor/core/zip_archive.hpp"
#include "sartor/geom/error.hpp"

namespace fs = std::filesystem;
using namespace sartor;
using namespace sartor::core;
using sartor::test::messageOf;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeFile(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

// A project file of these entries, written with the project's own zip writer.
void writeArchive(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& entries) {
  ZipWriter zip(file);
  for (const auto& [name, bytes] : entries) zip.add(name, bytes);
  zip.close();
}

// `file`: the project file `good` with its project.json replaced by `json`, and `extra` entries.
void rewrite(const fs::path& good, const fs::path& file, const nlohmann::json& json, std::vector<std::pair<std::string, std::string>> extra = {}) {
  const ZipReader r(good);
  extra.insert(extra.begin(), {"project.json", json.dump()});
  for (const ZipEntry& e : r.entries()) {
    if (e.name != "project.json") extra.emplace_back(e.name, r.read(e.name));
  }
  writeArchive(file, extra);
}

class ProjectFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = test::freshFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    test::buildSampleProject(project_, stack_, folder_);
  }
  fs::path folder_;
  Project project_;
  UndoStack stack_{project_};
};

TEST_F(ProjectFile, SaveLoadSaveGivesTheSameProjectJsonAndTheSameFile) {
  const fs::path first = folder_ / "P.sartor", second = folder_ / "Q.sartor";
  saveProject(project_, first);
  const Project loaded = loadProject(first);
  EXPECT_TRUE(loaded == project_) << "the loaded document differs from the saved one";
  saveProject(loaded, second);
  const std::string a = ZipReader(first).read("project.json"), b = ZipReader(second).read("project.json");
  EXPECT_EQ(a, b);
  // The archive too: entries in the same order, fixed times, the same deflate.
  EXPECT_EQ(readFile(first), readFile(second));
  // The meshes and frames came back bit for bit.
  const Body& body = *loaded.ofKind(ObjectKind::Body).back()->as<Body>();
  const Body& original = *project_.ofKind(ObjectKind::Body).back()->as<Body>();
  EXPECT_EQ(body.mesh->vertices, original.mesh->vertices);
  EXPECT_EQ(body.mesh->faces, original.mesh->faces);
  std::printf("project file of %zu objects: %zu bytes, project.json %zu bytes\n", loaded.objects().size(),
              static_cast<size_t>(fs::file_size(first)), a.size());
}

TEST_F(ProjectFile, ASaveKeepsThePreviousVersionAsTheBackup) {
  const fs::path file = folder_ / "P.sartor";
  saveProject(project_, file);
  EXPECT_FALSE(fs::exists(backupPathOf(file)));
  const std::string before = readFile(file);
  stack_.push(renameObject(project_, project_.objects().front().id, "Ann Example-Smith"));
  const SaveReport r = saveProject(project_, file);
  EXPECT_TRUE(r.backupKept);
  EXPECT_EQ(readFile(backupPathOf(file)), before);
  EXPECT_EQ(loadProject(file).objects().front().name, "Ann Example-Smith");
}

// A child process saves a large project over and over; it is killed at a moment that moves
// through the save. Every time, the file there is whole and loads: the old version or the new.
TEST_F(ProjectFile, ASaveKilledAtAnyMomentLeavesTheFileLoadable) {
  const fs::path file = folder_ / "P.sartor";
  saveProject(project_, file);
  const size_t before = project_.objects().size();
  // A large body makes each save take long enough to be killed inside.
  stack_.push(importBody(project_, test::mannequinFile(folder_), {}));
  const auto start = std::chrono::steady_clock::now();
  saveProject(project_, folder_ / "timing.sartor");
  const double saveMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  int old = 0, fresh = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (;;) saveProject(project_, file);  // killed in here
    }
    const double delay = saveMs * (0.5 + 0.37 * round);  // through several saves' phases
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(delay));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    const Project loaded = loadProject(file);  // throws if the file were damaged
    (loaded.objects().size() == before ? old : fresh)++;
    EXPECT_TRUE(loaded.objects().size() == before || loaded.objects().size() == before + 3);
  }
  std::printf("save of %zu objects: %.0f ms; killed 12 times: %d times the previous version was there, %d times the new one\n",
              project_.objects().size(), saveMs, old, fresh);
  // Temporary files of killed saves are left beside it, never in its place; a later save
  // removes those old enough not to be another program's save in progress.
  int left = 0;
  for (const auto& e : fs::directory_iterator(folder_)) {
    if (e.path().filename().string().starts_with(".P.tmp")) {
      ++left;
      fs::last_write_time(e.path(), fs::file_time_type::clock::now() - std::chrono::hours(1));
    }
  }
  saveProject(project_, file);
  int after = 0;
  for (const auto& e : fs::directory_iterator(folder_)) after += e.path().filename().string().starts_with(".P.tmp");
  std::printf("temporaries left by the killed saves: %d, after the next save: %d\n", left, after);
  EXPECT_EQ(after, 0);
}

TEST_F(ProjectFile, AHostileArchiveIsRefusedWithAClearMessage) {
  const fs::path good = folder_ / "P.sartor";
  saveProject(project_, good);
  const std::string json = ZipReader(good).read("project.json");

  // Path traversal.
  const fs::path traversal = folder_ / "traversal.sartor";
  writeFile(traversal, test::rawZip({{"project.json", json, 0, json.size()}, {"../../evil.sh", "rm -rf ~", 0, 8}}));
  const std::string m1 = messageOf<InvalidInput>([&] { (void)loadProject(traversal); });
  EXPECT_NE(m1.find("'../../evil.sh'"), std::string::npos) << m1;
  EXPECT_NE(m1.find(traversal.string()), std::string::npos) << m1;

  // A declared size of 10 GB (ZIP64), refused before anything is allocated.
  const fs::path bomb = folder_ / "bomb.sartor";
  writeFile(bomb, test::rawZip({{"project.json", json, 0, json.size()}, {"objects/body-9/mesh.ply", std::string(100, 'x'), 8, 10'000'000'000ull}}, true));
  const std::string m2 = messageOf<InvalidInput>([&] { (void)loadProject(bomb); });
  EXPECT_NE(m2.find("10000000000"), std::string::npos) << m2;

  // Truncated.
  const std::string bytes = readFile(good);
  const fs::path truncated = folder_ / "truncated.sartor";
  writeFile(truncated, bytes.substr(0, bytes.size() / 2));
  const std::string m3 = messageOf<FileError>([&] { (void)loadProject(truncated); });
  EXPECT_NE(m3.find(truncated.string()), std::string::npos) << m3;

  // A newer major schema version: both versions named.
  nlohmann::json newer = nlohmann::json::parse(json);
  newer["schema_version"] = "2.0";
  const fs::path major = folder_ / "major.sartor";
  writeArchive(major, {{"project.json", newer.dump()}});
  const std::string m4 = messageOf<InvalidInput>([&] { (void)loadProject(major); });
  EXPECT_NE(m4.find("2.0"), std::string::npos) << m4;
  EXPECT_NE(m4.find(std::to_string(kSchemaMajor) + "." + std::to_string(kSchemaMinor)), std::string::npos) << m4;

  // A mesh that project.json names but the archive does not have; a zip that is no project;
  // JSON that is not; an object id that would lead out of its folder.
  const fs::path missing = folder_ / "missing.sartor";
  writeArchive(missing, {{"project.json", json}});
  EXPECT_NE(messageOf<InvalidInput>([&] { (void)loadProject(missing); }).find("which the archive does not have"), std::string::npos);
  const fs::path other = folder_ / "other.sartor";
  writeArchive(other, {{"readme.txt", "hello"}});
  EXPECT_NE(messageOf<InvalidInput>([&] { (void)loadProject(other); }).find("no project.json"), std::string::npos);
  const fs::path broken = folder_ / "broken.sartor";
  writeArchive(broken, {{"project.json", "{\"format\": \"sartor-project\", "}});
  EXPECT_NE(messageOf<InvalidInput>([&] { (void)loadProject(broken); }).find("not valid JSON"), std::string::npos);
  nlohmann::json escape = nlohmann::json::parse(json);
  escape["objects"][0]["id"] = "../../x";
  const fs::path id = folder_ / "id.sartor";
  writeArchive(id, {{"project.json", escape.dump()}});
  EXPECT_NE(messageOf<InvalidInput>([&] { (void)loadProject(id); }).find("not a plain name"), std::string::npos);
  // A count in project.json that its mesh does not have.
  nlohmann::json lying = nlohmann::json::parse(json);
  for (auto& o : lying["objects"]) {
    if (o["kind"] == "body") o["body"]["faces"] = 5;
  }
  const fs::path counts = folder_ / "counts.sartor";
  rewrite(good, counts, lying);
  EXPECT_NE(messageOf<InvalidInput>([&] { (void)loadProject(counts); }).find("5 faces"), std::string::npos);
}

TEST_F(ProjectFile, AnOlderVersionIsMigratedStepByStep) {
  const fs::path good = folder_ / "P.sartor";
  saveProject(project_, good);
  // As version 1.0 wrote it: customers had no consent record.
  nlohmann::json old = nlohmann::json::parse(ZipReader(good).read("project.json"));
  old["schema_version"] = "1.0";
  for (auto& o : old["objects"]) {
    if (o["kind"] == "customer") o["customer"].erase("consent");
  }
  const fs::path file = folder_ / "old.sartor";
  rewrite(good, file, old);
  const Project migrated = loadProject(file);
  const ProjectObject& customer = *migrated.ofKind(ObjectKind::Customer).front();
  EXPECT_FALSE(customer.as<Customer>()->consent.has_value());
  EXPECT_EQ(migrated.objects().size(), project_.objects().size());
  // Saved, it is of the current version.
  saveProject(migrated, folder_ / "new.sartor");
  EXPECT_EQ(nlohmann::json::parse(ZipReader(folder_ / "new.sartor").read("project.json"))["schema_version"],
            std::to_string(kSchemaMajor) + "." + std::to_string(kSchemaMinor));
}

TEST_F(ProjectFile, ANewerMinorVersionKeepsWhatThisVersionDoesNotKnow) {
  const fs::path good = folder_ / "P.sartor";
  saveProject(project_, good);
  nlohmann::json newer = nlohmann::json::parse(ZipReader(good).read("project.json"));
  newer["schema_version"] = std::to_string(kSchemaMajor) + "." + std::to_string(kSchemaMinor + 6);
  newer["workspace"] = {{"layout", "three views"}};
  newer["objects"][0]["colour"] = "#c04000";
  for (auto& o : newer["objects"]) {
    if (o["kind"] == "body") o["body"]["posture"] = "A-pose";
  }
  const fs::path file = folder_ / "newer.sartor";
  rewrite(good, file, newer, {{"thumbnails/front.png", "PNG bytes"}});
  Project loaded = loadProject(file);
  UndoStack stack(loaded);
  stack.push(renameObject(loaded, loaded.objects().back().id, "renamed"));
  saveProject(loaded, folder_ / "again.sartor");
  const ZipReader again(folder_ / "again.sartor");
  const nlohmann::json saved = nlohmann::json::parse(again.read("project.json"));
  EXPECT_EQ(saved["schema_version"], newer["schema_version"]);
  EXPECT_EQ(saved["workspace"], newer["workspace"]);
  EXPECT_EQ(saved["objects"][0]["colour"], "#c04000");
  bool posture = false;
  for (const auto& o : saved["objects"]) posture = posture || (o["kind"] == "body" && o["body"].value("posture", "") == "A-pose");
  EXPECT_TRUE(posture);
  EXPECT_EQ(again.read("thumbnails/front.png"), "PNG bytes");
  EXPECT_EQ(saved["objects"].back()["name"], "renamed");
}

// project.json as saved follows the published schema (resources/project.schema.json),
// checked by Python's jsonschema where it is installed.
TEST_F(ProjectFile, ProjectJsonFollowsThePublishedSchema) {
  if (std::system("python3 -c 'import jsonschema' 2>/dev/null") != 0) GTEST_SKIP() << "python3 with jsonschema is not installed: the schema is not checked";
  const fs::path file = folder_ / "P.sartor";
  stack_.push(overrideMeasurement(project_, project_.objects().back().id, "waist_girth", 700.0));
  saveProject(project_, file);
  writeFile(folder_ / "project.json", ZipReader(file).read("project.json"));
  const fs::path schema = geom::defaultResourcesDir() / "project.schema.json";
  const std::string check = "python3 -c 'import json,sys,jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))' " +
                            (folder_ / "project.json").string() + " " + schema.string();
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
  // And the schema refuses what is not a project: a body without its mesh.
  nlohmann::json bad = nlohmann::json::parse(readFile(folder_ / "project.json"));
  for (auto& o : bad["objects"]) {
    if (o["kind"] == "body") o["body"].erase("mesh");
  }
  writeFile(folder_ / "bad.json", bad.dump());
  const std::string refuse = "python3 -c 'import json,sys,jsonschema; jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))' " +
                             (folder_ / "bad.json").string() + " " + schema.string() + " 2>/dev/null";
  EXPECT_NE(std::system(refuse.c_str()), 0);
}

}  // namespace
