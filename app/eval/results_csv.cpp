#include "app/eval/results_csv.h"

#include <fstream>
#include <optional>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

// results.csv: ten columns of the episode, then (since the action statistics) the count of
// each action in each phase, then (since the orbit issue) delta-v and propellant, then (since
// pointing) the mean pointing error; files of ten columns are read with zero counts, files
// without the fuel columns with fuel_known false, without the last with pointing_known false.
constexpr std::size_t kEpisodeColumns = 10;
constexpr std::size_t kActionColumns = static_cast<std::size_t>(kPhaseCount * kActionCount);
constexpr std::size_t kFuelColumns = 2;
constexpr std::size_t kFuelEnd = kEpisodeColumns + kActionColumns + kFuelColumns;

bool known_width(std::size_t cells) {
  return cells == kEpisodeColumns || cells == kEpisodeColumns + kActionColumns ||
         cells == kFuelEnd || cells == kFuelEnd + 1;
}

// The cells of one CSV line (cells hold no commas: names, numbers, flags).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream split(line);
  for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
  return cells;
}

std::vector<std::string> traces_header() {
  return {"episode", "label", "time_s", "error_m", "chaser_x_m", "chaser_y_m", "chaser_z_m",
          "target_x_m", "target_y_m", "target_z_m"};
}

// One results.csv line's cells as an episode; nullopt when they do not form one.
std::optional<EpisodeRow> parse_result_cells(const std::vector<std::string>& cells) {
  if (!known_width(cells.size())) return std::nullopt;
  try {
    EpisodeRow row{cells[0], std::stoi(cells[1]), std::stoull(cells[2]), std::stoi(cells[3]), std::stod(cells[4]),
                   std::stod(cells[5]), std::stod(cells[6]), cells[7] == "1", cells[8] == "1", std::stoi(cells[9]), {}, 0, 0, false, 0, false};
    if (cells.size() > kEpisodeColumns)
      for (int p = 0; p < kPhaseCount; ++p)
        for (int a = 0; a < kActionCount; ++a)
          row.action_counts[p][a] = std::stoi(cells[kEpisodeColumns + static_cast<std::size_t>(p * kActionCount + a)]);
    if (cells.size() >= kFuelEnd) {
      row.delta_v_mps = std::stod(cells[kEpisodeColumns + kActionColumns]);
      row.propellant_kg = std::stod(cells[kEpisodeColumns + kActionColumns + 1]);
      row.fuel_known = true;
    }
    if (cells.size() == kFuelEnd + 1) {
      row.pointing_error_deg = std::stod(cells[kFuelEnd]);
      row.pointing_known = true;
    }
    return row;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// One traces.csv line's cells appended to the trace of its episode (a new one when it starts).
void append_trace_cells(const std::vector<std::string>& c, std::vector<EpisodeTrace>& traces) {
  const int episode = std::stoi(c[0]);
  if (traces.empty() || traces.back().episode != episode) traces.push_back(EpisodeTrace{episode, c[1], {}, {}, {}, {}});
  EpisodeTrace& t = traces.back();
  t.time_s.push_back(std::stod(c[2]));
  t.error_m.push_back(std::stod(c[3]));
  t.chaser_I.emplace_back(std::stod(c[4]), std::stod(c[5]), std::stod(c[6]));
  t.target_I.emplace_back(std::stod(c[7]), std::stod(c[8]), std::stod(c[9]));
}

// Each non-empty line after the header, as cells with its "line N" label for errors; a file
// that cannot be read is an InputError naming `what`.
template <typename OnLine>
void for_each_line(const std::filesystem::path& path, const char* what, OnLine on_line) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), what, "cannot be read");
  std::string line;
  std::getline(in, line);
  for (int number = 2; std::getline(in, line); ++number)
    if (!line.empty()) on_line(csv_cells(line), "line " + std::to_string(number));
}

}  // namespace

