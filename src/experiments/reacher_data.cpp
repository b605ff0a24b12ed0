#include "psd/experiments/reacher_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/parallel.hpp"
#include "psd/core/rng.hpp"
#include "psd/experiments/data_sets.hpp"

namespace psd::experiments {

algo::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const algo::SacProgress&)>& on_progress,
                                      const ExpertCheckpoints& checkpoints) {
  algo::SacOptions o;
  o.total_steps = steps;
  o.hidden = kReacherExpertHidden;
  o.seed = seed;
  o.checkpoint_path = checkpoints.path;
  o.checkpoint_every = checkpoints.path.empty() ? 0 : checkpoints.every;
  if (checkpoints.resume) o.resume_from = checkpoints.path;
  const auto reward = [target](const float*, const float* a, const double* f) {
    return -f[target] - (static_cast<double>(a[0]) * a[0] + static_cast<double>(a[1]) * a[1]);
  };
  return algo::train_sac(env, reward, o, on_progress);
}

std::vector<double> expert_final_distances(const env::Reacher& env, const algo::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed) {
  std::vector<double> out;
  const auto& t = target == 0 ? env.spec().red : env.spec().yellow;
  algo::MlpWorkspace ws;
  for (int e = 0; e < episodes; ++e) {
    const auto tr = env::rollout(env, Rng::child(seed, static_cast<std::uint64_t>(e)).next_u64(),
                                  [&](const float* obs, float* a) { actor.act(obs, a, ws); });
    const double x = tr.positions[tr.positions.size() - 2], y = tr.positions.back();
    out.push_back(std::hypot(x - t[0], y - t[1]));
  }
  return out;
}

void ReacherDemoOptions::validate() const {
  if (!(p_min >= 0 && p_min <= p_max && p_max <= 1)) throw InvalidArgument("ReacherDemoOptions: need 0 <= p_min <= p_max <= 1");
  if (per_target < 2) throw InvalidArgument("ReacherDemoOptions: per_target must be >= 2");
}

std::string to_string(ReacherMixing m) { return m == ReacherMixing::kPerStep ? "per-step" : "per-trajectory"; }

Demonstrations make_reacher_demos(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                  std::uint64_t seed, const ReacherDemoOptions& o, std::vector<double>* expert_fraction) {
  o.validate();
  Demonstrations out;
  if (expert_fraction) expert_fraction->clear();
  for (int target = 0; target < 2; ++target) {
    const algo::SacActor& expert = target == 0 ? red : yellow;
    algo::MlpWorkspace ws;
    for (int i = 0; i < o.per_target; ++i) {
      const double p = o.p_max - (o.p_max - o.p_min) * i / static_cast<double>(o.per_target - 1);
      Rng rng = Rng::child(seed, 100ULL * target + static_cast<std::uint64_t>(i));
      const bool expert_episode = o.mixing == ReacherMixing::kPerTrajectory && rng.uniform() < p;
      int expert_steps = 0;
      const auto act = [&](const float* obs, float* a) {
        const bool use_expert = o.mixing == ReacherMixing::kPerStep ? rng.uniform() < p : expert_episode;
        expert_steps += use_expert ? 1 : 0;
        if (use_expert) {
          if (o.sampled_expert)
            expert.sample(obs, a, rng, ws);
          else
            expert.act(obs, a, ws);
        } else {
          a[0] = static_cast<float>(2 * rng.uniform() - 1);
          a[1] = static_cast<float>(2 * rng.uniform() - 1);
        }
      };
      out.trajectories.push_back(env::rollout(env, Rng::child(seed, 1000ULL + 100ULL * target + i).next_u64(), act));
      if (expert_fraction) expert_fraction->push_back(expert_steps / static_cast<double>(out.trajectories.back().steps));
      out.labels.push_back(target == 0 ? "red" : "yellow");
      out.ids.push_back(out.labels.back() + "-" + std::to_string(i));
    }
  }
  return out;
}

