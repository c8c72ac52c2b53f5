#include "app/report/gnuplot.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

std::string gnuplot_datablock(const std::string& name, const std::string& rows) {
  return "$" + name + " << EOD\n" + rows + "EOD\n";
}

void render_gnuplot_png(const std::string& commands, const std::filesystem::path& png, int width_px, int height_px) {
  const std::filesystem::path partial_png = partial_path(png);
  std::filesystem::path script = partial_png;
  script.replace_extension(".gp");
  {
    std::ofstream out(script);
    out << "set terminal pngcairo size " << width_px << "," << height_px << " font 'Sans,10'\n"
        << "set output '" << partial_png.string() << "'\n"
        << commands << "\nunset output\n";
    out.close();
    if (!out) throw std::runtime_error(write_failure(script));
  }
  const std::string command = "gnuplot '" + script.string() + "' 2>'" + script.string() + ".log'";
  const int status = std::system(command.c_str());
  std::error_code ignored;
  std::filesystem::remove(script, ignored);
  // A full disk can leave a truncated PNG behind a clean exit: the disk's state decides too.
  const std::string disk = disk_problem(partial_png);
  if (!disk.empty()) {
    std::filesystem::remove(partial_png, ignored);
    std::filesystem::remove(script.string() + ".log", ignored);
    throw std::runtime_error("cannot write " + partial_png.string() + ": " + disk);
  }
  if (status != 0 || !std::filesystem::exists(partial_png))
    throw std::runtime_error("gnuplot failed for " + png.string() + " (see " + script.string() + ".log)");
  std::filesystem::remove(script.string() + ".log");
  std::filesystem::rename(partial_png, png);
}

}  // namespace avt
