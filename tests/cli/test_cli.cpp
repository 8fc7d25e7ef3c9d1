// sartor-cli end to end: its conventions (exit codes, JSON on stdout, messages on stderr,
// units and axes flags with warnings that name the flag).
#include <gtest/gtest.h>

#include "cli_runner.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::emptyTestFolder;
using sartor::testing::testFolder;

namespace {


// The demo's body and sections (without its scan), made afresh in the running test's folder.
fs::path demoFolder() {
  const fs::path f = emptyTestFolder("demo");
  const CliRun r = cli("demo --no-scan -o " + f.string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return f;
}

}  // namespace

TEST(Cli, VersionListsTheLibraries) {
  const CliRun r = cli("--version");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* lib : {"VTK 9.", "Qt 5.", "OpenCV 4.", "CGAL 5.", "OpenNI2 2.", "OpenSubdiv 3."}) {
    EXPECT_NE(r.out.find(lib), std::string::npos) << lib << " missing from:\n" << r.out;
  }
  const CliRun j = cli("--version --json");
  EXPECT_EQ(j.exitCode, 0);
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_TRUE(json["libraries"].contains("OpenSubdiv"));
}

TEST(Cli, HelpSucceedsAndBadUsageExitsWithTwo) {
  EXPECT_EQ(cli("--help").exitCode, 0);
  EXPECT_EQ(cli("").exitCode, 2);
  EXPECT_EQ(cli("no-such-command").exitCode, 2);
  EXPECT_EQ(cli("mesh info").exitCode, 2);  // FILE is required
  EXPECT_EQ(cli("--format xml --version").exitCode, 2);
  const CliRun units = cli("mesh info body.off --units furlong");
  EXPECT_EQ(units.exitCode, 2);
  EXPECT_NE(units.err.find("furlong"), std::string::npos) << units.err;
  EXPECT_EQ(cli("mesh info body.off --up z --front -z").exitCode, 2);
}

