#pragma once
// A triangle mesh in its own frame M, as loaded from disk: one vertex buffer, one texture.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/image/image.h"

namespace avt {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;  // m, in M (after the scene's scale)
  std::vector<Eigen::Vector3f> normals;    // unit, in M
  std::vector<Eigen::Vector2f> uvs;        // texture coordinates, (0,0) bottom-left
  std::vector<Eigen::Vector3f> colors;     // linear RGB in [0,1]: material Kd tint
  std::vector<Eigen::Vector4f> specular;   // per vertex: Ks (linear RGB in [0,1]) and Ns (Phong exponent); empty: matte
  std::vector<std::uint32_t> indices;      // 3 per triangle, counter-clockwise outside
  Image8u3 texture;                        // RGB diffuse map, or empty (white)
  std::string source;                      // file it came from, for messages
  std::vector<std::string> warnings;       // what was read with a fallback (a missing texture)

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace avt
