#include "engine/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <sys/statvfs.h>
#include <stdexcept>

namespace avt {

std::filesystem::path partial_path(const std::filesystem::path& path) {
  // Keep the extension last so tools that guess formats from it (FFmpeg) still can.
  std::filesystem::path partial = path;
  partial.replace_filename(path.stem().string() + ".part" + path.extension().string());
  return partial;
}

std::string write_failure(const std::filesystem::path& path) {
  const int error = errno;
  const std::string disk = disk_problem(path);
  if (!disk.empty()) return "cannot write " + path.string() + ": " + disk;
  return "cannot write " + path.string() + ": " + std::strerror(error != 0 ? error : EIO);
}

std::string disk_problem(const std::filesystem::path& path) {
  struct statvfs disk {};
  std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (::statvfs(folder.c_str(), &disk) != 0) return "";
  if (disk.f_flag & ST_RDONLY) return std::strerror(EROFS);
  if (disk.f_bavail == 0) return std::strerror(ENOSPC);
  return "";
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path temporary = partial_path(path);
  errno = 0;
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(write_failure(temporary));
  out << contents;
  out.close();  // a full disk may only show when the last block is written, at close
  if (!out) {
    // The contents are still in memory; a half-written copy helps no one and takes space.
    const std::string reason = write_failure(temporary);
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(reason);
  }
  std::filesystem::rename(temporary, path);
}

void create_output_folder(const std::filesystem::path& folder) {
  const std::string label = "cannot write to output folder " + folder.string() + ": ";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error(label + (disk_problem(folder / "x").empty() ? ec.message() : disk_problem(folder / "x")));
  // A probe file: permissions, a read-only mount and a full disk all show here.
  const std::filesystem::path probe = folder / ".avt-write-probe.part";
  errno = 0;
  std::ofstream out(probe, std::ios::trunc);
  out << "probe\n";
  out.close();
  const int error = errno;
  std::filesystem::remove(probe, ec);
  if (!out) {
    const std::string disk = disk_problem(probe);
    throw std::runtime_error(label + (disk.empty() ? std::strerror(error != 0 ? error : EACCES) : disk));
  }
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::copy_file(from, partial_path(to), std::filesystem::copy_options::overwrite_existing);
  std::filesystem::rename(partial_path(to), to);
}

}  // namespace avt
