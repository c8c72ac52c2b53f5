#include "engine/io/csv_writer.h"

#include <charconv>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header)
    : path_(path), out_(partial_path(path), std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + partial_path(path).string());
  write_row(header);
}

CsvWriter::~CsvWriter() { close(); }

void CsvWriter::write_row(const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << cells[i];
  out_ << '\n';
  out_.flush();
}

void CsvWriter::close() {
  if (!out_.is_open()) return;
  out_.close();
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
