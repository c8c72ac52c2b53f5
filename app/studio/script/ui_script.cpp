#include "app/studio/script/ui_script.h"

#include "app/studio/platform/key_names.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace avt {

namespace {

constexpr const char* kActionKeys =
    "wait_frames, sync, click, key, key_down, key_up, type, drag, press, move, release, scroll, screenshot, quit";

int read_key(JsonReader& in, const char* field) {
  std::string name;
  in.string(field, name);
  const std::optional<int> key = key_from_name(name);
  if (!key) in.fail(field, "unknown key \"" + name + "\" (keys: " + key_names_help() + ")");
  return *key;
}

// A drag's or move's motion: (dx, dy) px over `frames` frames (10 unless said).
void read_motion(JsonReader& in, ScriptAction& a) {
  double dx = 0, dy = 0;
  in.number("dx_px", dx, -10000, 10000);
  in.number("dy_px", dy, -10000, 10000);
  a.dx_px = static_cast<float>(dx);
  a.dy_px = static_cast<float>(dy);
  a.frames = 10;
  in.integer("frames", a.frames, 1, 10000);
}

void read_button(JsonReader& in, ScriptAction& a) {
  in.choice<int>("button", a.button, {{"left", 0}, {"right", 1}, {"middle", 2}});
}

// One action object: exactly one action key, plus that action's options.
ScriptAction read_action(JsonReader& in, const std::string& path) {
  ScriptAction a;
  a.json_path = path;
  using Kind = ScriptAction::Kind;
  bool flag = true;
  if (in.has("wait_frames")) {
    a.kind = Kind::WaitFrames;
    in.integer("wait_frames", a.frames, 0, 1000000);
  } else if (in.has("sync")) {
    a.kind = Kind::Sync;
    in.boolean("sync", flag);
  } else if (in.has("click")) {
    a.kind = Kind::Click;
    in.string("click", a.widget);
  } else if (in.has("key")) {
    a.kind = Kind::Key;
    a.key = read_key(in, "key");
    in.integer("repeat", a.repeat, 1, 10000);
  } else if (in.has("key_down")) {
    a.kind = Kind::KeyDown;
    a.key = read_key(in, "key_down");
  } else if (in.has("key_up")) {
    a.kind = Kind::KeyUp;
    a.key = read_key(in, "key_up");
  } else if (in.has("type")) {
    a.kind = Kind::Type;
    in.string("type", a.text);
  } else if (in.has("drag")) {
    a.kind = Kind::Drag;
    in.string("drag", a.widget);
    read_motion(in, a);
    read_button(in, a);
  } else if (in.has("press")) {
    a.kind = Kind::Press;
    in.string("press", a.widget);
    read_button(in, a);
  } else if (in.has("move")) {
    a.kind = Kind::Move;
    in.boolean("move", flag);
    read_motion(in, a);
  } else if (in.has("release")) {
    a.kind = Kind::Release;
    in.boolean("release", flag);
  } else if (in.has("scroll")) {
    a.kind = Kind::Scroll;
    in.string("scroll", a.widget);
    double steps = 1;
    in.number("steps", steps, -100, 100);
    a.wheel_steps = static_cast<float>(steps);
  } else if (in.has("screenshot")) {
    a.kind = Kind::Screenshot;
    in.string("screenshot", a.file);
    if (a.file.empty() || std::filesystem::path(a.file).has_parent_path())
      in.fail("screenshot", "must be a file name inside --out (got \"" + a.file + "\")");
  } else if (in.has("quit")) {
    a.kind = Kind::Quit;
    in.boolean("quit", flag);
  } else {
    throw InputError(in.file(), path, std::string("needs one action key: ") + kActionKeys);
  }
  if (a.kind == Kind::Key || a.kind == Kind::KeyDown) {
    in.boolean("ctrl", a.ctrl);
    in.boolean("shift", a.shift);
  }
  if (a.kind == Kind::Click || a.kind == Kind::Drag || a.kind == Kind::Press) {
    double at_x = 0.5, at_y = 0.5;
    in.number("at_x", at_x, 0, 1);
    in.number("at_y", at_y, 0, 1);
    a.at_x = static_cast<float>(at_x);
    a.at_y = static_cast<float>(at_y);
    in.boolean("ctrl", a.ctrl);
    in.boolean("shift", a.shift);
  }
  in.reject_unknown_keys();
  return a;
}

}  // namespace

UiScript load_ui_script(const std::filesystem::path& file) {
  UiScript script;
  script.file = file;
  const std::string label = file.string();
  const nlohmann::json document = read_json_file(file, "UI script");
  JsonReader root(document, label, "$");
  root.integer("width_px", script.width_px, 320, 8192);
  root.integer("height_px", script.height_px, 240, 8192);
  root.number("fps", script.fps, 1, 240);
  for (const auto& [element, path] : root.array("actions")) {
    JsonReader in(*element, label, path);
    script.actions.push_back(read_action(in, path));
  }
  root.reject_unknown_keys();
  // H.264 needs even frame sizes.
  if (script.width_px % 2 || script.height_px % 2)
    throw InputError(label, "$.width_px", "width_px and height_px must be even (H.264 video)");
  return script;
}

}  // namespace avt
