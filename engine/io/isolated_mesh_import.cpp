#include "engine/io/isolated_mesh_import.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>

#include "engine/io/input_error.h"
#include "engine/io/mesh_loader.h"
#include "engine/io/mesh_wire.h"

// AddressSanitizer reserves terabytes of address space, so an address-space limit would stop
// the child before it starts; under it, the parent's resident-memory watch is the only bound.
#if defined(__SANITIZE_ADDRESS__)
#define AVT_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AVT_ADDRESS_SANITIZER 1
#endif
#endif

// A sanitizer runtime, when one is linked, calls this function's callback as the process dies
// (libFuzzer writes its crash file there); weak, so a plain build does not need it.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace avt {

namespace {

constexpr int kExitOverMemory = 86;       // the child's operator new failed
constexpr int kExitOverOutput = 87;       // the child's reply would pass the output bound
constexpr auto kWatchPeriod = std::chrono::milliseconds(20);  // how often the parent checks RSS
constexpr double kMb = 1024.0 * 1024.0;

// 2048 -> "2048 MB", 0.5 -> "0.5 s": the limits as the user wrote them.
std::string number_text(double value, const char* unit) {
  std::ostringstream text;
  text << value << ' ' << unit;
  return text.str();
}
std::string mb_text(double mb) { return number_text(mb, "MB"); }
std::string s_text(double s) { return number_text(s, "s"); }

// Bytes of address space this process maps now (/proc/self/statm, first field).
[[maybe_unused]] double mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0;
  statm >> pages;
  return pages * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// Resident bytes of process `pid` (/proc/PID/statm, second field; "self" for this one); 0 once
// it is gone.
double resident_bytes(const std::string& pid) {
  std::ifstream statm("/proc/" + pid + "/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void out_of_memory() { _exit(kExitOverMemory); }

// The child: bound itself, import, send the reply, and leave without running the parent's
// atexit handlers or flushing its stdio buffers.
[[noreturn]] void run_child(int fd, const std::filesystem::path& path, double scale, const std::string& field,
                            const MeshImportLimits& limits) {
  signal(SIGINT, SIG_IGN);  // a Ctrl+C is the parent's to handle; the child ends on its own
  signal(SIGTERM, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  // A crash here is the importer's, and the parent reports it: none of the parent's crash
  // handlers (a sanitizer's, a fuzzer's) may act on it as if the parent had crashed.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP}) signal(sig, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const auto cpu_s = static_cast<rlim_t>(std::ceil(limits.time_s));
  const rlimit cpu{cpu_s, cpu_s + 1};
  setrlimit(RLIMIT_CPU, &cpu);
#ifndef AVT_ADDRESS_SANITIZER
  const auto address_space = static_cast<rlim_t>(mapped_bytes() + limits.memory_mb * kMb);
  const rlimit memory{address_space, address_space};
  setrlimit(RLIMIT_AS, &memory);
#endif
  std::set_new_handler(out_of_memory);
  std::string reply;
  try {
    reply = encode_mesh(load_mesh(path, scale, field));
  } catch (const InputError& e) {
    reply = encode_import_error(e.file(), e.field(), e.reason());
  } catch (const std::exception& e) {
    reply = encode_import_error(path.string(), field, std::string("the importer failed: ") + e.what());
  }
  if (static_cast<double>(reply.size()) > limits.output_mb * kMb) _exit(kExitOverOutput);
  _exit(write_all(fd, reply) ? 0 : 1);
}

// What the parent saw when the child ended without a whole reply.
std::string failure_reason(int status, const MeshImportLimits& limits) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU) return "the importer took over " + s_text(limits.time_s) + " of CPU time";
    const char* name = sigabbrev_np(sig);
    return std::string("the importer crashed (SIG") + (name ? name : std::to_string(sig).c_str()) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOverMemory)
    return "the importer needed over " + mb_text(limits.memory_mb);
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOverOutput)
    return "the mesh is over " + mb_text(limits.output_mb);
  // Any other end without a reply is a crash too: a sanitizer, for one, exits 1 on a SIGSEGV.
  return "the importer crashed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
}

// Reads the child's reply while watching its memory, its time and the reply's size; kills it
// at the first bound it passes. Returns the reason it was killed, or "" when it finished.
// `inherited_bytes`: what the child had resident at the fork, the parent's pages it shares
// (a training's replay buffer, say); only its growth beyond them counts.
std::string collect_reply(pid_t pid, int fd, const MeshImportLimits& limits, double inherited_bytes,
                          std::string& reply) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.time_s);
  char buffer[1 << 16];
  while (true) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(kWatchPeriod.count()));
    if (ready < 0 && errno != EINTR) return std::string("cannot watch the importer: ") + std::strerror(errno);
    if (ready > 0) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n == 0) return "";
      if (n > 0) reply.append(buffer, static_cast<std::size_t>(n));
      if (n < 0 && errno != EINTR) return std::string("cannot read the importer's reply: ") + std::strerror(errno);
    }
    if (static_cast<double>(reply.size()) > limits.output_mb * kMb) return "the mesh is over " + mb_text(limits.output_mb);
    if (resident_bytes(std::to_string(pid)) - inherited_bytes > limits.memory_mb * kMb) return "the importer needed over " + mb_text(limits.memory_mb);
    if (std::chrono::steady_clock::now() > deadline) return "the importer took over " + s_text(limits.time_s);
  }
}

}  // namespace

MeshData import_mesh_isolated(const std::filesystem::path& path, double scale, const std::string& field,
                              const MeshImportLimits& limits) {
  const std::string label = path.string();
  // The cheap checks stay in process, so a missing file says so without a fork.
  if (!std::filesystem::is_regular_file(path)) throw InputError(label, field, "mesh file not found");
  const double inherited_bytes = resident_bytes("self");
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot start the mesh importer: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw std::runtime_error(std::string("cannot start the mesh importer: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(pipe_fds[0]);
    run_child(pipe_fds[1], path, scale, field, limits);
  }
  ::close(pipe_fds[1]);
  std::string reply;
  const std::string killed_for = collect_reply(pid, pipe_fds[0], limits, inherited_bytes, reply);
  ::close(pipe_fds[0]);
  if (!killed_for.empty()) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!killed_for.empty()) throw InputError(label, field, killed_for);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw InputError(label, field, failure_reason(status, limits));
  std::optional<MeshImportReply> decoded = decode_mesh_reply(reply);
  if (!decoded) throw InputError(label, field, "the importer sent a malformed reply");
  if (!decoded->mesh) throw InputError(decoded->error_file, decoded->error_field, decoded->error_reason);
  return std::move(*decoded->mesh);
}

}  // namespace avt
