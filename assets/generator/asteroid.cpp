// Asteroids: a noise-displaced icosphere with crater depressions and a matching rock texture.
//
// Shape: a radial function over directions (ellipsoid or two-lobed contact binary, low-
// frequency noise, bowl craters with raised rims) displaces a 1280-triangle icosphere; a
// radial displacement keeps the surface closed and outward. Texture: a cube map (one atlas
// tile per face) evaluated per texel from the same directions, so the big craters' dark
// floors and bright rims line up with the geometry, and many small craters exist only in
// the texture.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "mesh_builder.h"
#include "model_builders.h"
#include "noise.h"
#include "texture_painters.h"

namespace avt::assets {

namespace {

struct AsteroidDesign {
  double sizeM;            // m, largest extent after scaling
  Eigen::Vector3d axes;    // ellipsoid semi-axes before scaling, relative (3)
  bool bilobed;            // contact binary: a second lobe along +x
  double lumpiness;        // relative amplitude of the shape noise
  double noiseFrequency;   // noise features per unit radius
  int bigCraters;          // craters carved into the geometry
  int smallCraters;        // craters painted into the texture only
  double maxCraterRadius;  // rad, angular radius of the largest big crater
  Rgb tone;                // main albedo, linear RGB in [0, 1] (3)
  Rgb tone2;               // secondary albedo mixed in by noise, linear RGB (3)
};

// One row per design: size, axes, bilobed, lumpiness, frequency, big and small craters,
// largest crater, tones. 1 grey rounded, 2 brown elongated, 3 dark carbonaceous and lumpy,
// 4 contact binary, 5 reddish and angular, 6 pale, flattened, with one giant crater.
AsteroidDesign design(int variant) {
  // clang-format off
  static const AsteroidDesign kDesigns[] = {
      {2.6, {1.15, 1.0, 0.85}, false, 0.12, 1.3, 7, 70, 0.45, {0.50, 0.48, 0.46}, {0.36, 0.35, 0.33}},
      {3.4, {1.7, 0.9, 0.75},  false, 0.10, 1.5, 6, 60, 0.40, {0.56, 0.45, 0.34}, {0.42, 0.33, 0.25}},
      {2.8, {1.0, 0.95, 0.9},  false, 0.18, 1.8, 10, 90, 0.38, {0.30, 0.29, 0.28}, {0.21, 0.20, 0.19}},
      {3.2, {0.85, 0.8, 0.75}, true,  0.10, 1.6, 6, 70, 0.35, {0.52, 0.48, 0.43}, {0.40, 0.37, 0.34}},
      {2.4, {1.3, 1.05, 0.9},  false, 0.20, 2.2, 8, 80, 0.40, {0.54, 0.41, 0.33}, {0.42, 0.31, 0.24}},
      {3.0, {1.2, 1.15, 0.7},  false, 0.10, 1.2, 6, 60, 0.75, {0.63, 0.61, 0.58}, {0.48, 0.47, 0.45}},
  };
  // clang-format on
  return kDesigns[std::clamp(variant, 1, 6) - 1];
}

struct Crater {
  Eigen::Vector3d centre;  // unit direction (3)
  double radius;           // rad, angular radius of the rim
  double depth;            // relative radial depth of the floor
};

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Distance from the origin to where the ray along unit d leaves an ellipsoid (0 if never).
double exitDistance(const Eigen::Vector3d& d, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& axes) {
  const Eigen::Vector3d dd = d.cwiseQuotient(axes), cc = centre.cwiseQuotient(axes);
  const double a = dd.squaredNorm(), b = -2.0 * dd.dot(cc), c = cc.squaredNorm() - 1.0;
  const double disc = b * b - 4.0 * a * c;
  return disc < 0.0 ? 0.0 : (-b + std::sqrt(disc)) / (2.0 * a);
}

class AsteroidField {
 public:
  AsteroidField(const AsteroidDesign& d, Rng& rng)
      : design_(d), shapeNoise_(rng.raw()), albedoNoise_(rng.raw()) {
    // Big craters first (geometry and texture), then small ones (texture only).
    for (int i = 0; i < d.bigCraters + d.smallCraters; ++i) {
      const bool big = i < d.bigCraters;
      const double radius = big ? d.maxCraterRadius * (i == 0 ? 1.0 : rng.uniform(0.3, 0.75))
                                : rng.uniform(0.03, 0.12);
      const Eigen::Vector3d centre = rng.unitVector();
      const double depth = rng.uniform(0.25, 0.4) * radius;
      craters_.push_back({centre, radius, depth});
    }
  }

  // Radius of the surface along unit direction d (before the final scaling).
  double radius(const Eigen::Vector3d& d) const {
    double r = exitDistance(d, Eigen::Vector3d::Zero(), design_.axes);
    if (design_.bilobed) {
      // A smaller second lobe overlapping the first; the far exit is the union's surface.
      const Eigen::Vector3d lobeCentre(1.15 * design_.axes.x(), 0.1, 0.0);
      r = std::max(r, exitDistance(d, lobeCentre, 0.75 * design_.axes));
    }
    r *= 1.0 + design_.lumpiness * shapeNoise_.fbm(d * design_.noiseFrequency, 4);
    double relief = 0.0;
    for (int i = 0; i < design_.bigCraters; ++i) relief += craterRelief(craters_[i], d);
    return r * (1.0 + relief);
  }

