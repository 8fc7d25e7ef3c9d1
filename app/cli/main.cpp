// sartor-cli: the workstation's operations, headless and scriptable.
// Exit codes: 0 success, 1 failure (including an unreadable input), 2 bad usage.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "sartor/geom/error.hpp"

int main(int argc, char** argv) {
  using namespace sartor::cli;
  constexpr int kFailure = 1;
  constexpr int kBadUsage = 2;

  CLI::App app{"Sartor: CAD workstation for garments and bodies (headless)", "sartor-cli"};
  app.fallthrough();  // --format and --json work after the subcommand too
  Output output;
  std::string format = "text";
  bool json = false;
  bool version = false;
  app.add_option("--format", format, "Result format on stdout")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  app.add_flag("--json", json, "Short for --format json");
  app.add_flag("--version", version, "Print the version and the versions of the libraries Sartor was built with");
  app.require_subcommand(0, 1);

  Action action;
  addDemoCommand(app, output, action);
  addMeshCommand(app, output, action);
  addSectionCommand(app, output, action);
  addMeasureCommand(app, output, action);
  addCurveCommand(app, output, action);
  addMannequinCommand(app, output, action);
  addScanCommand(app, output, action);
  addCalibrateCommand(app, output, action);
  addProjectCommand(app, output, action);
  addPatternCommand(app, output, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the error
    return code == 0 ? 0 : kBadUsage;
  }
  output.format = (json || format == "json") ? Format::Json : Format::Text;

  try {
    if (version) {
      printVersion(output);
      return 0;
    }
    if (!action) {
      std::cerr << app.help();
      return kBadUsage;
    }
    return action();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kFailure;
  }
}
