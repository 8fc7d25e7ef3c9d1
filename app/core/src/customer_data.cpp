#include "sartor/core/customer_data.hpp"

#include "file_bytes.hpp"


#include "sartor/core/edits.hpp"
#include "sartor/core/measurement_report.hpp"
#include "sartor/core/project_json.hpp"
#include "sartor/geom/error.hpp"

namespace sartor::core {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& file, const std::string& bytes, std::vector<fs::path>& written) {
  writeFileBytes(file, bytes);
  written.push_back(file);
}

}  // namespace

std::vector<fs::path> exportCustomerData(const Project& project, const std::string& customer, const fs::path& folder) {
  const std::vector<std::string> ids = objectsOfCustomer(project, customer);
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_empty(folder, ec)) throw FileError(folder.string() + ": the folder is not empty; nothing was written");
  fs::create_directories(folder, ec);
  if (ec) throw FileError(folder.string() + ": cannot create the folder: " + ec.message());
  Project theirs;
  for (const std::string& id : ids) theirs.insert(project.at(id));
  std::vector<fs::path> written;
  writeFile(folder / "customer.json", projectJson(theirs).dump(2) + "\n", written);
  for (const ArchiveFile& f : projectFiles(theirs)) writeFile(folder / f.path, *f.bytes, written);
  for (const ProjectObject& o : theirs.objects()) {
    if (const Measurements* m = o.as<Measurements>()) writeFile(folder / "objects" / o.id / "measurements.csv", measurementReportCsv(*m, true), written);
  }
  return written;
}

}  // namespace sartor::core