  // Albedo along unit direction d, with crater floors, rims and texture-only craters.
  Rgb albedo(const Eigen::Vector3d& d) const {
    const double mix = smoothstep(-0.3, 0.3, albedoNoise_.fbm(d * 2.5, 4));
    Rgb c = (1.0 - mix) * design_.tone + mix * design_.tone2;
    double shade = 1.0 + 0.12 * albedoNoise_.fbm(d * 14.0 + Eigen::Vector3d(7, 7, 7), 3);
    const Eigen::Vector3d light = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    for (const Crater& k : craters_) {
      const double x = angle(k.centre, d) / k.radius;
      if (x > 1.6) continue;
      // Darker floor, bright rim and a shading gradient across the bowl: the wall facing
      // away from the light catches it, as inside a real depression.
      const Eigen::Vector3d across = (d - k.centre) / std::max(1e-9, k.radius);
      const double lit = -across.dot(light - k.centre * k.centre.dot(light));
      if (x < 1.0)
        shade *= 0.82 + 0.22 * lit * (1.0 - x * x) + 0.06 * x;
      else
        shade *= 1.0 + 0.14 * std::exp(-std::pow((x - 1.05) / 0.2, 2));
    }
    return c * shade;
  }

 private:
  static double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  }
  // Bowl below the surface inside the rim, a raised rim fading outwards.
  static double craterRelief(const Crater& k, const Eigen::Vector3d& d) {
    const double x = angle(k.centre, d) / k.radius;
    if (x > 2.0) return 0.0;
    const double bowl = x < 1.0 ? k.depth * (x * x - 1.0) : 0.0;
    return bowl + 0.3 * k.depth * std::exp(-std::pow((x - 1.0) / 0.3, 2));
  }

  AsteroidDesign design_;
  ValueNoise shapeNoise_, albedoNoise_;
  std::vector<Crater> craters_;
};

// Cube-map tiles overlap their neighbours: a tile spans [-kReach, kReach] in face
// coordinates, so triangles near a cube edge still map inside their face's tile.
constexpr double kReach = 1.6;
constexpr int kTile = 128;  // px per cube-map tile

// Which cube face a direction belongs to: the axis with the largest component.
int dominantFace(const Eigen::Vector3d& d) {
  Eigen::Index axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  return static_cast<int>(2 * axis + (d[axis] < 0.0 ? 1 : 0));
}

}  // namespace

Model buildAsteroid(const std::string& name, int variant) {
  Rng rng(name);
  const AsteroidDesign d = design(variant);
  const AsteroidField field(d, rng);
  // The white region and three padded tiles share the first shelf, three tiles the second.
  const int padded = kTile + 2 * TextureAtlas::kGutter;
  Model model(name, TextureAtlas::kWhiteSize + 2 * TextureAtlas::kGutter + 3 * padded, 2 * padded);
  const int rock = model.addMaterial("rock", Rgb(1, 1, 1), 0.03, 8);

  // Paint the six cube-map tiles from the albedo field.
  std::array<Region, 6> tiles;
  for (int f = 0; f < 6; ++f) {
    tiles[f] = model.atlas.allocate(kTile, kTile);
    const CubeFace axes = cubeFace(f);
    cv::Mat view = model.atlas.view(tiles[f]);
    for (int y = 0; y < kTile; ++y) {
      for (int x = 0; x < kTile; ++x) {
        const double fs = (2.0 * x / (kTile - 1) - 1.0) * kReach;
        const double fu = (1.0 - 2.0 * y / (kTile - 1)) * kReach;
        const Eigen::Vector3d dir = (axes.normal + fs * axes.s + fu * axes.up).normalized();
        const cv::Scalar c = bgr(field.albedo(dir));
        view.at<cv::Vec3b>(y, x) =
            cv::Vec3b(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
      }
    }
  }

  // Displace the icosphere radially, then scale to the design size.
  std::vector<Eigen::Vector3d> dirs, points;
  std::vector<std::array<int, 3>> triangles;
  unitIcosphere(3, dirs, triangles);
  for (const auto& dir : dirs) points.push_back(field.radius(dir) * dir);
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const double scale = d.sizeM / box.sizes().maxCoeff();
  for (auto& p : points) p *= scale;
  const std::vector<Eigen::Vector3d> normals = smoothNormals(points, triangles);

  // Each triangle takes the cube face of its centre; its vertices are split per face.
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 3>> faces;
  std::map<std::pair<int, int>, int> vertexOf;  // (point, face) -> vertex
  for (const auto& t : triangles) {
    const int f = dominantFace(dirs[t[0]] + dirs[t[1]] + dirs[t[2]]);
    const CubeFace axes = cubeFace(f);
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] =
          vertexOf.emplace(std::make_pair(t[k], f), static_cast<int>(vertices.size()));
      if (inserted) {
        const Eigen::Vector3d& dir = dirs[t[k]];
        const double depth = dir.dot(axes.normal);
        const double fs = dir.dot(axes.s) / depth, fu = dir.dot(axes.up) / depth;
        if (depth <= 0.0 || std::abs(fs) > kReach || std::abs(fu) > kReach)
          throw std::runtime_error(name + ": cube-map reach too small");
        const Eigen::Vector2d uv =
            tiles[f].uv.at(0.5 * (fs / kReach + 1.0), 0.5 * (1.0 - fu / kReach));
        vertices.push_back(Vertex{points[t[k]], normals[t[k]], uv});
      }
      face[k] = it->second;
    }
    faces.push_back(face);
  }
  MeshBuilder(model.mesh).shell("rock", vertices, faces, rock);
  return model;
}

}  // namespace avt::assets