std::vector<std::string> results_header() {
  std::vector<std::string> header = {"target", "repeat", "seed", "length", "return", "decisions_per_s",
                                     "env_steps_per_s", "terminated", "truncated", "collisions"};
  for (int p = 0; p < kPhaseCount; ++p)
    for (int a = 0; a < kActionCount; ++a)
      header.push_back(std::string(to_string(static_cast<EpisodePhase>(p))) + "_a" + std::to_string(a));
  header.push_back("delta_v_mps");
  header.push_back("propellant_kg");
  header.push_back("pointing_error_deg");
  return header;
}

std::vector<std::string> results_cells(const EpisodeRow& r) {
  std::vector<std::string> cells = {r.target, std::to_string(r.repeat), std::to_string(r.seed), std::to_string(r.length),
                                    csv_number(r.episode_return), csv_number(r.decisions_per_s),
                                    csv_number(r.env_steps_per_s), r.terminated ? "1" : "0", r.truncated ? "1" : "0",
                                    std::to_string(r.collisions)};
  for (const auto& phase : r.action_counts)
    for (int n : phase) cells.push_back(std::to_string(n));
  cells.push_back(csv_number(r.delta_v_mps));
  cells.push_back(csv_number(r.propellant_kg));
  cells.push_back(csv_number(r.pointing_error_deg));
  return cells;
}

std::vector<EpisodeRow> read_results_csv(const std::filesystem::path& path) {
  std::vector<EpisodeRow> rows;
  // Columns in results_header() order.
  for_each_line(path, "results", [&](const std::vector<std::string>& cells, const std::string& line) {
    if (!known_width(cells.size()))
      throw InputError(path.string(), line, "has " + std::to_string(cells.size()) + " cells");
    const std::optional<EpisodeRow> row = parse_result_cells(cells);
    if (!row) throw InputError(path.string(), line, "holds a cell that is not a number");
    rows.push_back(*row);
  });
  return rows;
}

void write_results_csv(const std::vector<EpisodeRow>& rows, const std::filesystem::path& path) {
  CsvWriter csv(path, results_header());
  for (const EpisodeRow& row : rows) csv.write_row(results_cells(row));
  csv.close();
}

std::map<std::pair<std::string, int>, EpisodeRow> rows_left_in(const std::filesystem::path& out) {
  std::map<std::pair<std::string, int>, EpisodeRow> rows;
  for (const std::filesystem::path& path : {partial_path(out / "results.csv"), out / "results.csv"}) {
    std::ifstream in(path);
    std::string line;
    for (std::getline(in, line); std::getline(in, line);) {
      const std::optional<EpisodeRow> row = parse_result_cells(csv_cells(line));
      if (!row) break;
      rows[{row->target, row->repeat}] = *row;
    }
    if (!rows.empty()) break;
  }
  return rows;
}

void write_traces_csv(const std::vector<EpisodeTrace>& traces, const std::filesystem::path& path) {
  CsvWriter csv(path, traces_header());
  for (const EpisodeTrace& t : traces)
    for (std::size_t k = 0; k < t.time_s.size(); ++k)
      csv.write_row({std::to_string(t.episode), t.label, csv_number(t.time_s[k]), csv_number(t.error_m[k]),
                     csv_number(t.chaser_I[k].x()), csv_number(t.chaser_I[k].y()), csv_number(t.chaser_I[k].z()),
                     csv_number(t.target_I[k].x()), csv_number(t.target_I[k].y()), csv_number(t.target_I[k].z())});
  csv.close();
}

std::vector<EpisodeTrace> read_traces_csv(const std::filesystem::path& path) {
  std::vector<EpisodeTrace> traces;
  for_each_line(path, "traces", [&](const std::vector<std::string>& cells, const std::string& line) {
    if (cells.size() != traces_header().size())
      throw InputError(path.string(), line, "has " + std::to_string(cells.size()) + " cells");
    try {
      append_trace_cells(cells, traces);
    } catch (const std::exception&) {
      throw InputError(path.string(), line, "holds a cell that is not a number");
    }
  });
  return traces;
}

}  // namespace avt
