// Runs a command line through /bin/sh and captures exit code, stdout and stderr.
#pragma once

#include <string>

namespace sketchmimic::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CommandResult RunCommand(const std::string& command_line);

/// Path of a built executable: <build>/bin/<name>.
std::string BuiltExecutable(const std::string& name);

/// Shell-quotes one argument.
std::string Quote(const std::string& arg);

}  // namespace sketchmimic::testing
