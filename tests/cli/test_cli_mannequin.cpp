// sartor-cli mannequin: the body fitted to a measurement file, written, with the achieved
// values next to the requested ones; and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "sartor/geom/mesh_io.hpp"

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::testFolder;

namespace {

// `mannequin --sex female --json` fitted to the request `measurements` (the JSON that measure
// prints), written under `name`: the run, its exit code asserted 0 by the caller.
CliRun fitWoman(const std::string& name, const std::string& measurements) {
  const fs::path request = testFolder() / (name + ".json");
  std::ofstream(request) << R"({"measurements": )" << measurements << "}";
  return cli("mannequin --sex female --measurements " + request.string() + " -o " + (testFolder() / (name + ".ply")).string() + " --json");
}

}  // namespace

TEST(CliMannequin, FitsARequestGivenAsMeasureJsonAndWritesTheBody) {
  const fs::path request = testFolder() / "request.json";
  std::ofstream(request) << R"({"measurements": {"stature": {"value_mm": 1700}, "waist_girth": {"value_mm": 800},
                                                  "hip_girth": {"value_mm": 1040}}})";
  const fs::path out = testFolder() / "customer.ply";
  const CliRun r = cli("mannequin --sex female --measurements " + request.string() + " -o " + out.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_TRUE(json["converged"].get<bool>());
  for (const auto& [key, asked] : std::map<std::string, double>{{"stature", 1700}, {"waist_girth", 800}, {"hip_girth", 1040}}) {
    EXPECT_EQ(json["measurements"][key]["requested_mm"].get<double>(), asked) << key;
    EXPECT_NEAR(json["measurements"][key]["value_mm"].get<double>(), asked, key == "stature" ? 3.0 : 2.0) << key;
  }
  // The file is the body that was measured: read back, it stands 1700 mm tall.
  const sartor::geom::TriangleMesh body = sartor::geom::readMesh(out).mesh;
  EXPECT_NEAR(sartor::geom::boundingBox(body).sizes().y(), 1700.0, 0.5);
  EXPECT_EQ(json["triangles"].get<long>(), static_cast<long>(body.nFaces()));
}

TEST(CliMannequin, ReadsASeamlyFileThatMeasureWrote) {
  // The default man, measured and written as .vit, then asked for again: the same body back.
  const fs::path first = testFolder() / "first.ply", vit = testFolder() / "man.vit", second = testFolder() / "second.glb";
  ASSERT_EQ(cli("mannequin --sex male -o " + first.string()).exitCode, 0);
  const CliRun measured = cli("measure " + first.string() + " --format vit -o " + vit.string());
  ASSERT_EQ(measured.exitCode, 0) << measured.err;
  const CliRun r = cli("mannequin --sex male --measurements " + vit.string() + " -o " + second.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_TRUE(json["converged"].get<bool>()) << r.out;
  EXPECT_NEAR(json["measurements"]["waist_girth"]["value_mm"].get<double>(), json["measurements"]["waist_girth"]["requested_mm"].get<double>(), 2.0);
  EXPECT_TRUE(fs::exists(second));
}

TEST(CliMannequin, RefusesUnknownKeysAndImpossibleValuesNamingThem) {
  const fs::path request = testFolder() / "bad.json";
  std::ofstream(request) << R"({"measurements": {"waist_size": {"value_mm": 800}}})";
  const CliRun unknown = cli("mannequin --measurements " + request.string() + " -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(unknown.err.find("waist_size"), std::string::npos) << unknown.err;
  std::ofstream(request) << R"({"measurements": {"waist_girth": {"value_mm": 8}}})";
  const CliRun tiny = cli("mannequin --measurements " + request.string() + " -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(tiny.exitCode, 1);
  EXPECT_NE(tiny.err.find("waist_girth"), std::string::npos) << tiny.err;
  std::ofstream(request) << R"({"measurements": {"waist_height": {"value_mm": 700}, "hip_height": {"value_mm": 900}}})";
  const CliRun order = cli("mannequin --measurements " + request.string() + " -o " + (testFolder() / "x.ply").string());
  EXPECT_EQ(order.exitCode, 1);
  EXPECT_NE(order.err.find("out of order"), std::string::npos) << order.err;
  EXPECT_FALSE(fs::exists(testFolder() / "x.ply"));  // nothing written for a refused request
  EXPECT_EQ(cli("mannequin --sex other -o x.ply").exitCode, 2);
  EXPECT_EQ(cli("mannequin").exitCode, 2);  // no -o
}

TEST(CliMannequin, TheNeckBaseGirthIsFitted) {
  // Round the tilted base of the neck, over the cervicale, the side neck points and the front
  // neck point: the mannequin's neck base is such a loop, and its girth is fitted like the others.
  const CliRun r = fitWoman("neck_base", R"({"stature": {"value_mm": 1650}, "waist_girth": {"value_mm": 760}, "neck_base_girth": {"value_mm": 380}})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const auto& neckBase = json["measurements"]["neck_base_girth"];
  EXPECT_FALSE(neckBase.contains("not_measured")) << r.out;
  EXPECT_TRUE(neckBase["fitted"].get<bool>());
  EXPECT_NEAR(neckBase["value_mm"].get<double>(), 380.0, 2.0);
  EXPECT_TRUE(json["converged"].get<bool>());
  EXPECT_NEAR(json["measurements"]["waist_girth"]["value_mm"].get<double>(), 760.0, 2.0);
}

TEST(CliMannequin, AnAcrossWidthOutOfReachIsReportedWithTheReason) {
  // An across back far narrower than the standard woman's shoulders leave room for.
  const CliRun r = fitWoman("narrow_back", R"({"stature": {"value_mm": 1626}, "shoulder_width": {"value_mm": 366}, "across_back_width": {"value_mm": 210}})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_FALSE(json["converged"].get<bool>());
  const auto& back = json["measurements"]["across_back_width"];
  ASSERT_TRUE(back.contains("unreachable")) << r.out;
  EXPECT_NE(back["unreachable"].get<std::string>().find("armpit folds"), std::string::npos);
  EXPECT_GT(back["value_mm"].get<double>(), 220.0);
  EXPECT_NE(r.err.find("across_back_width is out of the mannequin's reach"), std::string::npos) << r.err;
  EXPECT_NEAR(json["measurements"]["shoulder_width"]["value_mm"].get<double>(), 366.0, 3.0);
}

TEST(CliMannequin, AFitThatStopsEarlyWritesTheBestBodyAndSaysWhy) {
  // A bust-point breadth no woman's bust can be widened to: a later step's body cannot be
  // built, and the best one before it is written, with a warning and "stopped" in the JSON.
  const CliRun r = fitWoman("wide_bust", R"({"bust_point_to_bust_point": {"value_mm": 260}})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_FALSE(json["converged"].get<bool>());
  ASSERT_TRUE(json["stopped"].is_string()) << r.out;
  EXPECT_NE(json["stopped"].get<std::string>().find("can be built"), std::string::npos);
  EXPECT_NE(r.err.find("the fit stopped early"), std::string::npos) << r.err;
  EXPECT_GT(fs::file_size(testFolder() / "wide_bust.ply"), 100000u);
  EXPECT_GT(json["measurements"]["bust_point_to_bust_point"]["value_mm"].get<double>(), 150.0);
}
