// What the end-to-end CLI tests share: the built tool, a file's text and a
// fixture with a temporary folder and its JSON reports.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/run_command.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::testing {

inline std::string Cli() { return Quote(BuiltExecutable("sketchmimic")); }

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CliTest : public ::testing::Test {
 protected:
  TempDir dir_;
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  nlohmann::json Report(const std::string& name) const { return nlohmann::json::parse(Slurp(Path(name))); }
};

}  // namespace sketchmimic::testing
