#include "mesh_builder.h"

#include <cassert>
#include <cmath>
#include <map>
#include <utility>

namespace avt::assets {

Eigen::Isometry3d frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& zAxis,
                        const Eigen::Vector3d& xHint) {
  // Gram-Schmidt: z as given, x the part of the hint orthogonal to z, y completes the frame.
  const Eigen::Vector3d z = zAxis.normalized();
  Eigen::Vector3d x = xHint - z * z.dot(xHint);
  if (x.norm() < 1e-9) {
    const Eigen::Vector3d other =
        std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x = other - z * z.dot(other);
  }
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = origin;
  return pose;
}

BoxSurfaces allFaces(const Surface& surface) {
  BoxSurfaces faces;
  faces.fill(surface);
  return faces;
}

void MeshBuilder::beginShell(const std::string& label) {
  mesh_.shells.push_back(Shell{label, static_cast<int>(mesh_.triangles.size()), 0});
}

void MeshBuilder::endShell() {
  Shell& shell = mesh_.shells.back();
  shell.triangleCount = static_cast<int>(mesh_.triangles.size()) - shell.firstTriangle;
}

int MeshBuilder::addVertex(const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
                           const Eigen::Vector2d& uv) {
  mesh_.vertices.push_back(Vertex{position, normal.normalized(), uv});
  return static_cast<int>(mesh_.vertices.size()) - 1;
}

void MeshBuilder::addTriangle(int a, int b, int c, int material) {
  mesh_.triangles.push_back(Triangle{{a, b, c}, material});
}

CubeFace cubeFace(int face) {
  using V = Eigen::Vector3d;
  static const std::array<CubeFace, 6> kFaces{{{V::UnitX(), V::UnitY(), V::UnitZ()},
                                               {-V::UnitX(), -V::UnitY(), V::UnitZ()},
                                               {V::UnitY(), -V::UnitX(), V::UnitZ()},
                                               {-V::UnitY(), V::UnitX(), V::UnitZ()},
                                               {V::UnitZ(), V::UnitX(), V::UnitY()},
                                               {-V::UnitZ(), -V::UnitX(), V::UnitY()}}};
  return kFaces[face];
}

