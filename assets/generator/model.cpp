#include "model.h"

#include <utility>

namespace avt::assets {

Model::Model(std::string modelName, int atlasWidth, int atlasHeight)
    : name(std::move(modelName)), atlas(atlasWidth, atlasHeight) {}

int Model::addMaterial(const std::string& materialName, const Eigen::Vector3d& kd, double specular,
                       double shininess) {
  materials.push_back(Material{materialName, kd, Eigen::Vector3d::Constant(specular), shininess});
  return static_cast<int>(materials.size()) - 1;
}

Eigen::AlignedBox3d bounds(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Vertex& v : mesh.vertices) box.extend(v.position);
  return box;
}

double largestExtent(const Mesh& mesh) { return bounds(mesh).sizes().maxCoeff(); }

void centreOnBounds(Mesh& mesh) {
  const Eigen::Vector3d centre = bounds(mesh).center();
  for (Vertex& v : mesh.vertices) v.position -= centre;
}

}  // namespace avt::assets
