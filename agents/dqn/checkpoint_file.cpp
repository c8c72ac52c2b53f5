#include "agents/dqn/checkpoint_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

constexpr char kMagic[] = "AVTDQN1\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ULL;
  return hash;
}

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);  // little-endian hosts only (x86-64, arm64)
}

// Reads fields in order; running past the end is a truncated file.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t end, const std::filesystem::path& path)
      : bytes_(bytes), end_(end), path_(path) {}
  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::string get_bytes(std::uint64_t n) { return std::string(take(n), n); }
  std::size_t position() const { return at_; }

 private:
  const char* take(std::uint64_t n) {
    if (n > end_ - at_) throw InputError(path_.string(), "", "truncated DQN checkpoint (a field runs past the end)");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::string& bytes_;
  std::size_t end_;
  const std::filesystem::path& path_;
  std::size_t at_ = 0;
};

}  // namespace

void write_checkpoint_file(const std::filesystem::path& path, const CheckpointFile& file) {
  std::string out(kMagic, kMagicBytes);
  const std::string header = file.header.dump();
  put<std::uint64_t>(out, header.size());
  out += header;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(file.sections.size()));
  for (const auto& [name, bytes] : file.sections) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(name.size()));
    out += name;
    put<std::uint64_t>(out, bytes.size());
    out += bytes;
  }
  put<std::uint64_t>(out, fnv1a(out));
  write_file_atomically(path, out);
}

CheckpointFile read_checkpoint_file(const std::filesystem::path& path) {
  const std::string where = path.string();
  if (std::filesystem::is_directory(path)) throw InputError(where, "", "is a folder, not a DQN checkpoint");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "", "cannot open the DQN checkpoint (missing or unreadable)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();

  // Magic first (a foreign file), then the hash over everything before it (corruption).
  if (bytes.size() < kMagicBytes + sizeof(std::uint64_t) || bytes.compare(0, kMagicBytes, kMagic) != 0)
    throw InputError(where, "", "not a DQN checkpoint (expected a file written by avt train)");
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored_hash;
  std::memcpy(&stored_hash, bytes.data() + body, sizeof stored_hash);
  if (stored_hash != fnv1a(bytes.substr(0, body)))
    throw InputError(where, "", "corrupt DQN checkpoint (checksum mismatch: truncated or altered)");

  Cursor cursor(bytes, body, path);
  cursor.get_bytes(kMagicBytes);
  CheckpointFile file;
  try {
    file.header = nlohmann::json::parse(cursor.get_bytes(cursor.get<std::uint64_t>()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, "header", std::string("malformed checkpoint header: ") + e.what());
  }
  const std::uint32_t sections = cursor.get<std::uint32_t>();
  for (std::uint32_t i = 0; i < sections; ++i) {
    std::string name = cursor.get_bytes(cursor.get<std::uint32_t>());
    file.sections[name] = cursor.get_bytes(cursor.get<std::uint64_t>());
  }
  if (cursor.position() != body) throw InputError(where, "", "corrupt DQN checkpoint (trailing bytes)");
  // A DQN file describes its "network", a recurrent TD3 file its "actor" (agents/rtd3).
  if (!file.header.is_object() || (!file.header.contains("network") && !file.header.contains("actor")))
    throw InputError(where, "header", "checkpoint header has no network description");
  return file;
}

const std::string& checkpoint_section(const CheckpointFile& file, const std::string& name,
                                      const std::filesystem::path& path) {
  const auto it = file.sections.find(name);
  if (it == file.sections.end()) throw InputError(path.string(), name, "section missing from the DQN checkpoint");
  return it->second;
}

}  // namespace avt
