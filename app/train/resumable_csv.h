#pragma once
// A CsvWriter that can continue a killed run: rows of an earlier file (finished, or the
// .part.csv a killed run leaves) whose first cell, an episode number, is below `keep_below`
// are written again first. All rows stay in memory for the plots.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/csv_writer.h"

namespace avt {

class ResumableCsv {
 public:
  ResumableCsv(const std::filesystem::path& path, const std::vector<std::string>& header, long keep_below);
  void write_row(const std::vector<std::string>& cells);
  void close() { writer_.close(); }
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

 private:
  std::vector<std::vector<std::string>> rows_;
  CsvWriter writer_;
};

}  // namespace avt
