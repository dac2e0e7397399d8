// Plug-in modules: the heavy third-party libraries a command may not need
// (assimp for meshes, FCL for overlap depths, Ipopt for the cross-check)
// live in shared modules loaded on first use, so that a command that needs
// none of them (`--help`, `retime`) does not load and relocate them: the
// dynamic loader was 58 % of `sketchmimic --help` (issue 25, item 6).
//
// A module is libsketchmimic_NAME.so in $SKETCHMIMIC_PLUGIN_DIR where set,
// else in the running executable's folder (the build puts them beside the
// programs). Each exports plain entry points with C linkage that take and
// fill the core's header-only types; a module uses no core function (the
// Release build links it with --no-undefined to keep it so).
#pragma once

#include <string>

#include "core/status.hpp"

namespace sketchmimic {

/// Where module `name` is looked for.
std::string PluginPath(const std::string& name);

/// The address of `symbol` in module `name`, the module loaded on first use
/// (thread-safe; it stays loaded). The error names the file and what the
/// loader said.
Expected<void*> PluginSymbol(const std::string& name, const char* symbol);

/// PluginSymbol as a function pointer of type F.
template <typename F>
Expected<F*> PluginFunction(const std::string& name, const char* symbol) {
  auto address = PluginSymbol(name, symbol);
  if (!address.ok()) return address.status();
  return reinterpret_cast<F*>(*address);
}

}  // namespace sketchmimic

/// Marks a module's entry point (modules are built with hidden visibility).
#define SKETCHMIMIC_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
