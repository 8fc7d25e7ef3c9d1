#include "sartor/scan/openni_runtime.hpp"

#include <OpenNI.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <regex>
#include <system_error>

#include "sartor/scan/device_error.hpp"

namespace sartor::scan {
namespace {

std::mutex gRuntimeMutex;
int gRuntimeUsers = 0;      // OpenNI2 itself is process-wide state; count who holds it.
bool gInitialised = false;  // and once initialised it stays so (see ~OpenNIRuntime)

DeviceInfo describe(const openni::DeviceInfo& info) {
  return DeviceInfo{info.getUri(), info.getVendor(), info.getName(), info.getUsbVendorId(), info.getUsbProductId()};
}

/// Links the drivers of the folders $SARTOR_OPENNI2_DRIVERS names into `drivers`, each
/// lib*.so or lib*.so.0 under a lib*.so.0 name (the only files OpenNI2 loads), leaving alone
/// a file there that is no link (the project's driver). Throws DeviceError naming the folder.
void linkConfiguredDrivers(const std::filesystem::path& drivers) {
  const char* folders = std::getenv(kOpenNIDriversVariable);
  if (folders == nullptr || *folders == '\0' || drivers.empty()) return;
  const std::regex name(R"(^(lib.+\.so)(\.0)?$)");
  std::string list(folders);
  for (std::size_t begin = 0; begin <= list.size();) {
    const std::size_t end = std::min(list.find(':', begin), list.size());
    const std::filesystem::path folder = list.substr(begin, end - begin);
    begin = end + 1;
    if (folder.empty()) continue;
    std::error_code error;
    std::filesystem::directory_iterator files(folder, error);
    if (error) {
      throw DeviceError(std::string(kOpenNIDriversVariable) + ": the OpenNI2 driver folder " + folder.string() + " cannot be read: " +
                        error.message());
    }
    for (const auto& file : files) {
      std::smatch m;
      const std::string filename = file.path().filename().string();
      if (!file.is_regular_file() || !std::regex_match(filename, m, name)) continue;
      const std::filesystem::path link = drivers / (m[1].str() + ".0");
      if (std::filesystem::exists(std::filesystem::symlink_status(link)) && !std::filesystem::is_symlink(link)) continue;
      std::filesystem::remove(link, error);
      std::filesystem::create_symlink(std::filesystem::absolute(file.path()), link, error);
      if (error) {
        throw DeviceError(std::string(kOpenNIDriversVariable) + ": the OpenNI2 driver " + file.path().string() + " cannot be linked into " +
                          drivers.string() + " (" + error.message() + "); configure the build with -DSARTOR_OPENNI2_EXTRA_DRIVERS=" +
                          folder.string() + " instead");
      }
    }
  }
}

}  // namespace

OpenNIRuntime::OpenNIRuntime() {
  const std::lock_guard lock(gRuntimeMutex);
  if (gRuntimeUsers == 0) {
    linkConfiguredDrivers(driverFolder());
    if (!gInitialised) {
      if (openni::OpenNI::initialize() != openni::STATUS_OK) {
        throw DeviceError(std::string("OpenNI2 could not be initialised: ") + openni::OpenNI::getExtendedError());
      }
      gInitialised = true;
    }
  }
  ++gRuntimeUsers;
}

// OpenNI2 is not shut down when the last user goes, but left to the end of the process:
// shutting down, the PrimeSense driver (PS1080) waits a moment for its threads and then
// cancels those that are late, and on a busy machine the cancelled thread's unwinding through
// the driver crashed the program (SIGSEGV in _Unwind_ForcedUnwind, 2 runs in 60 under load).
OpenNIRuntime::~OpenNIRuntime() {
  const std::lock_guard lock(gRuntimeMutex);
  --gRuntimeUsers;
}

bool isSyntheticUri(const std::string& uri) { return uri.rfind("synth://", 0) == 0; }

std::vector<DeviceInfo> OpenNIRuntime::enumerateDevices(bool includeSynthetic) const {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<DeviceInfo> devices;
  devices.reserve(static_cast<size_t>(list.getSize()));
  for (int i = 0; i < list.getSize(); ++i) {
    DeviceInfo d = describe(list[i]);
    if (includeSynthetic || !isSyntheticUri(d.uri)) devices.push_back(std::move(d));
  }
  return devices;
}

std::filesystem::path OpenNIRuntime::driverFolder() {
  // OpenNI2 finds its own file with dladdr and looks in OpenNI2/Drivers beside it (the
  // Repository key of /etc/openni2/OpenNI.ini would extend that; Debian's leaves it unset).
  Dl_info where{};
  if (dladdr(reinterpret_cast<void*>(&oniInitialize), &where) == 0 || where.dli_fname == nullptr) return {};
  return std::filesystem::path(where.dli_fname).parent_path() / "OpenNI2" / "Drivers";
}

std::string OpenNIRuntime::version() {
  const openni::Version v = openni::OpenNI::getVersion();
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.maintenance) + "." +
         std::to_string(v.build);
}

DeviceInfo openAndDescribe(const OpenNIRuntime& runtime, const std::string& uri) {
  std::string target = uri;
  if (target.empty()) {
    const std::vector<DeviceInfo> devices = runtime.enumerateDevices();
    if (devices.empty()) {
      throw DeviceError("no depth camera is connected (OpenNI2 " + OpenNIRuntime::version() +
                        " found no device): plug one in, or open a recording (.oni) instead");
    }
    target = devices.front().uri;
  }
  openni::Device device;
  if (device.open(target.c_str()) != openni::STATUS_OK) {
    throw DeviceError("the depth camera '" + target + "' could not be opened: " + openni::OpenNI::getExtendedError());
  }
  DeviceInfo info = describe(device.getDeviceInfo());
  device.close();
  return info;
}

}  // namespace sartor::scan
