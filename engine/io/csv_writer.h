#pragma once
// Row-by-row CSV that survives interruption: each row is flushed as it is written to
// "<stem>.part.csv", and close() renames the file into place.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace avt {

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends one row of already formatted cells and flushes it to disk.
  void write_row(const std::vector<std::string>& cells);
  void close();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

// Formats a number in the shortest text that round-trips the double exactly.
std::string csv_number(double value);

}  // namespace avt
