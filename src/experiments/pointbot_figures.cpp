#include "pointbot_figures.hpp"

#include <algorithm>

#include "policy_runs.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

namespace {

using plot::Panel;
using plot::Series;

constexpr int kShown = 30;  // trajectories drawn per panel

Panel map_panel(const env::PointBot& bot, const std::string& title, const std::vector<algo::Trajectory>& trajectories,
                const std::vector<std::string>& labels) {
  Panel p;
  p.title = title;
  p.x_min = -185;
  p.x_max = 20;
  p.y_min = -145;
  p.y_max = 20;
  p.x_label = "x";
  p.y_label = "y";
  for (const auto& o : bot.spec().obstacles) p.cells.push_back({o.x0, o.y0, o.x1, o.y1, {150, 150, 150}});
  const int shown = std::min<int>(kShown, static_cast<int>(trajectories.size()));
  for (int i = 0; i < shown; ++i) {
    const auto& t = trajectories[static_cast<std::size_t>(i)];
    Series s;
    const bool avoid = labels.empty() ? t.features[0] == 0 : labels[static_cast<std::size_t>(i)] == "avoid";
    s.color = avoid ? plot::Color{31, 119, 180, 0.7} : plot::Color{214, 39, 40, 0.7};
    s.width = 1.5;
    for (std::size_t k = 0; k + 1 < t.positions.size(); k += 2) {
      s.x.push_back(t.positions[k]);
      s.y.push_back(t.positions[k + 1]);
    }
    p.series.push_back(std::move(s));
  }
  Series start{{bot.spec().start_x}, {bot.spec().start_y}, {}, "", plot::kBlack, plot::Style::kPoints, 2.0, 1.5};
  Series goal{{bot.spec().goal_x}, {bot.spec().goal_y}, {}, "", plot::kGreen, plot::Style::kPoints, 2.0, 2.0};
  p.series.push_back(start);
  p.series.push_back(goal);
  p.legend = false;
  return p;
}

}  // namespace

std::vector<std::string> write_pointbot_figures(const std::string& dir, const env::PointBot& bot, const PointBotDemos& demos,
                                                const PointBotDemos& noisy, const std::vector<algo::Trajectory>& bc,
                                                const std::vector<algo::Trajectory>& psd,
                                                const std::vector<algo::Trajectory>& psd_alpha,
                                                const std::vector<algo::Trajectory>& bc_noisy,
                                                const std::vector<algo::Trajectory>& psd_noisy,
                                                const std::vector<algo::Trajectory>& subdominance,
                                                const std::vector<const std::vector<algo::IterationLog>*>& logs) {
  std::vector<std::string> files;
  auto save = [&](const std::string& name, const std::vector<Panel>& panels, int columns, int w, int h) {
    plot::save_figure(dir + "/" + name, panels, columns, w, h);
    files.push_back(dir + "/" + name + ".png");
    files.push_back(dir + "/" + name + ".svg");
  };
  save("figure8",
       {map_panel(bot, "(a) demonstrations", demos.trajectories, demos.labels), map_panel(bot, "(b) behaviour cloning", bc, {}),
        map_panel(bot, "(c) PSD", psd, {}), map_panel(bot, "(d) PSD-alpha*", psd_alpha, {})},
       4, 1800, 480);
  save("figure12",
       {map_panel(bot, "noisy demonstrations", noisy.trajectories, noisy.labels),
        map_panel(bot, "behaviour cloning", bc_noisy, {}), map_panel(bot, "PSD", psd_noisy, {})},
       3, 1400, 480);
  save("figure11", {map_panel(bot, "subdominance minimisation", subdominance, {})}, 1, 520, 480);
  // training curves: the matching objective and the best so far
  std::vector<Panel> curves;
  const char* names[] = {"PSD", "PSD-alpha*"};
  for (std::size_t r = 0; r < logs.size(); ++r) curves.push_back(training_curve_panel(names[r], *logs[r]));
  save("training_curves", curves, 2, 1200, 450);
  return files;
}

}  // namespace psd::experiments
