#include "engine/io/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/io/image_file.h"
#include "engine/io/input_error.h"
#include "engine/io/texture_path.h"

namespace avt {

namespace {

// Decodes a texture stored inside the mesh file (glTF, FBX: a name "*N" or one of its own).
Image8u3 embedded_texture(const aiTexture& texture, const std::string& mesh_label) {
  Image8u3 rgb;
  if (texture.mHeight == 0)  // compressed (PNG, JPEG) bytes, mWidth of them
    rgb = decode_image_rgb(reinterpret_cast<const unsigned char*>(texture.pcData), texture.mWidth);
  if (rgb.empty())
    throw InputError(mesh_label, "map_Kd", "cannot decode the texture embedded in the mesh");
  return rgb;
}

// Loads the first diffuse texture the materials reference (library models share one atlas).
// A texture that is not there is a warning and a flat colour; one that is there but cannot
// be decoded is an error.
Image8u3 load_diffuse_texture(const aiScene& scene, const std::filesystem::path& mesh_path,
                             std::vector<std::string>& warnings) {
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    aiString name;
    if (scene.mMaterials[m]->GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS) continue;
    if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.C_Str()))
      return embedded_texture(*embedded, mesh_path.string());
    const std::optional<std::filesystem::path> file = resolve_texture_path(mesh_path.parent_path(), name.C_Str());
    if (!file) {
      warnings.push_back(mesh_path.string() + ": map_Kd: texture \"" + std::string(name.C_Str()) +
                         "\" not found; drawn in its flat material colour");
      return {};
    }
    Image8u3 rgb = read_image_rgb(*file);
    if (rgb.empty())
      throw InputError(mesh_path.string(), "map_Kd", "cannot decode texture " + file->string());
    return rgb;
  }
  return {};
}

// A material's specular colour Ks and Phong exponent Ns. glTF's metallic-roughness, when
// present, maps to Blinn-Phong: Ks = mix(0.04, Kd, metallic), Ns = 2 / roughness^4 - 2
// (the exponent whose lobe matches a GGX lobe of alpha = roughness^2).
Eigen::Vector4f material_specular(const aiMaterial& material, const aiColor4D& kd) {
  float metallic = 0, roughness = 0;
  if (material.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS &&
      material.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS) {
    const auto mix = [&](float c) { return 0.04f + (c - 0.04f) * std::clamp(metallic, 0.0f, 1.0f); };
    const float r = std::clamp(roughness, 0.05f, 1.0f);
    const float ns = std::clamp(2.0f / (r * r * r * r) - 2.0f, 1.0f, 4096.0f);
    return {mix(kd.r), mix(kd.g), mix(kd.b), ns};
  }
  aiColor4D ks(0, 0, 0, 1);
  float ns = 1;
  material.Get(AI_MATKEY_COLOR_SPECULAR, ks);
  material.Get(AI_MATKEY_SHININESS, ns);
  return {ks.r, ks.g, ks.b, std::max(ns, 1.0f)};
}

// Appends one assimp node's meshes, transformed into the root frame.
void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, float scale,
                 MeshData& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_transform(transform);
  normal_transform.Inverse().Transpose();
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    aiColor4D kd(1, 1, 1, 1);
    scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, kd);
    const Eigen::Vector4f specular = material_specular(*scene.mMaterials[mesh.mMaterialIndex], kd);
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.positions.emplace_back(p.x * scale, p.y * scale, p.z * scale);
      aiVector3D n = mesh.HasNormals() ? normal_transform * mesh.mNormals[v] : aiVector3D(0, 0, 1);
      n.Normalize();
      out.normals.emplace_back(n.x, n.y, n.z);
      const aiVector3D uv = mesh.HasTextureCoords(0) ? mesh.mTextureCoords[0][v] : aiVector3D(0, 0, 0);
      out.uvs.emplace_back(uv.x, uv.y);
      out.specular.push_back(specular);
      // Vertex colours (PLY, glTF) win over the material tint when present.
      if (mesh.HasVertexColors(0)) {
        const aiColor4D& c = mesh.mColors[0][v];
        out.colors.emplace_back(c.r, c.g, c.b);
      } else {
        out.colors.emplace_back(kd.r, kd.g, kd.b);
      }
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by aiProcess_Triangulate
      for (int k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    append_node(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

MeshData load_mesh(const std::filesystem::path& path, double scale, const std::string& field) {
  const std::string label = path.string();
  if (!std::filesystem::is_regular_file(path))
    throw InputError(label, field, "mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      label, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                 aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(label, field, std::string("corrupt or unsupported mesh: ") + importer.GetErrorString());
  MeshData mesh;
  mesh.source = label;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), static_cast<float>(scale), mesh);
  if (mesh.indices.empty()) throw InputError(label, field, "mesh has no triangles");
  mesh.texture = load_diffuse_texture(*scene, path, mesh.warnings);
  return mesh;
}

}  // namespace avt
