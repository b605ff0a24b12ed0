#include "lava_world_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "psd/plot/figure.hpp"

namespace psd::experiments {

namespace {

using plot::Color;
using plot::Panel;
using plot::Series;
using plot::Style;

const std::vector<Color> kMethodColors{plot::kBlue, plot::kOrange, plot::kPurple, plot::kBrown, plot::kRed};

Panel layout_panel(const env::GridWorld& world, const std::string& actions) {
  Panel p;
  p.title = "Lava World, a demonstration";
  p.axes = false;
  p.x_min = -0.2;
  p.x_max = world.cols() + 0.2;
  p.y_min = -0.2;
  p.y_max = world.rows() + 0.2;
  for (int r = 0; r < world.rows(); ++r)
    for (int c = 0; c < world.cols(); ++c) {
      const double y = world.rows() - 1 - r;
      const bool lava = world.is_lava(r * world.cols() + c);
      p.cells.push_back({double(c), y, c + 1.0, y + 1, lava ? Color{220, 60, 50} : Color{250, 250, 250}});
    }
  auto centre = [&](int cell, double& x, double& y) {
    x = cell % world.cols() + 0.5;
    y = world.rows() - 1 - cell / world.cols() + 0.5;
  };
  double x, y;
  centre(world.start(), x, y);
  p.texts.push_back({x, y - 0.35, "S"});
  centre(world.goal(), x, y);
  p.texts.push_back({x, y - 0.35, "G"});
  Series path{{}, {}, {}, "", plot::kBlue, Style::kLine, 3.0};
  int cell = world.start();
  centre(cell, x, y);
  path.x.push_back(x);
  path.y.push_back(y);
  for (char ch : actions) {
    const int a = static_cast<int>(std::find(env::kGridActionLetters, env::kGridActionLetters + 4, ch) - env::kGridActionLetters);
    cell = world.step(cell, a);
    centre(cell, x, y);
    path.x.push_back(x + 0.004 * static_cast<double>(path.x.size()));  // small drift keeps revisits visible
    path.y.push_back(y);
  }
  p.series.push_back(path);
  return p;
}

Panel matching_panel(const std::string& title, const SampleSet& imitator, const SampleSet& demos, const Matrix& plan,
                     const std::string& demo_label, const std::string& imitator_label) {
  Panel p;
  p.title = title;
  p.x_label = "white steps";
  p.y_label = "red (lava) steps";
  p.x_min = -1.5;
  p.x_max = 11.5;
  p.y_min = -0.5;
  p.y_max = 10.5;
  const double max_mass = std::max(plan.maxCoeff(), 1e-12);
  for (Eigen::Index i = 0; i < plan.rows(); ++i)
    for (Eigen::Index j = 0; j < plan.cols(); ++j)
      if (plan(i, j) > 1e-9) {
        const double shade = plan(i, j) / max_mass;
        p.segments.push_back({imitator.features()(i, 0), imitator.features()(i, 1), demos.features()(j, 0),
                              demos.features()(j, 1), Color{0, int(200 - 120 * shade), 0, 0.25 + 0.75 * shade},
                              1.0 + 3.0 * shade});
      }
  Series d{{}, {}, {}, demo_label, plot::kBlue, Style::kPoints, 2.0, 1.4};
  for (int j = 0; j < demos.size(); ++j) {
    d.x.push_back(demos.features()(j, 0));
    d.y.push_back(demos.features()(j, 1));
  }
  Series c{{}, {}, {}, imitator_label, plot::kRed, Style::kPoints, 2.0, 1.4};
  for (int i = 0; i < imitator.size(); ++i) {
    c.x.push_back(imitator.features()(i, 0));
    c.y.push_back(imitator.features()(i, 1));
    const bool bottom = imitator.features()(i, 1) < 0.5;
    p.texts.push_back({imitator.features()(i, 0) - 0.9, imitator.features()(i, 1) + (bottom ? 0.35 : -0.75),
                       fmt::format("{:.2f}", imitator.weights()[i]), plot::kRed});
  }
  p.series = {d, c};
  p.legend_x = 0.44;
  p.legend_y = 0.95;
  return p;
}

// CDF of the cost theta . f: P(cost <= x) as a step curve
Series cost_cdf(const SampleSet& set, const Vector& theta, const std::string& label, Color color, double x_max) {
  std::map<double, double> mass;
  for (int i = 0; i < set.size(); ++i) mass[set.features().row(i).dot(theta)] += set.weights()[i];
  Series s{{0.0}, {0.0}, {}, label, color, Style::kStep, 2.5};
  double cumulative = 0;
  for (const auto& [x, w] : mass) {
    cumulative += w;
    s.x.push_back(x);
    s.y.push_back(cumulative);
  }
  s.x.push_back(x_max);
  s.y.push_back(cumulative);
  return s;
}

}  // namespace

std::vector<std::string> write_lava_world_figures(
    const std::string& dir, const env::GridWorld& world, const SampleSet& train, const SampleSet& test,
    const algo::FullyRealizableResult& psd, const Matrix& test_plan, const std::vector<SampleSet>& curves,
    const std::vector<std::string>& curve_names, const std::vector<std::string>& methods,
    const std::vector<int>& sizes, const std::vector<std::vector<double>>& rate_mean,
    const std::vector<std::vector<double>>& rate_stderr) {
  std::vector<std::string> files;
  auto save = [&](const std::string& name, const std::vector<Panel>& panels, int columns, int w, int h) {
    plot::save_figure(dir + "/" + name, panels, columns, w, h);
    files.push_back(dir + "/" + name + ".png");
    files.push_back(dir + "/" + name + ".svg");
  };
  save("figure4",
       {layout_panel(world, train.ids().empty() ? "" : train.ids()[0]),
        matching_panel("Training: eq. (9) matching", psd.imitator, train, psd.plan, "demos (train)", "candidates"),
        matching_panel("Test: eq. (8) matching", psd.imitator, test, test_plan, "demos (test)", "PSD imitator")},
       3, 1500, 500);

  std::vector<Panel> f5;
  const std::vector<std::pair<double, double>> thetas{{0.8, 0.2}, {0.5, 0.5}, {0.2, 0.8}};
  const std::vector<Color> colors{plot::kBlue, plot::kRed, plot::kOrange, plot::kBrown};
  for (const auto& [tw, tr] : thetas) {
    Vector theta(2);
    theta << tw, tr;
    double x_max = 0;
    for (const auto& s : curves) x_max = std::max(x_max, (s.features() * theta).maxCoeff());
    x_max = 2.2 * x_max + 0.5;  // room on the right for the legend, below the curves (every CDF is 1 there)
    Panel p;
    p.title = fmt::format("cost = {:.1f} white + {:.1f} red", tw, tr);
    p.x_label = "cost threshold c";
    p.y_label = "P(cost <= c)";
    p.x_min = 0;
    p.x_max = x_max;
    p.y_min = 0;
    p.y_max = 1.05;
    p.legend_x = 0.47;
    p.legend_y = 0.45;
    for (std::size_t k = 0; k < curves.size(); ++k) p.series.push_back(cost_cdf(curves[k], theta, curve_names[k], colors[k % colors.size()], x_max));
    f5.push_back(p);
  }
  save("figure5", f5, 3, 1500, 500);

  Panel p6;
  p6.title = "Stochastic dominance of the withheld demonstrations";
  p6.x_label = "training demonstrations";
  p6.y_label = "strict dominance rate (mean, standard error)";
  p6.x_min = sizes.front() - 0.5;
  p6.x_max = sizes.back() + 0.5;
  p6.y_min = 0;
  p6.y_max = 1.05;
  p6.legend_x = 0.62;
  p6.legend_y = 0.50;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    Series s{{}, rate_mean[m], rate_stderr[m], methods[m], kMethodColors[m % kMethodColors.size()], Style::kErrorBars, 2.0};
    for (int n : sizes) s.x.push_back(n + 0.05 * (static_cast<double>(m) - 2.0));
    p6.series.push_back(s);
  }
  save("figure6", {p6}, 1, 800, 600);
  return files;
}

}  // namespace psd::experiments