TEST(Cli, AMissingInputFileFailsWithOneAndNamesIt) {
  const CliRun r = cli("mesh info /nonexistent/customer.off");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("/nonexistent/customer.off"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, DemoWritesItsOutputsAndNamesTheFolder) {
  const fs::path folder = emptyTestFolder("demo_json");
  const CliRun r = cli("demo -o " + folder.string() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(fs::path(json["folder"].get<std::string>()), fs::absolute(folder));
  for (const auto& o : json["outputs"]) EXPECT_TRUE(fs::is_regular_file(o["path"].get<std::string>()) || fs::is_directory(o["path"].get<std::string>())) << o;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << "no progress on stderr: " << r.err;
  // The demo project opens: the customer's capture workflow done but for the calibration.
  const CliRun info = cli("project info " + (folder / "demo.sartor").string() + " --json");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto project = nlohmann::json::parse(info.out);
  EXPECT_EQ(project["objects"].size(), 9u);  // customer, mannequin + 2, its bodice block, capture, reconstruction + 2
  size_t designs = 0;
  for (const auto& [id, flows] : project["workflows"].items()) {
    if (flows.contains("capture")) {
      EXPECT_EQ(flows["capture"].back()["state"], "done") << id;
    }
    // Each measurement set's design workflow: its measurements done; the mannequin's bodice drafted.
    if (flows.contains("design")) {
      EXPECT_EQ(flows["design"].front()["state"], "done") << id;
      designs += flows["design"].back()["state"] == "done" ? 10 : 1;
    }
  }
  EXPECT_EQ(designs, 11u);  // the mannequin's with its pattern, the reconstruction's without
  // The body's capture reconstructed: 24 views, about as tall as the body (its crown filled, not seen).
  EXPECT_EQ(json["scan"]["views"], 24);
  EXPECT_NEAR(json["scan"]["stature_mm"].get<double>(), json["body"]["stature_mm"].get<double>(), 10.0);
  EXPECT_TRUE(fs::is_regular_file(folder / "scan.ply"));
  EXPECT_TRUE(fs::is_regular_file(folder / "scan_sections.json"));
}

TEST(Cli, MeshInfoReportsTheBodyInMillimetres) {
  const CliRun r = cli("mesh info " + (demoFolder() / "body.glb").string() + " --format json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_NEAR(json["extent_mm"][1].get<double>(), 1626.0, 0.01);  // the mannequin's stature
  EXPECT_EQ(json["boundary_edges"].get<int>(), 0);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Cli, WrongUnitsOrAxesAreWarnedAboutWithTheLikelyFlag) {
  const std::string off = (demoFolder() / "body.off").string();
  const CliRun metres = cli("mesh info " + off + " --units m --json");
  EXPECT_EQ(metres.exitCode, 0);
  EXPECT_NE(metres.err.find("--units mm"), std::string::npos) << metres.err;
  const auto json = nlohmann::json::parse(metres.out);
  EXPECT_NEAR(json["extent_mm"][1].get<double>(), 1626.0 * 1000.0, 1.0);  // converted as told, not guessed

  const CliRun zUp = cli("mesh info " + off + " --up z --front y");
  EXPECT_EQ(zUp.exitCode, 0);
  EXPECT_NE(zUp.err.find("--up +y"), std::string::npos) << zUp.err;
}

TEST(Cli, MeshInfoReadsTheChosenObjGroupsAndReportsHoles) {
  const fs::path obj = testFolder() / "groups.obj";
  std::ofstream(obj) << "v 0 0 0\nv 1000 0 0\nv 1000 1700 0\nv 0 1700 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\n"
                        "g body\nf 1 2 3 4\ng helper\nf 5 6 7\n";
  const CliRun body = cli("mesh info " + obj.string() + " --group body --json");
  ASSERT_EQ(body.exitCode, 0) << body.err;
  const auto json = nlohmann::json::parse(body.out);
  EXPECT_EQ(json["faces"].get<int>(), 2);
  EXPECT_FALSE(json["watertight"].get<bool>());
  ASSERT_EQ(json["boundary_loop_lengths_mm"].size(), 1u);
  EXPECT_NEAR(json["boundary_loop_lengths_mm"][0].get<double>(), 2 * (1000 + 1700), 1e-9);
  const CliRun missing = cli("mesh info " + obj.string() + " --group torso");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("helper"), std::string::npos) << missing.err;
}

TEST(Cli, SectionMeasuresEveryLoopAndSelectsOne) {
  const std::string off = (demoFolder() / "body.off").string();
  const CliRun r = cli("section " + off + " --height 1000 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["loops"].size(), 3u);  // the torso and two arms
  const auto& torso = json["loops"][json["selected"].get<size_t>()];
  EXPECT_NEAR(torso["centroid"][0].get<double>(), 0.0, 1.0);
  EXPECT_EQ(torso["fit"], "interpolation");
  EXPECT_TRUE(torso["closed"].get<bool>());
  for (const char* key : {"raw_length_mm", "nurbs_length_mm", "convex_length_mm", "lsq_length_mm", "bridged_mm", "area_mm2"}) {
    EXPECT_TRUE(torso[key].is_number()) << key;
  }
  EXPECT_LE(torso["convex_length_mm"].get<double>(), torso["raw_length_mm"].get<double>() + 0.5);

  // The same plane given in centimetres with Z up, and a point near the left arm.
  const std::string glb = (demoFolder() / "body.glb").string();
  const CliRun arm = cli("section " + off + " --height 1000 --near 370,1000,0 --json");
  const auto armJson = nlohmann::json::parse(arm.out);
  EXPECT_GT(armJson["loops"][armJson["selected"].get<size_t>()]["centroid"][0].get<double>(), 300.0);
}

TEST(Cli, SectionTakesPlanesInTheFilesOwnUnitsAndAxes) {
  // The body written as a Z-up file in centimetres: a plane at 100 cm along its up axis must be
  // the plane at 1000 mm of the original.
  const fs::path folder = testFolder();
  std::ifstream in(demoFolder() / "body.off");
  std::ofstream out(folder / "zup_cm.off");
  std::string line;
  std::getline(in, line);
  out << line << '\n';
  std::getline(in, line);
  out << line << '\n';
  const int nVertices = std::stoi(line.substr(0, line.find(' ')));
  for (int i = 0; i < nVertices && std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++i;
    std::istringstream xyz(line);
    double x = 0, y = 0, z = 0;
    xyz >> x >> y >> z;
    out << x / 10 << ' ' << -z / 10 << ' ' << y / 10 << '\n';  // Y up → Z up, front +Z → front −Y
  }
  out << in.rdbuf();
  out.close();
  const CliRun mm = cli("section " + (demoFolder() / "body.off").string() + " --height 1000 --json");
  const CliRun cm = cli("section " + (folder / "zup_cm.off").string() + " --units cm --up z --front -y --height 100 --json");
  ASSERT_EQ(cm.exitCode, 0) << cm.err;
  const auto a = nlohmann::json::parse(mm.out), b = nlohmann::json::parse(cm.out);
  const double ga = a["loops"][a["selected"].get<size_t>()]["convex_length_mm"].get<double>();
  const double gb = b["loops"][b["selected"].get<size_t>()]["convex_length_mm"].get<double>();
  EXPECT_NEAR(ga, gb, 0.05);
  const CliRun tilted = cli("section " + (demoFolder() / "body.off").string() + " --plane 0,1000,0,0.2,1,0 --json");
  EXPECT_EQ(tilted.exitCode, 0) << tilted.err;
}

TEST(Cli, ASectionThatMissesTheMeshFailsAndSaysSo) {
  const CliRun r = cli("section " + (demoFolder() / "body.off").string() + " --height 5000");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("misses the mesh"), std::string::npos) << r.err;
  EXPECT_EQ(cli("section " + (demoFolder() / "body.off").string()).exitCode, 2);
  EXPECT_EQ(cli("section " + (demoFolder() / "body.off").string() + " --height 1 --plane 0,0,0,0,1,0").exitCode, 2);
}

TEST(Cli, MeasurePrintsLandmarksAndMeasurementsWithTheirMethods) {
  const fs::path body = fs::path(SARTOR_SHARED_DATA_DIR) / "garmentcode" / "bodies" / "mean_female.obj";
  if (!fs::exists(body)) GTEST_SKIP() << "public test data not available at " << body;
  const CliRun r = cli("measure " + body.string() + " --units m --format json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["units"], "mm");
  EXPECT_NEAR(json["measurements"]["stature"]["value_mm"].get<double>(), 1661.9, 0.5);
  EXPECT_EQ(json["measurements"]["waist_girth"]["method"], "girth");
  EXPECT_TRUE(json["landmarks"]["crotch"]["position"].is_array());
  EXPECT_EQ(json["measurements"]["shoulder_width"]["method"], "breadth");
  EXPECT_EQ(json["landmarks"]["acromion_right"]["position"].size(), 3u);
  for (const auto& [key, why] : json["not_measured"].items()) EXPECT_FALSE(why.get<std::string>().empty()) << key;  // each with a reason
  const CliRun csv = cli("measure " + body.string() + " --units m --format csv -o " + (testFolder() / "m.csv").string());
  ASSERT_EQ(csv.exitCode, 0) << csv.err;
  std::ifstream in(testFolder() / "m.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "key,value_mm,method,landmarks");
  const fs::path vit = testFolder() / "customer.vit";
  const CliRun written = cli("measure " + body.string() + " --units m --format vit -o " + vit.string());
  ASSERT_EQ(written.exitCode, 0) << written.err;
  std::ifstream vitIn(vit);
  std::stringstream vitText;
  vitText << vitIn.rdbuf();
  EXPECT_NE(vitText.str().find("<vit>"), std::string::npos);
  EXPECT_NE(vitText.str().find("waist_circ"), std::string::npos);
  EXPECT_EQ(cli("measure " + body.string() + " --units m --format vit").exitCode, 2);  // no -o
  const CliRun cube = cli("measure " + (demoFolder() / "body.off").string() + " --units m");
  EXPECT_EQ(cube.exitCode, 1);  // 1650 m tall: not a human stature
  EXPECT_NE(cube.err.find("stature"), std::string::npos) << cube.err;
}

TEST(Cli, MeasureRefusesMeshesThatAreNotStandingBodiesNamingWhy) {
  // A box of a body's size: no legs, no crotch, no armpits.
  const fs::path box = testFolder() / "box.obj";
  {
    std::ofstream out(box);
    for (int i = 0; i < 8; ++i) out << "v " << ((i & 1) ? 200 : -200) << ' ' << ((i & 2) ? 1700 : 0) << ' ' << ((i & 4) ? 150 : -150) << '\n';
    out << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  }
  const CliRun r = cli("measure " + box.string() + " --units mm");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("no legs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no crotch"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;

  // A standing body read with the wrong up axis lies down.
  const fs::path body = fs::path(SARTOR_SHARED_DATA_DIR) / "garmentcode" / "bodies" / "mean_female.obj";
  if (!fs::exists(body)) GTEST_SKIP() << "public test data not available at " << body;
  const CliRun lying = cli("measure " + body.string() + " --units m --up +z --front +y");
  EXPECT_EQ(lying.exitCode, 1) << lying.err;
  EXPECT_NE(lying.err.find("lying down"), std::string::npos) << lying.err;
  EXPECT_NE(lying.err.find("--up"), std::string::npos) << lying.err;
}
