#pragma once
// Minimal figures on PLplot's cairo drivers: panels of lines, points, step
// curves, error bars, shaded segments and filled cells, written as PNG and SVG.
#include <string>
#include <vector>

namespace psd::plot {

struct Color {
  int r = 0, g = 0, b = 0;
  double alpha = 1.0;
};
inline constexpr Color kBlue{31, 119, 180}, kRed{214, 39, 40}, kGreen{44, 160, 44}, kOrange{255, 127, 14},
    kPurple{148, 103, 189}, kGray{127, 127, 127}, kBlack{0, 0, 0}, kBrown{140, 86, 75};

enum class Style { kLine, kPoints, kStep, kErrorBars };

struct Series {
  std::vector<double> x, y;
  std::vector<double> error;  // kErrorBars: half-widths
  std::string label;          // empty: not in the legend
  Color color = kBlack;
  Style style = Style::kLine;
  double width = 2.0;
  double symbol_size = 1.0;
};

struct Segment {  // a line from (x0, y0) to (x1, y1)
  double x0, y0, x1, y1;
  Color color;
  double width = 2.0;
};

struct Cell {  // a filled axis-aligned rectangle
  double x0, y0, x1, y1;
  Color fill;
};

struct Text {
  double x, y;
  std::string text;
  Color color = kBlack;
  double justify = 0.5;  // where (x, y) lies along the text: 0 its left end, 0.5 its centre, 1 its right end
  double size = 1.0;     // character height relative to the default
};

struct Panel {
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  bool axes = true;            // draw axes and ticks
  bool legend = true;          // draw a legend when any series has a label
  double legend_x = 0.60;      // legend's top-left corner, as fractions of the axes' width
  double legend_y = 0.93;      // and height
  std::vector<Cell> cells;     // drawn first
  std::vector<Segment> segments;
  std::vector<Series> series;
  std::vector<Text> texts;
};

// Draws panels in a grid of `columns` and writes <stem>.png and <stem>.svg
// (each through a temporary name, checked complete, then renamed: a failed
// write throws InputError and leaves the previous figure). width/height in pixels.
void save_figure(const std::string& stem, const std::vector<Panel>& panels, int columns, int width, int height);

}  // namespace psd::plot
