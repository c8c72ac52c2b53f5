#include "engine/io/atomic_file.h"

#include <fstream>
#include <stdexcept>

namespace avt {

std::filesystem::path partial_path(const std::filesystem::path& path) {
  // Keep the extension last so tools that guess formats from it (FFmpeg) still can.
  std::filesystem::path partial = path;
  partial.replace_filename(path.stem().string() + ".part" + path.extension().string());
  return partial;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path temporary = partial_path(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out << contents;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::copy_file(from, partial_path(to), std::filesystem::copy_options::overwrite_existing);
  std::filesystem::rename(partial_path(to), to);
}

}  // namespace avt
