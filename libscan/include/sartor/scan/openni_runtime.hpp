#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sartor::scan {

/// A depth camera OpenNI2 can open, as its drivers enumerate it.
struct DeviceInfo {
  std::string uri;
  std::string vendor;
  std::string name;
  uint16_t usbVendorId = 0;
  uint16_t usbProductId = 0;
};

/// The environment variable naming further OpenNI2 driver folders (':'-separated), e.g. the
/// Drivers folder of Orbbec's OpenNI2 package.
inline constexpr const char* kOpenNIDriversVariable = "SARTOR_OPENNI2_DRIVERS";

/// Keeps OpenNI2 initialised while alive. OpenNI2 is process-wide; several instances share one
/// initialisation, which stays until the process ends (shutting OpenNI2 down can crash in a
/// driver's thread cancellation on a busy machine; see the destructor).
/// Throws sartor::scan::DeviceError with OpenNI2's own message when initialisation fails.
///
/// OpenNI2 loads drivers from one folder only (driverFolder()), so before the
/// initialisation (and whenever no instance is alive) the drivers of the folders $SARTOR_OPENNI2_DRIVERS names are linked into it
/// (lib*.so and lib*.so.0, as lib*.so.0); the links stay until the build is configured again.
/// Throws DeviceError naming the folder when they cannot be (an installed, read-only runtime:
/// then configure with SARTOR_OPENNI2_EXTRA_DRIVERS, see cmake/SartorOpenNI2.cmake).
class OpenNIRuntime {
 public:
  OpenNIRuntime();
  ~OpenNIRuntime();
  OpenNIRuntime(const OpenNIRuntime&) = delete;
  OpenNIRuntime& operator=(const OpenNIRuntime&) = delete;

  /// The devices the loaded drivers see now: the real ones, empty when no camera is plugged
  /// in; with `includeSynthetic` also the synthetic sensor's driver's (synth://0).
  [[nodiscard]] std::vector<DeviceInfo> enumerateDevices(bool includeSynthetic = false) const;

  /// The folder the loaded OpenNI2 library takes its drivers from (the private runtime's
  /// OpenNI2/Drivers in the build tree), every lib*.so.0 there being a driver.
  [[nodiscard]] static std::filesystem::path driverFolder();

  /// The OpenNI2 runtime's version, e.g. "2.2.0.33".
  [[nodiscard]] static std::string version();
};

/// Whether a device URI is the synthetic sensor's (synth://...), not a camera.
[[nodiscard]] bool isSyntheticUri(const std::string& uri);

/// Opens a device by URI to check that it answers, or the first real device when `uri` is empty.
/// Throws DeviceError with a message a technician can act on ("no depth camera is connected",
/// OpenNI2's reason for a URI it cannot open).
DeviceInfo openAndDescribe(const OpenNIRuntime& runtime, const std::string& uri = {});

}  // namespace sartor::scan