ReacherCalibrationPoint reacher_calibration_point(const env::Reacher& env, const algo::SacActor& red,
                                                  const algo::SacActor& yellow, const ReacherDemoOptions& options,
                                                  std::uint64_t seed, int pairs) {
  if (pairs < 1) throw InvalidArgument("reacher_calibration_point: pairs must be >= 1");
  ReacherCalibrationPoint point;
  point.options = options;
  std::vector<double> avgs;
  for (int r = 0; r < pairs; ++r) {
    const std::uint64_t s = seed + 2ULL * static_cast<std::uint64_t>(r);
    const Demonstrations train = make_reacher_demos(env, red, yellow, s, options);
    const Demonstrations test = make_reacher_demos(env, red, yellow, s + 1, options);
    const DemonstrationStatistics st =
        demonstration_statistics(env::feature_set(env, train.trajectories), train.labels, env::feature_set(env, test.trajectories));
    if (r == 0) {
      point.mean = st;
      point.mean.pareto_min = point.mean.pareto_avg = point.mean.pareto_max = 0;
      std::fill(point.mean.correlation.begin(), point.mean.correlation.end(), 0.0);
      std::fill(point.mean.undominated.begin(), point.mean.undominated.end(), 0.0);
    }
    avgs.push_back(st.pareto_avg);
    point.mean.pareto_min += st.pareto_min / pairs;
    point.mean.pareto_avg += st.pareto_avg / pairs;
    point.mean.pareto_max += st.pareto_max / pairs;
    for (std::size_t m = 0; m < st.modes.size(); ++m) {
      point.mean.correlation[m] += st.correlation[m] / pairs;
      point.mean.undominated[m] += st.undominated[m] / pairs;
    }
  }
  for (double a : avgs) point.avg_sd += (a - point.mean.pareto_avg) * (a - point.mean.pareto_avg) / pairs;
  point.avg_sd = std::sqrt(point.avg_sd);
  point.distance = std::abs(point.mean.pareto_min - kPaperDemonstrationsRow[0]) +
                   std::abs(point.mean.pareto_avg - kPaperDemonstrationsRow[1]) +
                   std::abs(point.mean.pareto_max - kPaperDemonstrationsRow[2]);
  return point;
}

std::vector<ReacherCalibrationPoint> calibrate_reacher_demos(const env::Reacher& env, const algo::SacActor& red,
                                                             const algo::SacActor& yellow,
                                                             const std::vector<std::pair<double, double>>& schedules,
                                                             std::uint64_t seed, int pairs) {
  if (pairs < 1) throw InvalidArgument("calibrate_reacher_demos: pairs must be >= 1");
  std::vector<ReacherDemoOptions> grid;
  for (const auto& [p_max, p_min] : schedules)
    for (ReacherMixing mixing : {ReacherMixing::kPerStep, ReacherMixing::kPerTrajectory})
      for (bool sampled : {false, true}) grid.push_back({p_max, p_min, mixing, sampled});
  std::vector<ReacherCalibrationPoint> out(grid.size());
  // the grid points are independent: one per task of the shared queue
  run_in_parallel(grid.size(), 0, [&](std::size_t g) { out[g] = reacher_calibration_point(env, red, yellow, grid[g], seed, pairs); });
  // the rule, declared before looking: degradation must worsen both features within each mode (positive
  // correlation), then the nearest Demonstrations row to the paper's
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a.eligible() != b.eligible()) return a.eligible();
    return a.distance < b.distance;
  });
  return out;
}

double paper_row_distance(const DemonstrationStatistics& s) {
  return std::max({std::abs(s.pareto_min - kPaperDemonstrationsRow[0]) / 0.05,
                   std::abs(s.pareto_avg - kPaperDemonstrationsRow[1]) / 0.05,
                   std::abs(s.pareto_max - kPaperDemonstrationsRow[2]) / 0.06});
}

