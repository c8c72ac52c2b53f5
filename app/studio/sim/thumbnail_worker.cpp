#include "app/studio/sim/thumbnail_worker.h"

#include <cmath>

#include "app/studio/sim/thread_priority.h"
#include "engine/image/cv_image.h"
#include "engine/io/mesh_loader.h"
#include "engine/render/renderer.h"

namespace avt {

namespace {

constexpr double kFovDeg = 40;  // deg, thumbnail camera field of view

// A three-quarter view that frames the whole mesh: camera on -z, mesh rotated to show depth.
Eigen::Isometry3d framing_pose(const MeshData& mesh, double fov_deg) {
  Eigen::Vector3f lo = mesh.positions.front(), hi = lo;
  for (const Eigen::Vector3f& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d centre = ((lo + hi) / 2).cast<double>();
  const double radius = ((hi - lo) / 2).norm();
  const double distance = radius / std::tan(fov_deg * M_PI / 360.0) * 1.1;
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY())).toRotationMatrix();
  return Eigen::Translation3d(0, 0, distance) * Eigen::Isometry3d(turn) * Eigen::Translation3d(-centre);
}

}  // namespace

ThumbnailWorker::ThumbnailWorker(std::vector<LibraryEntry> entries, int size_px)
    : thread_([this, entries = std::move(entries), size_px]() mutable { run(std::move(entries), size_px); }) {}

ThumbnailWorker::~ThumbnailWorker() {
  stop_ = true;
  thread_.join();
}

std::vector<std::pair<std::string, cv::Mat>> ThumbnailWorker::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(finished_, {});
}

void ThumbnailWorker::run(std::vector<LibraryEntry> entries, int size_px) {
  // Background work: behind the UI and the simulation. The renderer (and its OSMesa
  // context) lives on this thread only.
  lower_thread_priority();
  Renderer renderer;
  RenderTarget target(renderer.context(), size_px, size_px);
  CameraSpec camera;
  camera.width_px = camera.height_px = size_px;
  camera.fov_x_deg = camera.fov_y_deg = kFovDeg;
  camera.near_m = 0.05;
  camera.far_m = 1000;
  const Intrinsics k = Intrinsics::from_camera(camera);
  CameraImages images;
  for (const LibraryEntry& entry : entries) {
    if (stop_) return;
    // A model that fails to load simply gets no thumbnail; the scene check reports it.
    MeshData mesh;
    try {
      mesh = load_mesh(entry.file, 1.0);
    } catch (const std::exception&) {
      continue;
    }
    const GpuMesh& gpu = renderer.upload(mesh);
    renderer.draw(target, k, {DrawItem{&gpu, framing_pose(mesh, kFovDeg), 1}}, Lighting{});
    target.read_back(k, images);
    std::lock_guard<std::mutex> lock(mutex_);
    finished_.emplace_back(entry.name, cv_view(images.rgb).clone());
  }
}

}  // namespace avt
