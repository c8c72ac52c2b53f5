// Primitive parts (boxes, panels, surfaces of revolution, spheres, custom shells).
//
// Every primitive appends one closed, outward-facing shell to a Mesh: triangles are
// counter-clockwise seen from outside, because the engine derives volume and inertia from
// the triangles and renders with back-face culling. Hard-edged parts get flat normals,
// curved ones smooth normals. Primitives are built in a local frame and placed by a rigid
// pose, so normals stay unit length.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "model.h"

namespace avt::assets {

// A rigid pose whose local z axis points along `zAxis` and whose local x axis lies as close
// to `xHint` as possible; used to place primitives.
Eigen::Isometry3d frame(const Eigen::Vector3d& origin,
                        const Eigen::Vector3d& zAxis = Eigen::Vector3d::UnitZ(),
                        const Eigen::Vector3d& xHint = Eigen::Vector3d::UnitX());

// Box face order: +x, -x, +y, -y, +z, -z (local axes).
using BoxSurfaces = std::array<Surface, 6>;

// Axes of a cube face in that order: outward normal, texture s direction and texture "up"
// (t runs against it), with s x up = normal so textures read unmirrored from outside:
// +x:(+y,+z) -x:(-y,+z) +y:(-x,+z) -y:(+x,+z) +z:(+x,+y) -z:(-x,+y).
struct CubeFace {
  Eigen::Vector3d normal;  // unit axis, outward (3)
  Eigen::Vector3d s;       // unit axis along texture s (3)
  Eigen::Vector3d up;      // unit axis against texture t (3)
};
CubeFace cubeFace(int face);
BoxSurfaces allFaces(const Surface& surface);

// One point of a surface-of-revolution profile, in the lathe's local (radius, z) plane.
struct ProfilePoint {
  double r = 0.0;       // m, radius; 0 closes the surface with an apex
  double z = 0.0;       // m, height along the local z axis
  bool smooth = false;  // average the normals of the two bands meeting here
  int surface = -1;     // index into the lathe's surface list for the band starting here;
                        // -1 keeps the previous band's surface (the first band uses 0)
};

class MeshBuilder {
 public:
  explicit MeshBuilder(Mesh& mesh) : mesh_(mesh) {}

  // Box with full edge lengths `size` (m) centred on the pose origin; flat normals.
  // Each face's region is laid out as cubeFace() describes.
  void box(const std::string& label, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
           const BoxSurfaces& faces);
  void box(const std::string& label, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
           const Surface& surface);
  // Thin plate (e.g. a solar panel): size.z() is the thickness; `front` covers +z,
  // `back` covers -z and `edge` the four rims.
  void panel(const std::string& label, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
             const Surface& front, const Surface& back, const Surface& edge);

  // Surface of revolution about the local z axis. The profile runs from the bottom of the
  // part to its top; an end with r > 0 is closed by a flat disk using `cap`. Each run of
  // bands sharing a surface spans that surface's region once (s around, t by arc length,
  // top of the part at the top of the region). `smoothAround` = false gives a faceted prism.
  void lathe(const std::string& label, const std::vector<ProfilePoint>& profile, int segments,
             const std::vector<Surface>& sides, const Surface& cap, const Eigen::Isometry3d& pose,
             bool smoothAround = true);
  // Cylinder (r0 == r1), frustum or cone (r1 == 0) of `length` m along local z, centred
  // on the pose origin; r0 at z = -length/2.
  void frustum(const std::string& label, double r0, double r1, double length, int segments,
               const Surface& side, const Surface& cap, const Eigen::Isometry3d& pose);
  // UV sphere of `rings` latitude bands; smooth normals.
  void sphere(const std::string& label, double radius, int rings, int segments, const Surface& side,
              const Eigen::Isometry3d& pose);
  // Caller-made closed shell (vertices in model frame, triangles counter-clockwise outside).
  void shell(const std::string& label, const std::vector<Vertex>& vertices,
             const std::vector<std::array<int, 3>>& triangles, int material);

 private:
  void beginShell(const std::string& label);
  void endShell();
  int addVertex(const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
                const Eigen::Vector2d& uv);
  void addTriangle(int a, int b, int c, int material);

  Mesh& mesh_;
};

// Unit icosphere: 20 * 4^subdivisions triangles, counter-clockwise from outside.
void unitIcosphere(int subdivisions, std::vector<Eigen::Vector3d>& points,
                   std::vector<std::array<int, 3>>& triangles);

// Area-weighted smooth vertex normals of an indexed triangle mesh.
std::vector<Eigen::Vector3d> smoothNormals(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::array<int, 3>>& triangles);

}  // namespace avt::assets
