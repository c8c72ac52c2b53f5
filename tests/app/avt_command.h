#pragma once
// Runs the real `avt` binary the way a user does, for the end-to-end command tests.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace avt::testing {

// `avt ARGUMENTS` with stdout and stderr into `log`; the exit code, or -1 if it did not exit.
inline int run_avt(const std::string& arguments, const std::filesystem::path& log) {
  const std::string command = std::string(AVT_BINARY_DIR) + "/bin/avt " + arguments + " >" + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An empty folder of the system's temporary directory, removed first if a run left it.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("avt_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace avt::testing
