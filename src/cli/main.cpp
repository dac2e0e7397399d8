// sketchmimic: the headless command-line tool (links the core library only).
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "core/file_util.hpp"

int main(int argc, char** argv) {
  using namespace sketchmimic::cli;
  sketchmimic::InstallTemporaryFileCleanup();  // a killed write leaves no hidden temporary file
  CLI::App app{"sketchmimic: turn a timed sketch into a dynamically feasible robot trajectory"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sketchmimic 0.1.0");
  int exit_code = kExitOk;
  RegisterRobotCommands(app, exit_code);
  RegisterSolveCommand(app, exit_code);
  RegisterRetimeCommand(app, exit_code);
  RegisterCheckCommand(app, exit_code);
  RegisterMocapCommand(app, exit_code);
  RegisterValidateCommand(app, exit_code);
  RegisterSimulateCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sketchmimic: " << e.what() << " (see --help)\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "sketchmimic: out of memory (the input is too large for this machine)\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    // The core returns Status, not exceptions; this is a backstop so a bug
    // never ends in an abort without a word.
    std::cerr << "sketchmimic: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
  return exit_code;
}
