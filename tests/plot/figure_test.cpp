// Figures: both formats written whole, and a write that fails half way
// (the disk fills up) leaves the previous figure in place.
#include "psd/plot/figure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "psd/core/error.hpp"
#include "test_util.hpp"

namespace psd::plot {

namespace {

std::vector<Panel> one_panel(const std::string& title, int points) {
  Panel p;
  p.title = title;
  Series s;
  for (int i = 0; i < points; ++i) {
    s.x.push_back(i / static_cast<double>(points));
    s.y.push_back((i * 37 % points) / static_cast<double>(points));
  }
  s.style = Style::kPoints;
  s.label = "points";
  p.series.push_back(s);
  return {p};
}

}  // namespace

TEST(SaveFigure, AFailedWriteLeavesThePreviousFigures) {
  const auto dir = std::filesystem::temp_directory_path() / ("psd_figure_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / "figure").string();
  save_figure(stem, one_panel("first", 50), 1, 400, 300);
  const std::string png = test::read_text(stem + ".png"), svg = test::read_text(stem + ".svg");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  {
    const test::FileSizeLimit limit(2048);  // both new files would be larger
    EXPECT_THROW(save_figure(stem, one_panel("second, with many more points", 3000), 1, 800, 600), OutputError);
  }
  EXPECT_EQ(test::read_text(stem + ".png"), png);
  EXPECT_EQ(test::read_text(stem + ".svg"), svg);
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.path().extension() != ".png" && e.path().extension() != ".svg";
  EXPECT_EQ(entries, 0) << "a temporary file was left behind";
  std::filesystem::remove_all(dir);
}

}  // namespace psd::plot
