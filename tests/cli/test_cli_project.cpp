// sartor-cli project end to end: a project built headless holds what `measure` gives for the
// same body, exports it in the three formats, refuses bad input without touching the file,
// and deletes a customer's data from the file and its backup.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "sartor/geom/mannequin.hpp"
#include "sartor/geom/mesh_io.hpp"
#include "sartor/geom/seamly_measurements.hpp"

namespace fs = std::filesystem;
using sartor::testing::cli;
using sartor::testing::CliRun;
using sartor::testing::testFolder;

namespace {

fs::path bodyFile() {
  const fs::path file = testFolder() / "body.ply";
  sartor::geom::writeMesh(file, sartor::geom::buildMannequin(sartor::geom::defaultMannequin(sartor::geom::Sex::Male)));
  return file;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CliProject, ABodyAddedToAProjectExportsWhatMeasureGives) {
  const fs::path project = testFolder() / "P.sartor";
  fs::remove(project), fs::remove(project.string() + ".bak");
  const fs::path body = bodyFile();
  ASSERT_EQ(cli("project new " + project.string()).exitCode, 0);
  EXPECT_EQ(cli("project new " + project.string()).exitCode, 1);  // never over a file
  const CliRun add = cli("project add " + project.string() + " --scan " + body.string() + " --customer Ann --consent 'capture and keep'");
  ASSERT_EQ(add.exitCode, 0) << add.err;

  const CliRun info = cli("project info " + project.string() + " --json");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto json = nlohmann::json::parse(info.out);
  ASSERT_EQ(json["objects"].size(), 4u);
  EXPECT_EQ(json["objects"][1]["kind"], "body");
  EXPECT_EQ(json["objects"][1]["customer"], json["objects"][0]["id"]);
  EXPECT_EQ(json["objects"][3]["sources"], (nlohmann::json{json["objects"][1]["id"], json["objects"][2]["id"]}));
  EXPECT_TRUE(json["stale"].empty());

  // The same numbers as `measure` of the file, in JSON, CSV and .vit.
  const CliRun measured = cli("measure " + body.string() + " --format json");
  ASSERT_EQ(measured.exitCode, 0) << measured.err;
  const auto truth = nlohmann::json::parse(measured.out)["measurements"];
  const fs::path out = testFolder() / "ann.json";
  ASSERT_EQ(cli("project export " + project.string() + " -o " + out.string()).exitCode, 0);
  const auto exported = nlohmann::json::parse(read(out))["measurements"];
  ASSERT_EQ(exported.size(), truth.size());
  for (const auto& [key, m] : truth.items()) {
    EXPECT_DOUBLE_EQ(exported[key]["value_mm"].get<double>(), m["value_mm"].get<double>()) << key;
    EXPECT_EQ(exported[key]["method"], m["method"]) << key;
  }
  const fs::path csv = testFolder() / "ann.csv", vit = testFolder() / "ann.vit";
  ASSERT_EQ(cli("project export " + project.string() + " --body body -o " + csv.string()).exitCode, 0);
  EXPECT_EQ(read(csv).substr(0, read(csv).find('\n')), "key,value_mm,method,landmarks,source");
  ASSERT_EQ(cli("project export " + project.string() + " -o " + vit.string()).exitCode, 0);
  const auto fromVit = sartor::geom::readVit(vit).set;
  for (const auto& [key, m] : truth.items()) EXPECT_NEAR(fromVit.valueMm(key).value_or(-1.0), m["value_mm"].get<double>(), 1e-9) << key;
  EXPECT_EQ(cli("project export " + project.string() + " -o " + (testFolder() / "x.txt").string()).exitCode, 2);
  EXPECT_EQ(cli("project export " + project.string() + " --body nobody -o " + out.string()).exitCode, 1);
}

TEST(CliProject, BadInputIsRefusedAndTheProjectIsUntouched) {
  const fs::path project = testFolder() / "P.sartor";
  fs::remove(project), fs::remove(project.string() + ".bak");
  ASSERT_EQ(cli("project new " + project.string()).exitCode, 0);
  const std::string before = read(project);
  // A cube is not a body.
  const fs::path cube = testFolder() / "cube.off";
  std::ofstream(cube) << "OFF\n8 12 0\n0 0 0\n400 0 0\n0 400 0\n400 400 0\n0 0 400\n400 0 400\n0 400 400\n400 400 400\n"
                         "3 0 2 1\n3 1 2 3\n3 4 5 6\n3 5 7 6\n3 0 1 4\n3 1 5 4\n3 2 6 3\n3 3 6 7\n3 0 4 2\n3 2 4 6\n3 1 3 5\n3 3 7 5\n";
  const CliRun r = cli("project add " + project.string() + " --scan " + cube.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not a human stature"), std::string::npos) << r.err;
  EXPECT_EQ(read(project), before);
  // A capture needs a customer; a file that is not a project is named.
  EXPECT_EQ(cli("project add " + project.string() + " --capture " + testFolder().string()).exitCode, 2);
  const CliRun notZip = cli("project info " + cube.string());
  EXPECT_EQ(notZip.exitCode, 1);
  EXPECT_NE(notZip.err.find(cube.string()), std::string::npos) << notZip.err;
}

TEST(CliProject, ACustomersDataIsExportedThenDeletedWithTheBackup) {
  const fs::path project = testFolder() / "P.sartor";
  fs::remove(project), fs::remove(project.string() + ".bak");
  const fs::path body = bodyFile();
  ASSERT_EQ(cli("project new " + project.string()).exitCode, 0);
  ASSERT_EQ(cli("project add " + project.string() + " --scan " + body.string() + " --customer Ann --consent scan").exitCode, 0);
  ASSERT_EQ(cli("project add " + project.string() + " --scan " + body.string() + " --customer Bea --consent scan").exitCode, 0);
  ASSERT_TRUE(fs::exists(project.string() + ".bak"));
  const fs::path folder = testFolder() / "ann";
  fs::remove_all(folder);
  const CliRun exported = cli("project customer-data " + project.string() + " --customer Ann -o " + folder.string());
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_TRUE(fs::exists(folder / "customer.json"));
  const CliRun deleted = cli("project delete-customer " + project.string() + " --customer Ann");
  ASSERT_EQ(deleted.exitCode, 0) << deleted.err;
  EXPECT_FALSE(fs::exists(project.string() + ".bak"));
  const auto json = nlohmann::json::parse(cli("project info " + project.string() + " --json").out);
  EXPECT_EQ(json["objects"].size(), 4u);  // Bea's
  EXPECT_EQ(json["objects"][0]["name"], "Bea");
}

}  // namespace
