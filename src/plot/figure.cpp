// PLplot rendering of psd::plot panels. PLplot keeps global state, so
// save_figure serialises on a mutex.
#include "psd/plot/figure.hpp"

#include <plplot/plplot.h>

#include <cmath>
#include <cstdio>
#include <mutex>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"

namespace psd::plot {

namespace {

std::mutex plplot_mutex;

// PLplot reports no write errors (a full disk gives a truncated file and a
// message on stderr), so a figure counts as written when it ends as its
// format ends: a PNG with its IEND chunk, an SVG with its closing tag.
bool figure_is_complete(const std::string& path, const std::string& ext) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const InputError&) {
    return false;
  }
  if (ext == "png") {
    static const std::string iend("\0\0\0\0IEND\xAE\x42\x60\x82", 12);
    return text.size() >= iend.size() && text.compare(text.size() - iend.size(), iend.size(), iend) == 0;
  }
  const auto end = text.find_last_not_of(" \t\r\n");
  return end != std::string::npos && end + 1 >= 6 && text.compare(end + 1 - 6, 6, "</svg>") == 0;
}

void set_color(int index, const Color& c) {
  plscol0a(index, c.r, c.g, c.b, c.alpha);
  plcol0(index);
}

void draw_series(const Series& s) {
  const auto n = static_cast<PLINT>(s.x.size());
  if (n == 0) return;
  set_color(2, s.color);
  plwidth(s.width);
  std::vector<double> x = s.x, y = s.y;
  switch (s.style) {
    case Style::kLine: plline(n, x.data(), y.data()); break;
    case Style::kPoints:
      plschr(0, s.symbol_size);
      plssym(0, s.symbol_size);
      plpoin(n, x.data(), y.data(), 17);
      plschr(0, 1.0);
      break;
    case Style::kStep: {
      std::vector<double> sx, sy;
      for (PLINT i = 0; i < n; ++i) {
        if (i > 0) {
          sx.push_back(x[i]);
          sy.push_back(y[i - 1]);
        }
        sx.push_back(x[i]);
        sy.push_back(y[i]);
      }
      plline(static_cast<PLINT>(sx.size()), sx.data(), sy.data());
      break;
    }
    case Style::kErrorBars: {
      plline(n, x.data(), y.data());
      std::vector<double> lo(n), hi(n);
      for (PLINT i = 0; i < n; ++i) {
        lo[i] = y[i] - (s.error.empty() ? 0 : s.error[i]);
        hi[i] = y[i] + (s.error.empty() ? 0 : s.error[i]);
      }
      plerry(n, x.data(), lo.data(), hi.data());
      plssym(0, 0.7);
      plpoin(n, x.data(), y.data(), 17);
      break;
    }
  }
  plwidth(1.0);
}

void draw_legend(const Panel& p) {
  std::vector<const Series*> labelled;
  for (const auto& s : p.series)
    if (!s.label.empty()) labelled.push_back(&s);
  if (!p.legend || labelled.empty()) return;
  const double dx = p.x_max - p.x_min, dy = p.y_max - p.y_min;
  const double x0 = p.x_min + p.legend_x * dx;
  double y = p.y_min + p.legend_y * dy;
  plschr(0, 0.75);
  for (const Series* s : labelled) {
    set_color(2, s->color);
    plwidth(2.5);
    double lx[2] = {x0, x0 + 0.08 * dx}, ly[2] = {y, y};
    if (s->style == Style::kPoints) {
      double px[1] = {x0 + 0.04 * dx}, py[1] = {y};
      plssym(0, s->symbol_size);
      plpoin(1, px, py, 17);
    } else {
      plline(2, lx, ly);
    }
    plwidth(1.0);
    set_color(1, kBlack);
    plptex(x0 + 0.10 * dx, y, 1, 0, 0, s->label.c_str());
    y -= 0.075 * dy;
  }
  plschr(0, 1.0);
}

void render(const std::vector<Panel>& panels, int columns) {
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  plssub(columns, rows);
  plinit();
  for (const auto& p : panels) {
    pladv(0);
    plvpor(0.22, 0.95, 0.17, 0.88);
    plwind(p.x_min, p.x_max, p.y_min, p.y_max);
    for (const auto& c : p.cells) {
      double xs[4] = {c.x0, c.x1, c.x1, c.x0}, ys[4] = {c.y0, c.y0, c.y1, c.y1};
      set_color(3, c.fill);
      plfill(4, xs, ys);
      set_color(1, Color{90, 90, 90});
      plline(4, xs, ys);
    }
    for (const auto& s : p.segments) {
      set_color(2, s.color);
      plwidth(s.width);
      pljoin(s.x0, s.y0, s.x1, s.y1);
    }
    plwidth(1.0);
    for (const auto& s : p.series) draw_series(s);
    for (const auto& t : p.texts) {
      set_color(1, t.color);
      plschr(0, t.size);
      plptex(t.x, t.y, 1, 0, t.justify, t.text.c_str());
    }
    plschr(0, 1.0);
    set_color(1, kBlack);
    plschr(0, 0.9);
    if (p.axes) plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
    plschr(0, 1.0);
    draw_legend(p);
  }
  plend();
}

}  // namespace

void save_figure(const std::string& stem, const std::vector<Panel>& panels, int columns, int width, int height) {
  if (panels.empty() || columns < 1) throw InvalidArgument("save_figure: need panels and columns >= 1");
  std::lock_guard<std::mutex> lock(plplot_mutex);
  for (const char* ext : {"png", "svg"}) {
    const std::string path = stem + "." + ext, tmp = path + ".tmp";
    plsdev(std::string(ext) == "png" ? "pngcairo" : "svgcairo");
    plsfnam(tmp.c_str());
    plscolbg(255, 255, 255);
    plspage(0, 0, width, height, 0, 0);
    render(panels, columns);
    if (!figure_is_complete(tmp, ext)) {
      std::remove(tmp.c_str());
      throw OutputError(path, "write failed: PLplot left the figure incomplete (is the disk full?)");
    }
    replace_file(tmp, path);
  }
}

}  // namespace psd::plot
