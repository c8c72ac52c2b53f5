#pragma once
// Options of `avt studio` (app/studio/studio_command.cpp documents each flag).
#include <cstdint>
#include <optional>
#include <string>

namespace avt {

struct StudioOptions {
  std::string scene = "scenes/examples/default.json";  // scene file to open
  std::string agent = "manual";                         // initial agent spec
  std::optional<std::uint64_t> seed;                    // episode seed (default: the scene's)
  bool offscreen = false;                               // draw into OSMesa, no display
  std::string ui_script;                                // UI script to replay (required offscreen)
  std::string out = "out/studio";                       // folder for screenshots, videos, CSVs
  std::string status_file;                              // JSON status written every frame
  int width_px = 1600;                                  // px, window size (a script may set it)
  int height_px = 900;                                  // px
  double max_fps = 60;                                  // UI frames per second at most (window)
  long frames = 0;                                      // quit after this many UI frames (0: never)
};

}  // namespace avt