PaperLikeReacherLayout paper_like_reacher_layout(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow) {
  PaperLikeReacherLayout out;
  // the experts alone: 100 demonstrations each
  ReacherDemoOptions experts;
  experts.p_max = experts.p_min = 1.0;
  experts.per_target = 100;
  const Demonstrations e = make_reacher_demos(env, red, yellow, 0, experts);
  std::vector<Vector> r, y;
  for (std::size_t i = 0; i < e.trajectories.size(); ++i)
    (e.labels[i] == "red" ? r : y).push_back(e.trajectories[i].features);
  const auto dominates = [](const Vector& a, const Vector& b) { return (a.array() <= b.array()).all(); };
  for (const Vector& a : r)
    for (const Vector& b : y) {
      out.red_dominates_yellow += dominates(a, b) ? 1.0 : 0.0;
      out.yellow_dominates_red += dominates(b, a) ? 1.0 : 0.0;
    }
  const double pairs = static_cast<double>(r.size() * y.size());
  out.red_dominates_yellow /= pairs;
  out.yellow_dominates_red /= pairs;
  std::vector<std::pair<double, double>> shared;
  for (double p : {0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95}) shared.emplace_back(p, p);
  out.grid = calibrate_reacher_demos(env, red, yellow, shared, 1000, 5);
  for (auto& g : out.grid) g.distance = paper_row_distance(g.mean);
  // docs/data.md's order: the grid's (p, mixing, action) as calibrate_reacher_demos built it, then the rule
  std::vector<ReacherCalibrationPoint> ordered = out.grid;
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.options.p_max, a.options.mixing, a.options.sampled_expert) <
           std::tuple(b.options.p_max, b.options.mixing, b.options.sampled_expert);
  });
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.avg_sd < b.avg_sd;
  });
  out.grid = std::move(ordered);
  return out;
}

std::string paper_like_reacher_csv(const PaperLikeReacherLayout& layout) {
  std::string t = fmt::format("# cross-mode dominance of the experts: red over yellow {:.4f}, yellow over red {:.4f}\n",
                              layout.red_dominates_yellow, layout.yellow_dominates_red);
  t += "p,mixing,sampled_expert,pareto_min,pareto_avg,pareto_max,pareto_avg_sd,distance\n";
  for (const auto& g : layout.grid)
    t += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", g.options.p_max, to_string(g.options.mixing),
                     g.options.sampled_expert ? 1 : 0, g.mean.pareto_min, g.mean.pareto_avg, g.mean.pareto_max, g.avg_sd,
                     g.distance);
  return t;
}

PaperLikeReacherReport write_paper_like_reacher(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                                const std::string& dir) {
  PaperLikeReacherReport r;
  r.layout = paper_like_reacher_layout(env, red, yellow);
  if (!r.layout.eligible())
    throw InvalidArgument(fmt::format("paper-like reacher: the experts dominate each other's rollouts ({:.4f} / {:.4f}); "
                                      "docs/data.md's rule excludes this layout",
                                      r.layout.red_dominates_yellow, r.layout.yellow_dominates_red));
  r.chosen = r.layout.grid.front();
  for (int i = 0; i < 5; ++i) {
    ReacherCalibrationPoint p = reacher_calibration_point(env, red, yellow, r.chosen.options, 2000 + 2ULL * i, 1);
    p.distance = paper_row_distance(p.mean);
    r.replicated_distance += p.distance / 5;
    r.replications.push_back(std::move(p));
  }
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/calibration.csv", paper_like_reacher_csv(r.layout));
  std::string rep = "training_seed,withheld_seed,pareto_min,pareto_avg,pareto_max,distance\n";
  for (std::size_t i = 0; i < r.replications.size(); ++i) {
    const auto& p = r.replications[i];
    rep += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", 2000 + 2 * i, 2001 + 2 * i, p.mean.pareto_min, p.mean.pareto_avg,
                       p.mean.pareto_max, p.distance);
  }
  write_file_atomic(dir + "/replication.csv", rep);
  write_demonstrations(make_reacher_demos(env, red, yellow, kReacherTrainingSeed, r.chosen.options), env, dir, "demos");
  write_demonstrations(make_reacher_demos(env, red, yellow, kReacherWithheldSeed, r.chosen.options), env, dir, "demos_withheld");
  for (const char* f : {"calibration.csv", "replication.csv", "demos.csv", "demos_steps.csv", "demos_withheld.csv",
                        "demos_withheld_steps.csv"})
    r.files.push_back(dir + "/" + f);
  return r;
}

