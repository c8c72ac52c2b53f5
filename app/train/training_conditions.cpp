#include "app/train/training_conditions.h"

#include <random>

#include "engine/io/input_error.h"

namespace avt {

namespace {

constexpr double kLitSkyProbability = 0.6;     // the rest keep the paper's sky
constexpr double kSensorProbability = 0.5;     // of the camera and depth models
constexpr double kEclipseProbability = 0.2;    // of a lit sky
constexpr double kEclipseDuration_s = 30;      // s, as the illumination experiment's eclipse
constexpr double kEarthBehindProbability = 0.5;  // of an Earth in the sky: at the line of sight

bool chance(std::mt19937_64& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

void draw_perturbations(PerturbationSpec& p, std::mt19937_64& rng) {
  p.actuator_noise = chance(rng, 0.5);
  p.time_delay = chance(rng, 0.5);
  p.blur_level = std::uniform_int_distribution<int>(0, 4)(rng);
}

// A unit vector, uniform on the sphere.
Eigen::Vector3d random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.norm() > 1e-9 ? v.normalized() : Eigen::Vector3d::UnitZ();
}

void draw_sky(SceneSpec& scene, std::mt19937_64& rng) {
  if (chance(rng, kLitSkyProbability)) {
    LightingSpec lighting = scene.lighting.value_or(LightingSpec{});
    // The sun's angles, irradiance and the Earth's presence come from randomisation.lighting
    // at reset; where the Earth sits and whether the sun goes out are drawn here.
    LightingRandomisationSpec sun;
    sun.irradiance_min = 0.3;
    sun.irradiance_max = 1.5;
    sun.earth_visible_probability = 0.3;
    scene.randomisation.lighting = sun;
    lighting.earth.visible = true;  // placed; randomisation.lighting decides whether it shows
    // The camera looks along +z of I at reset: nadir there puts the Earth behind the target.
    const Eigen::Vector3d behind = (Eigen::Vector3d::UnitZ() + 0.3 * random_direction(rng)).normalized();
    lighting.earth.nadir_I = chance(rng, kEarthBehindProbability) ? behind : random_direction(rng);
    lighting.eclipse = EclipseSpec{};
    if (chance(rng, kEclipseProbability)) {
      lighting.eclipse.start_s = std::uniform_real_distribution<double>(0, 70)(rng);
      lighting.eclipse.end_s = lighting.eclipse.start_s + kEclipseDuration_s;
      lighting.eclipse.penumbra_s = 8;
    }
    scene.lighting = lighting;
  }
  if (chance(rng, kSensorProbability)) {
    scene.sensors.camera.enabled = true;
    scene.sensors.depth.enabled = true;
    scene.sensors.randomise.enabled = true;
  }
}

}  // namespace

ConditionDraw parse_condition_draw(const std::string& text) {
  if (text == "none") return ConditionDraw::None;
  if (text == "perturbations") return ConditionDraw::Perturbations;
  if (text == "sky") return ConditionDraw::Sky;
  if (text == "all") return ConditionDraw::All;
  throw InputError("command line", "--randomise", "must be none, perturbations, sky or all (got \"" + text + "\")");
}

SceneSpec episode_conditions(const SceneSpec& scene, ConditionDraw draw, std::uint64_t seed) {
  SceneSpec episode = scene;
  if (draw == ConditionDraw::None) return episode;
  // Its own stream, so the episode's initial state and perturbation draws stay the seed's.
  std::mt19937_64 rng(seed ^ 0xC0D171025EEDULL);
  if (draw == ConditionDraw::Perturbations || draw == ConditionDraw::All) draw_perturbations(episode.perturbations, rng);
  if (draw == ConditionDraw::Sky || draw == ConditionDraw::All) draw_sky(episode, rng);
  return episode;
}

}  // namespace avt
