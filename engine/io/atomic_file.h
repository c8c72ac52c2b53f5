#pragma once
// Crash-safe output: write to "<stem>.part<ext>", then rename into place, so a half-written
// report or checkpoint is never taken for a whole one.
#include <filesystem>
#include <string>

namespace avt {

// Throws std::runtime_error naming the file and the system's reason ("No space left on
// device", "Read-only file system") and leaves no temporary behind when it cannot.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

// "cannot write PATH: REASON" for writers that detect a failed stream: the disk's state when
// it explains the failure, else errno's text.
std::string write_failure(const std::filesystem::path& path);

// What is wrong with the file system holding `path`: "Read-only file system", "No space left
// on device", or "" when it looks writable (statvfs of its folder).
std::string disk_problem(const std::filesystem::path& path);

// Copies `from` to `to` the same way: under the temporary name, then renamed into place.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

// Creates `folder` (and its parents) for a command's outputs and checks a file can be made in
// it: a read-only, full or forbidden folder throws std::runtime_error naming it and the reason
// ("cannot write to output folder out/run: Read-only file system") before any work starts.
void create_output_folder(const std::filesystem::path& folder);

// Temporary name used while a file is being written.
std::filesystem::path partial_path(const std::filesystem::path& path);

}  // namespace avt
