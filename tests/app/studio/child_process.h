#pragma once
// Child processes for the studio's end-to-end tests: the avt binary, Xvfb and xdotool, with
// stdout/stderr captured to files and a wait with a timeout. Killed (SIGKILL) if still
// running when destroyed, so a failing test leaves nothing behind.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/app/avt_command.h"

namespace avt::testing {

// The first directory of $PATH holding `name` as an executable, or "" when none does.
inline std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

class ChildProcess {
 public:
  // env: extra variables (name, value); capture: folder for stdout.txt and stderr.txt;
  // working_dir: where the child starts (default: the test's working directory).
  ChildProcess(const std::string& program, const std::vector<std::string>& args, const std::filesystem::path& capture,
               const std::vector<std::pair<std::string, std::string>>& env = {},
               const std::filesystem::path& working_dir = {})
      : stdout_(capture / "stdout.txt"), stderr_(capture / "stderr.txt") {
    std::filesystem::create_directories(capture);
    pid_ = fork();
    if (pid_ == 0) {
      const int out = open(stdout_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(stderr_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) _exit(127);
      dup2(out, STDOUT_FILENO);
      dup2(err, STDERR_FILENO);
      for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
      if (!working_dir.empty() && chdir(working_dir.c_str()) != 0) _exit(127);
      std::vector<char*> argv{const_cast<char*>(program.c_str())};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
  }
  ~ChildProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait(10);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int number) const { kill(pid_, number); }
  bool running() {
    if (waited_) return false;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r != pid_) return r == 0;
    waited_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return false;
  }
  // Exit code (128 + signal if killed); -1 when it had to be killed after `timeout_s`.
  int wait(double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        int status = 0;
        waitpid(pid_, &status, 0);
        waited_ = true;
        return code_ = -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code_;
  }
  std::string out() const { return read_text(stdout_); }
  std::string err() const { return read_text(stderr_); }

 private:
  std::filesystem::path stdout_;
  std::filesystem::path stderr_;
  pid_t pid_ = -1;
  bool waited_ = false;
  int code_ = -1;
};

// Runs a program to completion and returns its exit code (stdout in `out` if given).
inline int run_program(const std::string& program, const std::vector<std::string>& args,
                       const std::filesystem::path& capture,
                       const std::vector<std::pair<std::string, std::string>>& env = {}, std::string* out = nullptr,
                       double timeout_s = 60) {
  ChildProcess child(program, args, capture, env);
  const int code = child.wait(timeout_s);
  if (out) *out = child.out();
  return code;
}

}  // namespace avt::testing
