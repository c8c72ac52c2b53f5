#include "engine/io/mesh_wire.h"

#include <cstdint>
#include <cstring>

namespace avt {

namespace {

constexpr char kMeshTag = 'M';
constexpr char kErrorTag = 'E';
constexpr char kMagic[4] = {'A', 'V', 'T', '1'};

// Appends raw bytes; counts go first so the reader can check them before allocating.
class Writer {
 public:
  void bytes(const void* data, std::size_t size) { out_.append(static_cast<const char*>(data), size); }
  void count(std::uint64_t n) { bytes(&n, sizeof n); }
  void text(const std::string& s) {
    count(s.size());
    bytes(s.data(), s.size());
  }
  template <class T>
  void array(const std::vector<T>& v) {
    count(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  bool bytes(void* data, std::size_t size) {
    if (size > in_.size() - at_) return false;
    if (size) std::memcpy(data, in_.data() + at_, size);
    at_ += size;
    return true;
  }
  bool count(std::uint64_t& n) { return bytes(&n, sizeof n); }
  bool text(std::string& s) {
    std::uint64_t n = 0;
    if (!count(n) || n > in_.size() - at_) return false;
    s.assign(in_.data() + at_, n);
    at_ += n;
    return true;
  }
  template <class T>
  bool array(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!count(n) || n > (in_.size() - at_) / sizeof(T)) return false;
    v.resize(n);
    return bytes(v.data(), n * sizeof(T));
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

// Every per-vertex array has one entry per position, and every index names a vertex.
bool consistent(const MeshData& m) {
  const std::size_t n = m.positions.size();
  if (m.normals.size() != n || m.uvs.size() != n || m.colors.size() != n) return false;
  if (!m.specular.empty() && m.specular.size() != n) return false;
  if (m.indices.size() % 3 != 0) return false;
  for (std::uint32_t i : m.indices)
    if (i >= n) return false;
  return true;
}

}  // namespace

std::string encode_mesh(const MeshData& mesh) {
  Writer w;
  w.bytes(kMagic, sizeof kMagic);
  w.bytes(&kMeshTag, 1);
  w.text(mesh.source);
  w.array(mesh.positions);
  w.array(mesh.normals);
  w.array(mesh.uvs);
  w.array(mesh.colors);
  w.array(mesh.specular);
  w.array(mesh.indices);
  const Image8u3 texture = mesh.texture.is_packed() ? mesh.texture : mesh.texture.clone();
  w.count(static_cast<std::uint64_t>(texture.height_px()));
  w.count(static_cast<std::uint64_t>(texture.width_px()));
  w.bytes(texture.data(), texture.value_count());
  w.count(mesh.warnings.size());
  for (const std::string& warning : mesh.warnings) w.text(warning);
  return w.take();
}

std::string encode_import_error(const std::string& file, const std::string& field, const std::string& reason) {
  Writer w;
  w.bytes(kMagic, sizeof kMagic);
  w.bytes(&kErrorTag, 1);
  w.text(file);
  w.text(field);
  w.text(reason);
  return w.take();
}

std::optional<MeshImportReply> decode_mesh_reply(const std::string& bytes) {
  Reader r(bytes);
  char magic[4] = {};
  char tag = 0;
  if (!r.bytes(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0 || !r.bytes(&tag, 1))
    return std::nullopt;
  MeshImportReply reply;
  if (tag == kErrorTag) {
    if (!r.text(reply.error_file) || !r.text(reply.error_field) || !r.text(reply.error_reason) || !r.done())
      return std::nullopt;
    return reply;
  }
  if (tag != kMeshTag) return std::nullopt;
  MeshData m;
  if (!r.text(m.source) || !r.array(m.positions) || !r.array(m.normals) || !r.array(m.uvs) ||
      !r.array(m.colors) || !r.array(m.specular) || !r.array(m.indices) || !consistent(m))
    return std::nullopt;
  // The texture: rows x cols RGB bytes, or 0 x 0 for none.
  std::uint64_t rows = 0, cols = 0;
  if (!r.count(rows) || !r.count(cols) || rows > 1u << 16 || cols > 1u << 16) return std::nullopt;
  if (rows && cols) {
    m.texture.create(static_cast<int>(cols), static_cast<int>(rows));
    if (!r.bytes(m.texture.data(), rows * cols * 3)) return std::nullopt;
  } else if (rows || cols) {
    return std::nullopt;
  }
  std::uint64_t warnings = 0;
  if (!r.count(warnings) || warnings > bytes.size()) return std::nullopt;
  m.warnings.resize(warnings);
  for (std::string& warning : m.warnings)
    if (!r.text(warning)) return std::nullopt;
  if (!r.done()) return std::nullopt;
  reply.mesh = std::move(m);
  return reply;
}

}  // namespace avt
