// OpenNI2 initialises and enumerates with whatever drivers are installed; with no camera
// plugged in, opening "the first camera" fails with a message a technician can act on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sartor/scan/device_error.hpp"
#include "sartor/scan/openni_runtime.hpp"

using namespace sartor::scan;

TEST(OpenNIRuntime, InitialisesAndEnumerates) {
  const OpenNIRuntime runtime;
  EXPECT_EQ(OpenNIRuntime::version().rfind("2.2.", 0), 0u) << OpenNIRuntime::version();
  const std::vector<DeviceInfo> devices = runtime.enumerateDevices();
  std::printf("OpenNI2 %s sees %zu device(s)\n", OpenNIRuntime::version().c_str(), devices.size());
  for (const DeviceInfo& d : devices) {
    std::printf("  %s  %s %s  %04x:%04x\n", d.uri.c_str(), d.vendor.c_str(), d.name.c_str(), d.usbVendorId, d.usbProductId);
    EXPECT_FALSE(d.uri.empty());
  }
}

TEST(OpenNIRuntime, SeveralUsersShareOneInitialisation) {
  const OpenNIRuntime first;
  { const OpenNIRuntime second; }
  EXPECT_NO_THROW((void)first.enumerateDevices());
}

TEST(OpenNIRuntime, NoCameraOrABadUriGivesAClearError) {
  const OpenNIRuntime runtime;
  if (runtime.enumerateDevices().empty()) {
    try {
      (void)openAndDescribe(runtime);
      FAIL() << "opening with no camera connected did not fail";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("no depth camera is connected"), std::string::npos) << e.what();
    }
  }
  try {
    (void)openAndDescribe(runtime, "/nonexistent/recording.oni");
    FAIL() << "a missing recording was opened";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/recording.oni"), std::string::npos) << e.what();
  }
}

TEST(OpenNIRuntime, LinksTheDriversOfTheFoldersItsVariableNames) {
  // A vendor's folder with a "driver" that is none: OpenNI2 skips what it cannot load.
  namespace fs = std::filesystem;
  const fs::path vendor = fs::path(SARTOR_TEST_OUTPUT_DIR) / "vendor-drivers";
  fs::create_directories(vendor);
  std::ofstream(vendor / "libSartorTestNotADriver.so") << "not a shared library";
  std::ofstream(vendor / "README.txt") << "not a driver by its name";
  ::setenv(kOpenNIDriversVariable, vendor.c_str(), 1);
  const fs::path link = OpenNIRuntime::driverFolder() / "libSartorTestNotADriver.so.0";
  {
    const OpenNIRuntime runtime;
    EXPECT_TRUE(fs::is_symlink(link)) << link;
    EXPECT_EQ(fs::read_symlink(link), fs::absolute(vendor / "libSartorTestNotADriver.so"));
    EXPECT_FALSE(fs::exists(OpenNIRuntime::driverFolder() / "README.txt.0"));
    EXPECT_FALSE(runtime.enumerateDevices(true).empty());  // the other drivers still load
  }
  fs::remove(link);
  ::setenv(kOpenNIDriversVariable, "/nonexistent/Drivers", 1);
  try {
    const OpenNIRuntime runtime;
    FAIL() << "a driver folder that is not there was accepted";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("SARTOR_OPENNI2_DRIVERS: the OpenNI2 driver folder /nonexistent/Drivers cannot be read"),
              std::string::npos) << e.what();
  }
  ::unsetenv(kOpenNIDriversVariable);
}
