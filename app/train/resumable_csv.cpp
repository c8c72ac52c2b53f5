#include "app/train/resumable_csv.h"

#include <fstream>
#include <sstream>

#include "engine/io/atomic_file.h"

namespace avt {

namespace {

// Rows of the newest earlier file, before the writer below truncates the partial one.
std::vector<std::vector<std::string>> earlier_rows(const std::filesystem::path& path, long keep_below) {
  std::vector<std::vector<std::string>> rows;
  const std::filesystem::path partial = partial_path(path);
  const bool use_partial = std::filesystem::exists(partial) &&
                           (!std::filesystem::exists(path) ||
                            std::filesystem::last_write_time(partial) > std::filesystem::last_write_time(path));
  std::ifstream in(use_partial ? partial : path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (cells.empty()) continue;
    try {
      if (std::stol(cells[0]) < keep_below) rows.push_back(cells);
    } catch (const std::exception&) {
      // a torn last line of a killed run: dropped
    }
  }
  return rows;
}

}  // namespace

ResumableCsv::ResumableCsv(const std::filesystem::path& path, const std::vector<std::string>& header, long keep_below)
    : rows_(keep_below > 0 ? earlier_rows(path, keep_below) : std::vector<std::vector<std::string>>{}),
      writer_(path, header) {
  for (const auto& row : rows_) writer_.write_row(row);
}

void ResumableCsv::write_row(const std::vector<std::string>& cells) {
  writer_.write_row(cells);
  rows_.push_back(cells);
}

}  // namespace avt
