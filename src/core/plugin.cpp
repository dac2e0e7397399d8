#include "core/plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <mutex>

namespace sketchmimic {

namespace {

std::string ExecutableFolder() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  const std::string exe(buf, static_cast<size_t>(n));
  const size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

}  // namespace

std::string PluginPath(const std::string& name) {
  const char* dir = std::getenv("SKETCHMIMIC_PLUGIN_DIR");
  static const std::string exe_dir = ExecutableFolder();
  return (dir && *dir ? std::string(dir) : exe_dir) + "/libsketchmimic_" + name + ".so";
}

Expected<void*> PluginSymbol(const std::string& name, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;  // never closed: their code may be running
  std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[name];
  const std::string path = PluginPath(name);
  if (!handle) {
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      // dlerror names the file.
      return Status(StatusCode::kIoError, "cannot load the " + name + " plug-in: " + (why ? why : path) +
                                               " (it is built beside the programs; SKETCHMIMIC_PLUGIN_DIR can "
                                               "point elsewhere)");
    }
  }
  dlerror();
  void* address = dlsym(handle, symbol);
  if (!address) {
    const char* why = dlerror();
    return Status(StatusCode::kInternal, path + " has no " + symbol + ": " + (why ? why : "unknown error"));
  }
  return address;
}

}  // namespace sketchmimic
