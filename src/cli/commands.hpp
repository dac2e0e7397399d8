// Subcommands of the `sketchmimic` command-line tool. Each Register* function
// adds its subcommand to the app and sets a callback that stores the exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace sketchmimic::cli {

void RegisterRobotCommands(CLI::App& app, int& exit_code);
void RegisterSolveCommand(CLI::App& app, int& exit_code);
void RegisterRetimeCommand(CLI::App& app, int& exit_code);
void RegisterCheckCommand(CLI::App& app, int& exit_code);
void RegisterMocapCommand(CLI::App& app, int& exit_code);
void RegisterValidateCommand(CLI::App& app, int& exit_code);
void RegisterSimulateCommand(CLI::App& app, int& exit_code);

}  // namespace sketchmimic::cli
