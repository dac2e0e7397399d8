// Subcommands of the `sketchmimic` command-line tool. Each Register* function
// adds its subcommand to the app and sets a callback that stores the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/status.hpp"

namespace sketchmimic::cli {

/// Exit codes of the tool.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< Solver failure, cancel, or an infeasible trajectory (check).
inline constexpr int kExitBadInput = 2;  ///< Bad input or usage.

/// Prints "sketchmimic: <message>" on one line to stderr and returns the exit
/// code for the status (2 for input problems, 1 for solver problems).
int ReportError(const Status& status);

void RegisterRobotCommands(CLI::App& app, int& exit_code);
void RegisterSolveCommands(CLI::App& app, int& exit_code);
void RegisterMocapCommand(CLI::App& app, int& exit_code);
void RegisterBenchCommands(CLI::App& app, int& exit_code);
void RegisterValidateCommand(CLI::App& app, int& exit_code);

}  // namespace sketchmimic::cli
