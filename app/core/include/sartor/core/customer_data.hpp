#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sartor/core/project.hpp"

namespace sartor::core {

/// Everything the project holds of one customer, in one folder (what a customer may ask to
/// see or take away): customer.json (the customer and each object of theirs as project.json
/// has them), beside it each object's files (objects/<id>/: bodies as PLY, captures' session
/// and frames, calibration files) and each measurement set as CSV. `folder` is created; it
/// must be empty or new, nothing is overwritten. Returns the files written. Throws
/// sartor::InvalidInput for an id that is not a customer, sartor::FileError for a folder that
/// cannot be written or is not empty.
std::vector<std::filesystem::path> exportCustomerData(const Project& project, const std::string& customer, const std::filesystem::path& folder);

}  // namespace sartor::core