void MeshBuilder::box(const std::string& label, const Eigen::Vector3d& size,
                      const Eigen::Isometry3d& pose, const BoxSurfaces& faces) {
  // Corners counter-clockwise around each face normal, as (s, up) signs. The axes are unit
  // axis vectors, so every coordinate is exactly +-half: faces sharing a corner produce
  // bit-identical positions and the shell closes exactly.
  static constexpr std::array<std::array<double, 2>, 4> kCorners{
      {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  const Eigen::Vector3d half = 0.5 * size;
  beginShell(label);
  for (int f = 0; f < 6; ++f) {
    const CubeFace axes = cubeFace(f);
    std::array<int, 4> ids{};
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d sign = axes.normal + kCorners[c][0] * axes.s + kCorners[c][1] * axes.up;
      const double s = 0.5 * (kCorners[c][0] + 1), t = 0.5 * (1 - kCorners[c][1]);
      ids[c] = addVertex(pose * sign.cwiseProduct(half), pose.linear() * axes.normal,
                         faces[f].uv.at(s, t));
    }
    addTriangle(ids[0], ids[1], ids[2], faces[f].material);
    addTriangle(ids[0], ids[2], ids[3], faces[f].material);
  }
  endShell();
}

void MeshBuilder::box(const std::string& label, const Eigen::Vector3d& size,
                      const Eigen::Isometry3d& pose, const Surface& surface) {
  box(label, size, pose, allFaces(surface));
}

void MeshBuilder::panel(const std::string& label, const Eigen::Vector3d& size,
                        const Eigen::Isometry3d& pose, const Surface& front, const Surface& back,
                        const Surface& edge) {
  box(label, size, pose, BoxSurfaces{edge, edge, edge, edge, front, back});
}

void MeshBuilder::lathe(const std::string& label, const std::vector<ProfilePoint>& profile,
                        int segments, const std::vector<Surface>& sides, const Surface& cap,
                        const Eigen::Isometry3d& pose, bool smoothAround) {
  const int points = static_cast<int>(profile.size());
  const int bands = points - 1;
  assert(points >= 2 && segments >= 3 && !sides.empty());
  for (int k = 1; k + 1 < points; ++k) assert(profile[k].r > 0.0);

  // Angles come from a table indexed modulo `segments`, so the seam column is bit-identical
  // to the first one and the shell closes exactly.
  std::vector<double> cosTable(segments), sinTable(segments);
  for (int j = 0; j < segments; ++j) {
    const double phi = 2.0 * M_PI * j / segments;
    cosTable[j] = std::cos(phi);
    sinTable[j] = std::sin(phi);
  }
  auto ringPoint = [&](int k, int j) {
    const ProfilePoint& p = profile[k];
    return Eigen::Vector3d(
        pose * Eigen::Vector3d(p.r * cosTable[j % segments], p.r * sinTable[j % segments], p.z));
  };
  auto apexPoint = [&](int k) {
    return Eigen::Vector3d(pose * Eigen::Vector3d(0, 0, profile[k].z));
  };
  auto toModel = [&](const Eigen::Vector2d& rz, double phi) {
    return Eigen::Vector3d(pose.linear() *
                           Eigen::Vector3d(rz.x() * std::cos(phi), rz.x() * std::sin(phi), rz.y()));
  };

  // Outward band normals in the (r, z) plane: the profile tangent turned clockwise.
  std::vector<Eigen::Vector2d> bandNormal(bands);
  std::vector<double> bandLength(bands);
  for (int i = 0; i < bands; ++i) {
    const Eigen::Vector2d d(profile[i + 1].r - profile[i].r, profile[i + 1].z - profile[i].z);
    bandLength[i] = d.norm();
    bandNormal[i] = Eigen::Vector2d(d.y(), -d.x()).normalized();
  }
  auto profileNormal = [&](int band, int k) -> Eigen::Vector2d {
    const ProfilePoint& p = profile[k];
    if (p.r == 0.0 && p.smooth) return {0.0, k == 0 ? -1.0 : 1.0};
    if (p.smooth && k > 0 && k < points - 1)
      return (bandNormal[k - 1] + bandNormal[k]).normalized();
    return bandNormal[band];
  };

  // Surface of each band, and its t range: each run of bands with one surface spans t 1 -> 0.
  std::vector<int> bandSurface(bands);
  for (int i = 0, current = 0; i < bands; ++i) {
    if (profile[i].surface >= 0) current = profile[i].surface;
    assert(current < static_cast<int>(sides.size()));
    bandSurface[i] = current;
  }
  std::vector<double> tLow(bands), tHigh(bands);
  for (int first = 0; first < bands;) {
    int last = first;
    double runLength = 0.0;
    while (last < bands && bandSurface[last] == bandSurface[first]) runLength += bandLength[last++];
    double walked = 0.0;
    for (int i = first; i < last; ++i) {
      tLow[i] = 1.0 - walked / runLength;
      walked += bandLength[i];
      tHigh[i] = 1.0 - walked / runLength;
    }
    first = last;
  }

  beginShell(label);
  for (int i = 0; i < bands; ++i) {
    const Surface& side = sides[bandSurface[i]];
    const bool apexLow = profile[i].r == 0.0, apexHigh = profile[i + 1].r == 0.0;
    assert(!(apexLow && apexHigh));
    if (smoothAround) {
      // Two rings of vertices (one vertex per segment at an apex, at the segment's middle).
      auto ring = [&](int k, double t, bool apex) {
        std::vector<int> ids(segments + 1, -1);
        const Eigen::Vector2d n = profileNormal(i, k);
        for (int j = 0; j <= segments; ++j) {
          if (apex) {
            if (j == segments) break;
            const double phi = 2.0 * M_PI * (j + 0.5) / segments;
            ids[j] = addVertex(apexPoint(k), toModel(n, phi), side.uv.at((j + 0.5) / segments, t));
          } else {
            const double phi = 2.0 * M_PI * j / segments;
            ids[j] = addVertex(ringPoint(k, j), toModel(n, phi),
                               side.uv.at(static_cast<double>(j) / segments, t));
          }
        }
        return ids;
      };
      const std::vector<int> low = ring(i, tLow[i], apexLow);
      const std::vector<int> high = ring(i + 1, tHigh[i], apexHigh);
      for (int j = 0; j < segments; ++j) {
        if (!apexHigh) addTriangle(low[j], high[j + 1], high[j], side.material);
        if (!apexLow)
          addTriangle(low[j], low[j + 1], apexHigh ? high[j] : high[j + 1], side.material);
      }
    } else {
      // Faceted: every quad (or apex triangle) gets its own vertices and its flat normal.
      for (int j = 0; j < segments; ++j) {
        const double s0 = static_cast<double>(j) / segments,
                     s1 = static_cast<double>(j + 1) / segments;
        const Eigen::Vector3d a0 = apexLow ? apexPoint(i) : ringPoint(i, j);
        const Eigen::Vector3d a1 = apexLow ? apexPoint(i) : ringPoint(i, j + 1);
        const Eigen::Vector3d b0 = apexHigh ? apexPoint(i + 1) : ringPoint(i + 1, j);
        const Eigen::Vector3d b1 = apexHigh ? apexPoint(i + 1) : ringPoint(i + 1, j + 1);
        // The diagonals' cross product is the quad's normal (and a triangle's, at an apex).
        const Eigen::Vector3d n = (b1 - a0).cross(b0 - a1);
        const int ia0 = addVertex(a0, n, side.uv.at(s0, tLow[i]));
        const int ia1 = addVertex(a1, n, side.uv.at(s1, tLow[i]));
        const int ib0 = addVertex(b0, n, side.uv.at(s0, tHigh[i]));
        const int ib1 = addVertex(b1, n, side.uv.at(s1, tHigh[i]));
        if (!apexHigh) addTriangle(ia0, ib1, ib0, side.material);
        if (!apexLow) addTriangle(ia0, ia1, apexHigh ? ib0 : ib1, side.material);
      }
    }
  }

  // Flat disks close the ends that stop at r > 0; the disk maps onto the cap region's circle.
  auto disk = [&](int k, double normalSign) {
    const Eigen::Vector3d n = pose.linear() * Eigen::Vector3d(0, 0, normalSign);
    const int centre = addVertex(apexPoint(k), n, cap.uv.at(0.5, 0.5));
    std::vector<int> rim(segments);
    for (int j = 0; j < segments; ++j) {
      rim[j] = addVertex(ringPoint(k, j), n,
                         cap.uv.at(0.5 + 0.5 * cosTable[j], 0.5 - 0.5 * normalSign * sinTable[j]));
    }
    for (int j = 0; j < segments; ++j) {
      const int a = rim[j], b = rim[(j + 1) % segments];
      if (normalSign > 0)
        addTriangle(centre, a, b, cap.material);
      else
        addTriangle(centre, b, a, cap.material);
    }
  };
  if (profile.front().r > 0.0) disk(0, -1.0);
  if (profile.back().r > 0.0) disk(points - 1, 1.0);
  endShell();
}

void MeshBuilder::frustum(const std::string& label, double r0, double r1, double length,
                          int segments, const Surface& side, const Surface& cap,
                          const Eigen::Isometry3d& pose) {
  lathe(label, {{r0, -0.5 * length}, {r1, 0.5 * length}}, segments, {side}, cap, pose);
}

void MeshBuilder::sphere(const std::string& label, double radius, int rings, int segments,
                         const Surface& side, const Eigen::Isometry3d& pose) {
  std::vector<ProfilePoint> profile(rings + 1);
  for (int k = 0; k <= rings; ++k) {
    const double theta = -0.5 * M_PI + M_PI * k / rings;
    const bool pole = k == 0 || k == rings;
    profile[k] =
        ProfilePoint{pole ? 0.0 : radius * std::cos(theta), radius * std::sin(theta), true};
  }
  lathe(label, profile, segments, {side}, side, pose);
}

void MeshBuilder::shell(const std::string& label, const std::vector<Vertex>& vertices,
                        const std::vector<std::array<int, 3>>& triangles, int material) {
  beginShell(label);
  const int base = static_cast<int>(mesh_.vertices.size());
  mesh_.vertices.insert(mesh_.vertices.end(), vertices.begin(), vertices.end());
  for (const auto& t : triangles) addTriangle(base + t[0], base + t[1], base + t[2], material);
  endShell();
}

void unitIcosphere(int subdivisions, std::vector<Eigen::Vector3d>& points,
                   std::vector<std::array<int, 3>>& triangles) {
  // Icosahedron: 12 vertices on three orthogonal golden rectangles.
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  points = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
            {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : points) p.normalize();
  triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // Make every face counter-clockwise seen from outside.
  for (auto& t : triangles) {
    const Eigen::Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    if (n.dot(points[t[0]] + points[t[1]] + points[t[2]]) < 0) std::swap(t[1], t[2]);
  }
  // Split each triangle into four, sharing edge midpoints between neighbours.
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpointOf;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpointOf.find(key);
      if (found != midpointOf.end()) return found->second;
      points.push_back((points[a] + points[b]).normalized());
      const int id = static_cast<int>(points.size()) - 1;
      midpointOf.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(triangles.size() * 4);
    for (const auto& t : triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    triangles = std::move(finer);
  }
}

std::vector<Eigen::Vector3d> smoothNormals(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  for (const auto& t : triangles) {
    // The unnormalised cross product weights each face by its area.
    const Eigen::Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    for (int k : t) normals[k] += n;
  }
  for (auto& n : normals) n.normalize();
  return normals;
}

}  // namespace avt::assets
