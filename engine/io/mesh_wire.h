#pragma once
// MeshData as plain arrays in one byte string: what an isolated importer (a child process)
// sends back to its parent. The decoder trusts nothing: every count is checked against the
// bytes that are there, and every index against the vertex count.
#include <optional>
#include <string>

#include "engine/io/mesh_data.h"

namespace avt {

// The child's answer: a mesh, or the InputError it raised (file, field, reason).
struct MeshImportReply {
  std::optional<MeshData> mesh;
  std::string error_file;
  std::string error_field;
  std::string error_reason;
};

std::string encode_mesh(const MeshData& mesh);
std::string encode_import_error(const std::string& file, const std::string& field, const std::string& reason);

// std::nullopt when the bytes are not a whole, consistent reply.
std::optional<MeshImportReply> decode_mesh_reply(const std::string& bytes);

}  // namespace avt
