#include "engine/io/lazy_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace avt {

namespace {

// Where the module may be, in the order tried.
std::vector<std::filesystem::path> candidate_paths(const std::string& file_name, const std::string& env_var,
                                                   const std::string& build_path) {
  if (const char* override_path = std::getenv(env_var.c_str())) return {override_path};
  std::vector<std::filesystem::path> paths;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back(exe.parent_path() / file_name);
    paths.push_back(exe.parent_path().parent_path() / "lib" / file_name);
  }
  // Beside the library this code is in: the Python package's _avt module, for one.
  Dl_info self;
  if (dladdr(reinterpret_cast<void*>(&candidate_paths), &self) && self.dli_fname)
    paths.push_back(std::filesystem::path(self.dli_fname).parent_path() / file_name);
  paths.emplace_back(build_path);
  return paths;
}

void* open_module(const std::string& file_name, const std::string& env_var, const std::string& build_path) {
  std::string tried;
  for (const std::filesystem::path& path : candidate_paths(file_name, env_var, build_path)) {
    if (!std::filesystem::exists(path)) {
      tried += "\n  " + path.string() + ": not found";
      continue;
    }
    // RTLD_LOCAL: the module's dependencies stay inside it; we reach it through its entry points.
    if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
    tried += "\n  " + path.string() + ": " + dlerror();
  }
  throw std::runtime_error("cannot open the module " + file_name + " (set " + env_var + "):" + tried);
}

}  // namespace

void* lazy_module_symbol(const std::string& file_name, const std::string& env_var, const std::string& build_path,
                         const std::string& symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;
  std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[file_name];
  if (!handle) handle = open_module(file_name, env_var, build_path);
  void* address = dlsym(handle, symbol.c_str());
  if (!address) throw std::runtime_error("the module " + file_name + " has no entry point " + symbol);
  return address;
}

}  // namespace avt
