#include "engine/io/texture_path.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace fs = std::filesystem;

namespace avt {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The entry of `folder` whose name equals `name` ignoring case; an exact match wins.
std::optional<fs::path> find_ignoring_case(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  if (fs::exists(folder / name, ec)) return folder / name;
  const std::string wanted = lower(name);
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (lower(it->path().filename().string()) == wanted) return it->path();
  return std::nullopt;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::optional<fs::path> resolve_texture_path(const fs::path& mesh_folder, const std::string& name) {
  std::string portable = name;
  std::replace(portable.begin(), portable.end(), '\\', '/');
  const fs::path written = fs::path(portable).lexically_normal();
  if (written.empty()) return std::nullopt;
  // 1. As written (an absolute path is taken as it is).
  const fs::path direct = written.is_absolute() ? written : mesh_folder / written;
  if (is_file(direct)) return direct;
  // 2. Component by component, ignoring case, for a relative path inside the mesh's folder.
  if (written.is_relative()) {
    fs::path at = mesh_folder;
    bool found = true;
    for (const fs::path& part : written) {
      if (part == ".") continue;
      std::optional<fs::path> next = part == ".." ? std::optional<fs::path>(at / "..") : find_ignoring_case(at, part.string());
      if (!next) {
        found = false;
        break;
      }
      at = *next;
    }
    if (found && is_file(at)) return at;
  }
  // 3. The bare file name next to the mesh: exporters often write the path of their own disk.
  std::optional<fs::path> beside = find_ignoring_case(mesh_folder, written.filename().string());
  if (beside && is_file(*beside)) return beside;
  return std::nullopt;
}

}  // namespace avt
