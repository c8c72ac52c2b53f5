#include "engine/io/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <exception>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header)
    : path_(path), out_((errno = 0, partial_path(path)), std::ios::trunc) {
  if (!out_) throw std::runtime_error(write_failure(partial_path(path)));
  write_row(header);
}

CsvWriter::~CsvWriter() {
  // Destroyed by an error (a failed disk, a failed step) rather than closed: the rows so far
  // stay under the .part name, since the run they belong to did not finish. A destructor
  // must not throw either way.
  if (std::uncaught_exceptions() > uncaught_at_start_) failed_ = true;
  try {
    close();
  } catch (const std::exception&) {
  }
}

void CsvWriter::write_row(const std::vector<std::string>& cells) {
  if (failed_) throw std::runtime_error(write_failure(partial_path(path_)));
  errno = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << cells[i];
  out_ << '\n';
  out_.flush();
  if (!out_) {
    failed_ = true;
    throw std::runtime_error(write_failure(partial_path(path_)));
  }
}

void CsvWriter::close() {
  if (!out_.is_open()) return;
  errno = 0;
  out_.close();
  // Only a file whose every row reached the disk takes the final name.
  if (!out_ || failed_) {
    failed_ = true;
    throw std::runtime_error(write_failure(partial_path(path_)) + " (kept under its .part name)");
  }
  std::filesystem::rename(partial_path(path_), path_);
}

std::string csv_number(double value) {
  // The shortest text that reads back as the same double, so figures recomputed from a CSV
  // (a merge of shards, a resumed run) equal the ones computed in memory bit for bit.
  char buffer[32];
  const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, written.ptr);
}

}  // namespace avt
