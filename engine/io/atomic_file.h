#pragma once
// Crash-safe output: write to "<stem>.part<ext>", then rename into place, so a half-written
// report or checkpoint is never taken for a whole one.
#include <filesystem>
#include <string>

namespace avt {

void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

// Copies `from` to `to` the same way: under the temporary name, then renamed into place.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

// Temporary name used while a file is being written.
std::filesystem::path partial_path(const std::filesystem::path& path);

}  // namespace avt
