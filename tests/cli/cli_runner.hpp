#pragma once
// Runs sartor-cli in the tests of tests/cli: its exit code, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sartor::testing {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// A folder of the running test's own: CTest runs the tests of a file in parallel.
inline std::filesystem::path testFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(SARTOR_TEST_OUTPUT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

/// `name` in the running test's folder, removed if an earlier run left it: the folder a
/// command is to write afresh.
inline std::filesystem::path emptyTestFolder(const std::string& name) {
  const std::filesystem::path dir = testFolder() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

/// Runs sartor-cli with `args` (shell words), capturing stdout and stderr.
inline CliRun cli(const std::string& args) {
  const std::filesystem::path errFile = testFolder() / "stderr.txt";
  // Killed after 4 minutes: a command that hangs fails its test and leaves nothing running.
  const std::string command = "timeout --kill-after=5 240 " + std::string(SARTOR_CLI) + " " + args + " 2>" + errFile.string();
  CliRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(errFile);
  std::stringstream s;
  s << err.rdbuf();
  run.err = s.str();
  return run;
}

}  // namespace sartor::testing
