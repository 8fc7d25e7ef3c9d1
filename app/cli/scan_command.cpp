#include <cstdio>
#include <sstream>

#include "commands.hpp"
#include "sartor/scan/openni_runtime.hpp"

namespace sartor::cli {
namespace {

std::string usbId(const scan::DeviceInfo& d) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", d.usbVendorId, d.usbProductId);
  return text;
}

int listDevices(const Output& output, bool synthetic) {
  const scan::OpenNIRuntime runtime;
  const std::vector<scan::DeviceInfo> devices = runtime.enumerateDevices(synthetic);
  std::ostringstream text;
  nlohmann::json list = nlohmann::json::array();
  if (devices.empty()) {
    text << "no depth camera is connected (OpenNI2 " << scan::OpenNIRuntime::version() << ", drivers in "
         << scan::OpenNIRuntime::driverFolder().string() << ")\n";
  }
  for (const scan::DeviceInfo& d : devices) {
    text << d.uri << "  " << d.vendor << ' ' << d.name << "  usb " << usbId(d) << (scan::isSyntheticUri(d.uri) ? "  (synthetic)" : "") << '\n';
    list.push_back({{"uri", d.uri},
                    {"vendor", d.vendor},
                    {"name", d.name},
                    {"usb_vendor_id", d.usbVendorId},
                    {"usb_product_id", d.usbProductId},
                    {"synthetic", scan::isSyntheticUri(d.uri)}});
  }
  output.result(text.str(), {{"devices", list},
                             {"openni2", scan::OpenNIRuntime::version()},
                             {"driver_folder", scan::OpenNIRuntime::driverFolder().string()}});
  return 0;
}

}  // namespace

void addScanCommand(CLI::App& app, const Output& output, Action& action) {
  auto* scan = app.add_subcommand("scan", "Depth cameras and recordings");
  scan->require_subcommand(1);
  auto* devices = scan->add_subcommand("devices", "List the depth cameras OpenNI2 sees (none is an empty list, not an error)");
  auto synthetic = std::make_shared<bool>(false);
  devices->add_flag("--synthetic", *synthetic, "List the synthetic sensor's OpenNI2 device (synth://0) too");
  devices->callback([&output, &action, synthetic] {
    action = [&output, synthetic] { return listDevices(output, *synthetic); };
  });
  addScanRecordCommand(*scan, output, action);
  addScanCloudCommand(*scan, output, action);
  addScanReconstructCommand(*scan, output, action);
}

}  // namespace sartor::cli
