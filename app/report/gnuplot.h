#pragma once
// Plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal): we write the data and the
// plot commands, gnuplot draws axes, ticks and legends.
#include <filesystem>
#include <string>

namespace avt {

// A gnuplot datablock: "$name << EOD\n<rows>\nEOD\n".
std::string gnuplot_datablock(const std::string& name, const std::string& rows);

// Runs `commands` (which may define datablocks) and writes the PNG atomically.
// Throws std::runtime_error when gnuplot is missing or fails.
void render_gnuplot_png(const std::string& commands, const std::filesystem::path& png, int width_px = 900,
                        int height_px = 540);

}  // namespace avt
