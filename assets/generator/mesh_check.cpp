#include "mesh_check.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace avt::assets {

namespace {

[[noreturn]] void fail(const Model& model, const std::string& what) {
  throw std::runtime_error(model.name + ": " + what);
}

// Vertices are split per face for flat normals and UV seams; weld them by position
// (quantised to 1 um) to see the shell's topology.
using WeldKey = std::array<long long, 3>;
WeldKey weldKey(const Eigen::Vector3d& p) {
  return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

void checkShell(const Model& model, const Shell& shell) {
  const Mesh& mesh = model.mesh;
  const std::string part = "part '" + shell.label + "'";
  if (shell.triangleCount <= 0) fail(model, part + " has no triangles");

  std::map<WeldKey, int> welded;
  std::map<std::pair<int, int>, int> directedEdges;
  for (int i = shell.firstTriangle; i < shell.firstTriangle + shell.triangleCount; ++i) {
    const Triangle& tri = mesh.triangles[i];
    std::array<int, 3> w{};
    for (int k = 0; k < 3; ++k) {
      const auto inserted = welded.emplace(weldKey(mesh.vertices[tri.v[k]].position),
                                           static_cast<int>(welded.size()));
      w[k] = inserted.first->second;
    }
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0])
      fail(model, part + " has a degenerate triangle #" + std::to_string(i));
    for (int k = 0; k < 3; ++k) ++directedEdges[{w[k], w[(k + 1) % 3]}];
  }
  // Closed and consistently wound: each directed edge once, and its reverse once.
  for (const auto& [edge, count] : directedEdges) {
    const auto reverse = directedEdges.find({edge.second, edge.first});
    if (count != 1 || reverse == directedEdges.end() || reverse->second != 1)
      fail(model, part + " is not a closed, consistently wound surface");
  }
  if (signedVolume(mesh, shell) <= 1e-9) fail(model, part + " faces inwards (volume <= 0)");
}

}  // namespace

double signedVolume(const Mesh& mesh, const Shell& shell) {
  // Divergence theorem: sum of the tetrahedra spanned by the origin and each triangle.
  double sixVolume = 0.0;
  for (int i = shell.firstTriangle; i < shell.firstTriangle + shell.triangleCount; ++i) {
    const auto& v = mesh.triangles[i].v;
    const Eigen::Vector3d& a = mesh.vertices[v[0]].position;
    sixVolume += a.dot(mesh.vertices[v[1]].position.cross(mesh.vertices[v[2]].position));
  }
  return sixVolume / 6.0;
}

void checkModel(const Model& model, const Budget& budget) {
  const Mesh& mesh = model.mesh;

  // Shells tile the triangle list exactly, in order.
  int next = 0;
  for (const Shell& shell : mesh.shells) {
    if (shell.firstTriangle != next) fail(model, "part '" + shell.label + "' is not contiguous");
    next += shell.triangleCount;
    checkShell(model, shell);
  }
  if (next != static_cast<int>(mesh.triangles.size())) fail(model, "triangles outside any part");

  // Budget and size.
  const int triangles = static_cast<int>(mesh.triangles.size());
  if (triangles > budget.maxTriangles)
    fail(model, std::to_string(triangles) + " triangles exceed the budget of " +
                    std::to_string(budget.maxTriangles));
  const double extent = largestExtent(mesh);
  if (extent < budget.minExtent || extent > budget.maxExtent)
    fail(model, "largest extent " + std::to_string(extent) + " m is outside [" +
                    std::to_string(budget.minExtent) + ", " + std::to_string(budget.maxExtent) +
                    "]");

  // Attributes the writer and the renderer rely on.
  for (const Triangle& tri : mesh.triangles) {
    if (tri.material < 0 || tri.material >= static_cast<int>(model.materials.size()))
      fail(model, "triangle with an unknown material");
  }
  for (const Triangle& tri : mesh.triangles) {
    // Shading normals must agree with the winding, or lit faces would look inside out.
    const Eigen::Vector3d& a = mesh.vertices[tri.v[0]].position;
    const Eigen::Vector3d face =
        (mesh.vertices[tri.v[1]].position - a).cross(mesh.vertices[tri.v[2]].position - a);
    for (int k : tri.v) {
      if (face.dot(mesh.vertices[k].normal) <= 0.0)
        fail(model, "vertex normal points against its triangle's winding");
    }
  }
  for (const Vertex& v : mesh.vertices) {
    if (!v.position.allFinite() || std::abs(v.normal.norm() - 1.0) > 1e-6)
      fail(model, "vertex with a non-finite position or a non-unit normal");
    if ((v.uv.array() < 0.0).any() || (v.uv.array() > 1.0).any())
      fail(model, "vertex with a UV outside [0, 1]");
  }
}

}  // namespace avt::assets
