#include "engine/env/observer_camera.h"

#include <vector>

#include "engine/env/episode_lighting.h"
#include "engine/env/gpu_scene.h"
#include "engine/env/view_constants.h"
#include "engine/render/render_target.h"
#include "engine/render/renderer.h"

namespace avt {

namespace {


// Look-at pose of an OpenCV-convention camera (y down) at `eye` facing `focus`.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& focus) {
  const Eigen::Vector3d z = (focus - eye).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}


}  // namespace

struct ObserverCamera::Gl {
  RenderTarget target;
  std::vector<DrawItem> items;  // reused every frame
  explicit Gl(const CompiledWorld& w)
      : target(w.gpu().renderer.context(), w.observer_intrinsics().width_px, w.observer_intrinsics().height_px) {}
};

ObserverCamera::ObserverCamera(std::shared_ptr<const CompiledWorld> world)
    : world_(std::move(world)), gl_(std::make_unique<Gl>(*world_)) {}

ObserverCamera::~ObserverCamera() = default;

const CameraImages& ObserverCamera::render(const StepInfo& info, const EpisodeState& episode) {
  const BodyState& chaser = info.chaser;
  const BodyState& target = info.targets.at(0);
  const Eigen::Vector3d focus = (chaser.p_I_m + target.p_I_m) / 2;
  const double separation = (target.p_I_m - chaser.p_I_m).norm();
  const Eigen::Vector3d eye = chaser.p_I_m + Eigen::Vector3d(-0.55, -0.45, -0.7).normalized() * std::max(6.0, 0.9 * separation + 4.0);
  return render(info, episode, look_at(eye, focus));
}

const CameraImages& ObserverCamera::render(const StepInfo& info, const EpisodeState& episode,
                                           const Eigen::Isometry3d& T_I_O) {
  GpuScene& gpu = world_->gpu();
  const Eigen::Isometry3d T_O_I = T_I_O.inverse();
  std::vector<DrawItem>& items = gl_->items;
  items.clear();
  if (gpu.chaser_mesh) items.push_back({gpu.chaser_mesh, T_O_I * info.chaser.T_I_body(), kChaserId});
  for (std::size_t i = 0; i < info.targets.size(); ++i)
    items.push_back({gpu.target_meshes[i], T_O_I * info.targets[i].T_I_body() * gpu.T_T_M[i],
                     static_cast<std::uint8_t>(kTrackedTargetId + i)});
  // The same sky as the chaser's camera, seen from O; the observer draws the chaser itself, so
  // its box needs no separate caster.
  const std::optional<LightingSpec>& sky = world_->constants().lighting;
  Lighting lighting;
  if (sky) {
    // An orbit's sky turns with the orbit, as step.cpp's camera view turns it.
    if (const auto& sky_model = world_->constants().orbit_sky) {
      const OrbitSky orbit = orbit_sky(*sky_model, episode.physics.orbit, episode.time_s);
      lighting = frame_lighting(*sky, episode.lighting, T_O_I.linear(), episode.time_s, &orbit);
    } else {
      lighting = frame_lighting(*sky, episode.lighting, T_O_I.linear(), episode.time_s);
    }
  } else {
    lighting.sun_direction_C = T_O_I.linear() * sun_direction_I();
  }
  gpu.renderer.draw(gl_->target, world_->observer_intrinsics(), items, lighting);
  gl_->target.read_back(world_->observer_intrinsics(), images_);
  return images_;
}

}  // namespace avt
