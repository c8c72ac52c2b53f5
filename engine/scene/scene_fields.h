#pragma once
// The field tables of the scene's spec structs (engine/scene/scene_spec.h), one per struct,
// and the rules across their fields. Add a scene field here and in its struct; scene files,
// the validator, the studio's editor and docs/scene-format.md (`avt scene docs`) follow.
#include <span>

#include "engine/scene/spec_field.h"

namespace avt {

// The table of each spec struct, in reading order (errors come in this order).
template <typename S>
std::span<const SpecField<S>> spec_fields();
// Its rules across fields (empty for most structs).
template <typename S>
std::span<const SpecRule<S>> spec_rules();

// SceneSpec's own fields are the top-level name and seed; the nested objects and the
// targets array are walked by scene_json.cpp and scene_validation.cpp.
template <> std::span<const SpecField<SceneSpec>> spec_fields<SceneSpec>();
template <> std::span<const SpecField<ChaserSpec>> spec_fields<ChaserSpec>();
template <> std::span<const SpecField<CameraSpec>> spec_fields<CameraSpec>();
template <> std::span<const SpecField<TargetSpec>> spec_fields<TargetSpec>();
template <> std::span<const SpecField<InitialStateSpec>> spec_fields<InitialStateSpec>();
template <> std::span<const SpecField<PerturbationSpec>> spec_fields<PerturbationSpec>();
template <> std::span<const SpecField<EpisodeSpec>> spec_fields<EpisodeSpec>();
template <> std::span<const SpecField<CameraSensorSpec>> spec_fields<CameraSensorSpec>();
template <> std::span<const SpecField<DepthSensorSpec>> spec_fields<DepthSensorSpec>();
template <> std::span<const SpecField<SensorRandomiseSpec>> spec_fields<SensorRandomiseSpec>();
template <> std::span<const SpecField<MeshImportLimits>> spec_fields<MeshImportLimits>();
template <> std::span<const SpecField<LightingSpec>> spec_fields<LightingSpec>();
template <> std::span<const SpecField<EarthSpec>> spec_fields<EarthSpec>();
template <> std::span<const SpecField<EclipseSpec>> spec_fields<EclipseSpec>();
template <> std::span<const SpecField<LightingRandomisationSpec>> spec_fields<LightingRandomisationSpec>();
template <> std::span<const SpecField<OrbitSpec>> spec_fields<OrbitSpec>();

template <> std::span<const SpecRule<SceneSpec>> spec_rules<SceneSpec>();
template <> std::span<const SpecRule<ChaserSpec>> spec_rules<ChaserSpec>();
template <> std::span<const SpecRule<CameraSpec>> spec_rules<CameraSpec>();
template <> std::span<const SpecRule<TargetSpec>> spec_rules<TargetSpec>();
template <> std::span<const SpecRule<InitialStateSpec>> spec_rules<InitialStateSpec>();
template <> std::span<const SpecRule<PerturbationSpec>> spec_rules<PerturbationSpec>();
template <> std::span<const SpecRule<EpisodeSpec>> spec_rules<EpisodeSpec>();
template <> std::span<const SpecRule<CameraSensorSpec>> spec_rules<CameraSensorSpec>();
template <> std::span<const SpecRule<DepthSensorSpec>> spec_rules<DepthSensorSpec>();
template <> std::span<const SpecRule<SensorRandomiseSpec>> spec_rules<SensorRandomiseSpec>();
template <> std::span<const SpecRule<MeshImportLimits>> spec_rules<MeshImportLimits>();
template <> std::span<const SpecRule<LightingSpec>> spec_rules<LightingSpec>();
template <> std::span<const SpecRule<EarthSpec>> spec_rules<EarthSpec>();
template <> std::span<const SpecRule<EclipseSpec>> spec_rules<EclipseSpec>();
template <> std::span<const SpecRule<LightingRandomisationSpec>> spec_rules<LightingRandomisationSpec>();
template <> std::span<const SpecRule<OrbitSpec>> spec_rules<OrbitSpec>();

// The row of one member, e.g. spec_field(&PerturbationSpec::blur_level).max, for code that
// repeats a range (a command line's blur1..blur4).
template <typename S, typename T>
const SpecField<S>& spec_field(T S::*member) {
  return field_of(spec_fields<S>(), member);
}

}  // namespace avt
