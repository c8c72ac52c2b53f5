#include "app/report/gnuplot.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace avt {
namespace {

TEST(Gnuplot, DatablockWrapsTheRows) {
  EXPECT_EQ(gnuplot_datablock("d", "1 2\n3 4\n"), "$d << EOD\n1 2\n3 4\nEOD\n");
}

TEST(Gnuplot, DrawsAPngOfTheAskedSize) {
  const auto png = std::filesystem::temp_directory_path() / ("avt_plot_" + std::to_string(::getpid()) + ".png");
  render_gnuplot_png(gnuplot_datablock("d", "0 0\n1 1\n2 4\n") + "plot $d using 1:2 with lines\n", png, 320, 200);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 200);
  std::filesystem::remove(png);
}

TEST(Gnuplot, AFailingPlotThrowsAndLeavesNoFile) {
  const auto png = std::filesystem::temp_directory_path() / ("avt_bad_plot_" + std::to_string(::getpid()) + ".png");
  EXPECT_THROW(render_gnuplot_png("plot $missing using 1:2\n", png), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(png));
}

}  // namespace
}  // namespace avt
