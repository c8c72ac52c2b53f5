// The in-memory model the category builders produce and the writers consume.
//
// A Model is a triangle mesh split into closed shells (one per part), a list of materials
// and one texture atlas. Geometry is in metres; a triangle's vertices are counter-clockwise
// seen from outside its shell.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "texture_atlas.h"

namespace avt::assets {

// One .mtl material. The renderer shades with kd x texel(map_Kd).
struct Material {
  std::string name;                                     // unique within the model
  Eigen::Vector3d kd = Eigen::Vector3d::Ones();         // diffuse tint, linear RGB in [0, 1] (3)
  Eigen::Vector3d ks = Eigen::Vector3d::Constant(0.1);  // specular colour, RGB in [0, 1] (3)
  double ns = 20.0;                                     // specular exponent, dimensionless
};

// What a face looks like: its material and the atlas region its UVs span.
struct Surface {
  int material = 0;  // index into Model::materials
  UvRect uv;
};

struct Vertex {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m (3)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, outward (3)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();        // OBJ texture coords, v up (2)
};

struct Triangle {
  std::array<int, 3> v{};  // indices into Mesh::vertices, counter-clockwise from outside
  int material = 0;        // index into Model::materials
};

// A closed, outward-facing part: the contiguous triangle range [first, first + count).
struct Shell {
  std::string label;      // part name, for error messages
  int firstTriangle = 0;  // index into Mesh::triangles
  int triangleCount = 0;
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<Triangle> triangles;
  std::vector<Shell> shells;
};

struct Model {
  std::string name;  // file stem, e.g. "asteroid_01"
  Mesh mesh;
  std::vector<Material> materials;
  TextureAtlas atlas;

  Model(std::string modelName, int atlasWidth, int atlasHeight);

  // Appends a material and returns its index.
  int addMaterial(const std::string& materialName, const Eigen::Vector3d& kd, double specular = 0.1,
                  double shininess = 20.0);
};

// Axis-aligned bounds of all vertices, m.
Eigen::AlignedBox3d bounds(const Mesh& mesh);
// Largest extent of the bounds, m.
double largestExtent(const Mesh& mesh);
// Moves the mesh so its bounding-box centre sits at the origin.
void centreOnBounds(Mesh& mesh);

}  // namespace avt::assets
