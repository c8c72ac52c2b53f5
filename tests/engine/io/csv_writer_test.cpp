#include "engine/io/csv_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace avt {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("avt_csv_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CsvWriter, RowsAreOnDiskUnderThePartNameBeforeClose) {
  const auto dir = fresh_dir("part");
  CsvWriter csv(dir / "results.csv", {"episode", "return"});
  csv.write_row({"0", "12.5"});
  // A killed run leaves these rows behind, under the temporary name only.
  EXPECT_EQ(read_file(dir / "results.part.csv"), "episode,return\n0,12.5\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "results.csv"));
  csv.write_row({"1", "-3"});
  csv.close();
  EXPECT_EQ(read_file(dir / "results.csv"), "episode,return\n0,12.5\n1,-3\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "results.part.csv"));
  std::filesystem::remove_all(dir);
}

TEST(CsvWriter, NumbersRoundTripExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-12, 6.02214076e23, 1000.0, 0.0, -0.0, 448.3473669388588})
    EXPECT_EQ(std::stod(csv_number(v)), v) << csv_number(v);
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(1000), "1000");
}

TEST(CsvWriter, AnUnwritableFolderThrows) {
  EXPECT_THROW(CsvWriter("/nonexistent_avt_dir/x.csv", {"a"}), std::runtime_error);
}

}  // namespace
}  // namespace avt