std::vector<std::pair<double, double>> reacher_calibration_schedules() {
  std::vector<std::pair<double, double>> s{{1.0, 0.0}, {1.0, 0.2}, {1.0, 0.5}, {1.0, 0.7}, {0.9, 0.5}, {0.9, 0.7}, {0.8, 0.2},
                                           {0.8, 0.5}, {0.8, 0.6}, {0.6, 0.0}};
  for (double p : {0.3, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95}) s.emplace_back(p, p);  // one shared p
  return s;
}

std::string calibration_csv(const std::vector<ReacherCalibrationPoint>& points) {
  std::string t = "p_max,p_min,mixing,expert_action,pareto_min,pareto_avg,pareto_max,correlation_red,correlation_yellow,"
                  "undominated_red,undominated_yellow,distance,eligible\n";
  for (const auto& p : points)
    t += fmt::format("{},{},{},{},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{}\n", p.options.p_max, p.options.p_min,
                     to_string(p.options.mixing), p.options.sampled_expert ? "sampled" : "mean", p.mean.pareto_min,
                     p.mean.pareto_avg, p.mean.pareto_max, p.mean.correlation.at(0), p.mean.correlation.at(1),
                     p.mean.undominated.at(0), p.mean.undominated.at(1), p.distance, p.eligible() ? 1 : 0);
  return t;
}

