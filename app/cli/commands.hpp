#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "output.hpp"

namespace sartor::cli {

/// What a subcommand runs once the command line is parsed; returns the exit code.
using Action = std::function<int()>;

// Each adds its subcommand to `app` and sets `action` to run when it is chosen.
void addDemoCommand(CLI::App& app, const Output& output, Action& action);
void addMeshCommand(CLI::App& app, const Output& output, Action& action);
void addSectionCommand(CLI::App& app, const Output& output, Action& action);
void addMeasureCommand(CLI::App& app, const Output& output, Action& action);
void addCurveCommand(CLI::App& app, const Output& output, Action& action);
void addMannequinCommand(CLI::App& app, const Output& output, Action& action);
void addCalibrateCommand(CLI::App& app, const Output& output, Action& action);
/// `project` and its subcommands: new, add, info, export, recompute, customer-data, delete-customer.
void addProjectCommand(CLI::App& app, const Output& output, Action& action);
/// `pattern` and its subcommands: draft, export, grade.
void addPatternCommand(CLI::App& app, const Output& output, Action& action);
/// `calibrate turntable` and `calibrate stereo` under the `calibrate` subcommand.
void addCalibrateTurntableCommand(CLI::App& calibrate, const Output& output, Action& action);
void addCalibrateStereoCommand(CLI::App& calibrate, const Output& output, Action& action);
/// `scan` and its subcommands: devices, record.
void addScanCommand(CLI::App& app, const Output& output, Action& action);

/// `scan record` and `scan cloud` under the `scan` subcommand.
void addScanRecordCommand(CLI::App& scan, const Output& output, Action& action);
void addScanCloudCommand(CLI::App& scan, const Output& output, Action& action);
/// `scan reconstruct` under the `scan` subcommand.
void addScanReconstructCommand(CLI::App& scan, const Output& output, Action& action);

/// `--version`'s text and JSON.
void printVersion(const Output& output);

}  // namespace sartor::cli
