#pragma once
// Row-by-row CSV that survives interruption: each row is flushed as it is written to
// "<stem>.part.csv", and close() renames the file into place. A row the disk refuses (full,
// read-only) throws std::runtime_error naming the file and the reason, and the file then
// keeps its .part name for good: it is never renamed as if it were complete. Destroyed by an
// exception instead of closed, it keeps the .part name too.
#include <exception>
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
  bool failed_ = false;  // a row or the close failed: the file stays .part
  int uncaught_at_start_ = std::uncaught_exceptions();  // to tell an unwinding destructor
};

// Formats a number in the shortest text that round-trips the double exactly.
std::string csv_number(double value);

}  // namespace avt
