// sartor-cli scan devices: the cameras OpenNI2 sees (none here: an empty list and exit 0),
// the synthetic sensor's driver only on request.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using sartor::testing::cli;
using sartor::testing::CliRun;

TEST(CliScan, DevicesListsNoCameraWhereNoneIsConnected) {
  const CliRun text = cli("scan devices");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  const CliRun json = cli("scan devices --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_TRUE(j["devices"].is_array());
  for (const auto& d : j["devices"]) EXPECT_FALSE(d["synthetic"].get<bool>()) << d.dump();
  EXPECT_EQ(j["openni2"].get<std::string>().rfind("2.2.", 0), 0u) << json.out;
  if (j["devices"].empty()) {
    EXPECT_NE(text.out.find("no depth camera is connected"), std::string::npos) << text.out;
  }
  EXPECT_EQ(text.out.find("synth://"), std::string::npos) << text.out;
}

TEST(CliScan, DevicesListsTheSyntheticSensorWithSynthetic) {
  const CliRun json = cli("scan devices --synthetic --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  const auto& devices = j["devices"];
  const auto synth = std::find_if(devices.begin(), devices.end(), [](const auto& d) { return d["uri"] == "synth://0"; });
  ASSERT_NE(synth, devices.end()) << json.out;
  EXPECT_EQ((*synth)["vendor"], "Sartor");
  EXPECT_EQ((*synth)["name"], "Synthetic structured-light sensor");
  EXPECT_TRUE((*synth)["synthetic"].get<bool>());
  const CliRun text = cli("scan devices --synthetic");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("synth://0  Sartor Synthetic structured-light sensor"), std::string::npos) << text.out;
  EXPECT_EQ(cli("scan").exitCode, 2);  // a subcommand is needed
  EXPECT_EQ(cli("scan devices --bogus").exitCode, 2);
}