GenerateReport generate_reacher_data(const GenerateOptions& o) {
  o.validate();
  ReacherDemoOptions demos;
  demos.p_max = o.p_max;
  demos.p_min = o.p_min;
  demos.mixing = o.per_step ? ReacherMixing::kPerStep : ReacherMixing::kPerTrajectory;
  demos.sampled_expert = o.sampled_expert;
  demos.validate();  // before any expert trains
  if (o.paper_like && o.layout <= 0) throw InvalidArgument("--paper-like: reacher needs --layout (docs/data.md's symmetric targets)");
  GenerateReport r;
  const std::string dir = o.out.empty() ? std::string("data/") + env::kReacherName : o.out;
  // --paper-like writes nothing into <out> itself: its set, experts and checks go to <out>/paper_like
  const std::string into = o.paper_like ? dir + "/" + kReacherPaperLikeDir : dir;
  std::filesystem::create_directories(into);
  const env::Reacher env(o.layout > 0 ? env::symmetric_reacher_layout(o.layout) : env::ReacherSpec{});
  std::vector<algo::SacActor> experts;
  std::string report = "target,episode,final_distance\n";
  for (int target = 0; target < 2; ++target) {
    const char* name = target == 0 ? "red" : "yellow";
    const std::string file = std::string("/expert_") + name + ".json";
    if (o.reuse_experts) {
      experts.push_back(algo::SacActor::load((o.experts_dir.empty() ? into : o.experts_dir) + file));
    } else {
      ExpertCheckpoints checkpoints;
      if (o.checkpoint_every > 0 || o.resume) {
        std::filesystem::create_directories(into + "/checkpoints");
        checkpoints.path = into + "/checkpoints/sac_" + name + ".json";
        checkpoints.every = o.checkpoint_every;
        checkpoints.resume = o.resume && std::filesystem::exists(checkpoints.path);
      }
      const std::string what = std::string("SAC expert ") + name;
      auto trained = train_reacher_expert(env, target, o.seed + static_cast<std::uint64_t>(target), o.expert_steps,
                                          [&](const algo::SacProgress& p) {
                                            if (o.on_progress)
                                              o.on_progress(what, p.step, o.expert_steps,
                                                            fmt::format("return {:.2f}  alpha {:.3f}", p.last_return, p.alpha));
                                          },
                                          checkpoints);
      if (o.on_progress) o.on_progress(what, o.expert_steps, o.expert_steps, "");
      trained.actor.save(into + file);
      r.files.push_back(into + file);
      experts.push_back(std::move(trained.actor));
    }
    const auto d = expert_final_distances(env, experts.back(), target, 100, 99);
    for (std::size_t e = 0; e < d.size(); ++e) report += fmt::format("{},{},{:.6f}\n", name, e, d[e]);
    std::vector<double> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    r.messages.push_back(fmt::format("expert {}: final distance median {:.4f}, 90% {:.4f}, max {:.4f} (100 episodes)", name,
                                     sorted[50], sorted[90], sorted.back()));
  }
  write_file_atomic(into + "/expert_final_distances.csv", report);
  r.files.push_back(into + "/expert_final_distances.csv");
  if (o.calibrate) {
    const auto grid = calibrate_reacher_demos(env, experts[0], experts[1], reacher_calibration_schedules(), 1000, 5);
    write_file_atomic(dir + "/calibration.csv", calibration_csv(grid));
    const auto& best = grid.front();
    r.messages.push_back(fmt::format("calibration: {} nearest to the paper's Demonstrations row (0, .144, .333): p {}..{}, {}, {} "
                                     "expert actions: Pareto {:.3f} / {:.3f} / {:.3f}; wrote {}/calibration.csv",
                                     best.eligible() ? "the eligible point (positive within-mode correlations)"
                                                     : "no eligible point; the point",
                                     best.options.p_max, best.options.p_min, to_string(best.options.mixing),
                                     best.options.sampled_expert ? "sampled" : "mean", best.mean.pareto_min, best.mean.pareto_avg,
                                     best.mean.pareto_max, dir));
    r.files.push_back(dir + "/calibration.csv");
  }
  if (o.paper_like) {
    // the set beside the experts it was drawn from
    if (o.reuse_experts) {
      experts[0].save(into + "/expert_red.json");
      experts[1].save(into + "/expert_yellow.json");
    }
    const PaperLikeReacherReport p = write_paper_like_reacher(env, experts[0], experts[1], into);
    const auto& best = p.chosen;
    r.messages.push_back(fmt::format(
        "paper-like: cross-mode dominance of the experts {:.4f} / {:.4f}; nearest shared p {}, {}, {} expert actions: Pareto "
        "{:.3f} / {:.3f} / {:.3f} (d = {:.2f}); replicated over 5 pairs: mean d = {:.2f}",
        p.layout.red_dominates_yellow, p.layout.yellow_dominates_red, best.options.p_max, to_string(best.options.mixing),
        best.options.sampled_expert ? "sampled" : "mean", best.mean.pareto_min, best.mean.pareto_avg, best.mean.pareto_max,
        best.distance, p.replicated_distance));
    r.files.insert(r.files.end(), p.files.begin(), p.files.end());
    r.messages.push_back(fmt::format("wrote {}", fmt::join(r.files, ", ")));
    return r;
  }
  write_demonstrations(make_reacher_demos(env, experts[0], experts[1], o.seed, demos), env, dir, "demos");
  write_demonstrations(make_reacher_demos(env, experts[0], experts[1], o.seed + 1, demos), env, dir, "demos_withheld");
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_withheld.csv", "demos_withheld_steps.csv"})
    r.files.push_back(dir + "/" + f);
  r.messages.push_back("wrote " + dir + (o.experts_dir.empty() ? "/expert_red.json, expert_yellow.json, " : "/") +
                       "expert_final_distances.csv, demos.csv, demos_withheld.csv (seed + 1) and their _steps.csv");
  return r;
}

}  // namespace psd::experiments
