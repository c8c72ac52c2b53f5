#pragma once
// One row of a spec struct's field table (engine/scene/scene_fields.h): the member it names,
// its JSON key, unit, range and help. Reading, writing, validation, the studio's editor and
// the reference tables of docs/scene-format.md all walk these rows, so each field is
// declared once (after MuJoCo's mjxmacro.h). The default is the struct's own initialiser.
#include <Eigen/Core>
#include <cstdint>
#include <iterator>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>

#include "engine/scene/scene_spec.h"

namespace avt {

// A pointer to one member of S, of each type a scene field may have. The alternative decides
// the JSON type: number, integer, seed, bool, string, vec3, or a choice (the enums).
template <typename S>
using FieldMember = std::variant<double S::*, int S::*, std::uint64_t S::*, bool S::*, std::string S::*,
                                 Eigen::Vector3d S::*, ActuatorMode S::*, ActionSpace S::*, MotionPreset S::*,
                                 ExposureMode S::*, OrbitModel S::*, Boresight S::*, EclipseModel S::*,
                                 AttitudeMode S::*>;

template <typename S>
struct SpecField {
  const char* key;          // JSON key, unit suffix included ("mass_kg")
  FieldMember<S> member;    // the field it reads and writes
  const char* unit;         // SI unit for docs ("" when unitless)
  double min = 0;           // inclusive bounds: numbers, integers, each vec3 element
  double max = 0;
  const char* help = "";    // one sentence for the reference docs and the editor's tooltip
  double step = 0;          // editor drag speed per pixel, in the field's unit (0: none)
  bool omit_empty = false;  // a string written only when set (targets name model or mesh_path)
};

// A rule across fields: after the reader has read `after_key`, `holds` must be true, else
// the error names `key` with `message`. The reader and the validator run the same rules.
template <typename S>
struct SpecRule {
  const char* after_key;
  const char* key;
  const char* message;
  bool (*holds)(const S&);
};

// The JSON type name of a field, as docs/scene-format.md's "type" column says it.
template <typename S>
const char* field_type(const SpecField<S>& field) {
  // Every alternative after the first six is an enum, so a new enum needs no entry here.
  constexpr const char* kNames[] = {"number", "integer", "seed", "bool", "string", "vec3"};
  const std::size_t index = field.member.index();
  return index < std::size(kNames) ? kNames[index] : "choice";
}

// The row whose member is `member`; a table without it is a programming error.
template <typename S, typename T>
const SpecField<S>& field_of(std::span<const SpecField<S>> table, T S::*member) {
  for (const SpecField<S>& field : table)
    if (const auto* m = std::get_if<T S::*>(&field.member); m && *m == member) return field;
  throw std::logic_error("spec table lacks a member");
}

}  // namespace avt
