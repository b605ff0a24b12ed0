#include "pointbot_figures.hpp"

#include <algorithm>

#include "psd/plot/figure.hpp"

namespace psd::experiments {

namespace {

using plot::Panel;
using plot::Series;

constexpr int kShown = 30;  // trajectories drawn per panel

// The frame of every map: the arena around start, goal and obstacles,
// widened to show every drawn trajectory whole.
struct Frame {
  double x_min = -185, x_max = 20, y_min = -145, y_max = 20;
  void include(const std::vector<env::Trajectory>& trajectories) {
    const std::size_t shown = std::min<std::size_t>(kShown, trajectories.size());
    for (std::size_t i = 0; i < shown; ++i)
      for (std::size_t k = 0; k + 1 < trajectories[i].positions.size(); k += 2) {
        x_min = std::min(x_min, trajectories[i].positions[k] - 5);
        x_max = std::max(x_max, trajectories[i].positions[k] + 5);
        y_min = std::min(y_min, trajectories[i].positions[k + 1] - 5);
        y_max = std::max(y_max, trajectories[i].positions[k + 1] + 5);
      }
  }
};

Panel map_panel(const env::PointBot& bot, const Frame& frame, const std::string& title,
                const std::vector<env::Trajectory>& trajectories, const std::vector<std::string>& labels) {
  Panel p;
  p.title = title;
  p.x_min = frame.x_min;
  p.x_max = frame.x_max;
  p.y_min = frame.y_min;
  p.y_max = frame.y_max;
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

std::vector<std::string> write_pointbot_figures(const std::string& dir, const env::PointBot& bot, const Demonstrations& demos,
                                                const Demonstrations& noisy, const PolicyExperimentRollouts& rollouts) {
  const PolicyExperimentRollouts& r = rollouts;
  std::vector<std::string> files;
  auto save = [&](const std::string& name, const std::vector<Panel>& panels, int columns, int w, int h) {
    plot::save_figure(dir + "/" + name, panels, columns, w, h);
    files.push_back(dir + "/" + name + ".png");
    files.push_back(dir + "/" + name + ".svg");
  };
  // one frame per figure, wide enough for all of its panels
  Frame frame;
  const auto& bc = r.at(Learner::kBehaviorCloning), &gail = r.at(Learner::kGail), &rail = r.at(Learner::kRail),
              &infogail = r.at(Learner::kInfoGail), &psd = r.at(Learner::kPsd), &psd_alpha = r.at(Learner::kPsdAlpha),
              &subdominance = r.at(Learner::kSubdominance);
  for (const auto* t : {&demos.trajectories, &bc, &gail, &rail, &infogail, &psd, &psd_alpha, &subdominance}) frame.include(*t);
  auto map = [&](const std::string& title, const std::vector<env::Trajectory>& t, const std::vector<std::string>& labels) {
    return map_panel(bot, frame, title, t, labels);
  };
  // (a)-(e) as in the paper's Figure 8, then the rows the paper shows only in Table 2 or Figure 11
  save("figure8",
       {map("(a) demonstrations", demos.trajectories, demos.labels), map("(b) behaviour cloning", bc, {}),
        map("(c) GAIL", gail, {}), map("(d) InfoGAIL*", infogail, {}), map("(e) PSD", psd, {}),
        map("(f) PSD-alpha*", psd_alpha, {}), map("(g) RAIL", rail, {}),
        map("(h) subdominance min.", subdominance, {})},
       4, 1800, 960);
  const auto& bc_noisy = r.at(Learner::kBehaviorCloningNoisy), &psd_noisy = r.at(Learner::kPsdNoisy);
  if (!psd_noisy.empty()) {  // the noisy-demonstration runs ran (PolicyExperimentOptions::extras)
    frame = Frame();
    for (const auto* t : {&noisy.trajectories, &bc_noisy, &psd_noisy}) frame.include(*t);
    save("figure12",
         {map("noisy demonstrations", noisy.trajectories, noisy.labels), map("behaviour cloning", bc_noisy, {}),
          map("PSD", psd_noisy, {})},
         3, 1400, 480);
  }
  frame = Frame();
  frame.include(subdominance);
  save("figure11", {map("subdominance minimisation", subdominance, {})}, 1, 520, 480);
  return files;
}

}  // namespace psd::experiments
