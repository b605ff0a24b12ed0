#include "psd/experiments/aggregate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "psd/core/error.hpp"
#include "psd/stats/stats.hpp"

namespace psd::experiments {

namespace {
std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}
const AggregateCell& cell(const AggregateReport& r, const std::string& method, const std::string& metric) {
  for (const auto& c : r.cells)
    if (c.method == method && c.metric == metric) return c;
  throw std::runtime_error("no cell " + method + "/" + metric);
}
}  // namespace

TEST(Aggregate, PerSeedTablesGiveEstimatesIntervalsAndPairedDifferences) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_aggregate").string();
  std::filesystem::remove_all(dir);
  // three seeds of a two-learner table, with the spread and paper columns a Table 2 file has
  std::vector<std::string> files;
  const double psd[] = {0.30, 0.40, 0.35}, gail[] = {0.10, 0.20, 0.05};
  for (int s = 0; s < 3; ++s)
    files.push_back(write(dir, "table2_x_seed_" + std::to_string(s) + ".csv",
                          "method,pareto_avg,pareto_avg_sd,paper_pareto_avg,seeds,reading\n"
                          "PSD," + std::to_string(psd[s]) + ",0,0.326,1,headline\n"
                          "GAIL," + std::to_string(gail[s]) + ",0,nan,1,headline\n"));
  AggregateOptions o;
  o.inputs = files;
  o.out_dir = dir + "/out";
  const AggregateReport r = aggregate(o);
  EXPECT_EQ(r.metrics, std::vector<std::string>{"pareto_avg"});  // not the spread, the count or the paper's values
  EXPECT_EQ(r.methods, (std::vector<std::string>{"PSD", "GAIL"}));
  ASSERT_EQ(r.seeds.size(), 3u);
  const AggregateCell& g = cell(r, "GAIL", "pareto_avg");
  EXPECT_NEAR(g.mean, (0.10 + 0.20 + 0.05) / 3, 1e-12);
  EXPECT_NEAR(g.median, 0.10, 1e-12);
  EXPECT_NEAR(g.iqm, g.mean, 1e-12);  // n = 3: nothing cut
  EXPECT_LE(g.mean_low, g.mean);
  EXPECT_GE(g.mean_high, g.mean);
  EXPECT_NEAR(g.difference, g.mean - (0.30 + 0.40 + 0.35) / 3, 1e-12);
  EXPECT_LT(g.difference_high, 0);                   // behind PSD on every seed
  EXPECT_DOUBLE_EQ(g.probability_of_improvement, 0);  // never above PSD's
  EXPECT_TRUE(std::isnan(cell(r, "PSD", "pareto_avg").difference));
  for (const char* f : {"aggregate.csv", "aggregate.md", "aggregate.png", "aggregate.svg"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/" + f)) << f;
  // the long format: a seed column, one file
  const std::string longform = write(dir, "long.csv", "seed,learner,score\n0,a,1\n1,a,2\n0,b,0\n1,b,0\n");
  AggregateOptions l;
  l.inputs = {longform};
  l.reference = "b";
  const AggregateReport lr = aggregate(l);
  EXPECT_NEAR(cell(lr, "a", "score").mean, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(cell(lr, "a", "score").probability_of_improvement, 1.0);
  // refusals: a learner without every seed, a file without seeds, an unknown metric or reference
  l.inputs = {write(dir, "gap.csv", "seed,learner,score\n0,a,1\n1,a,2\n0,b,0\n")};
  EXPECT_THROW(aggregate(l), InputError);
  l.inputs = {write(dir, "noseed.csv", "learner,score\na,1\n")};
  EXPECT_THROW(aggregate(l), InputError);
  l.inputs = {longform};
  l.metrics = {"speed"};
  EXPECT_THROW(aggregate(l), InvalidArgument);
  l.metrics = {};
  l.reference = "c";
  EXPECT_THROW(aggregate(l), InvalidArgument);
  l.inputs = {write(dir, "ragged.csv", "seed,learner,score\n0,a\n")};
  l.reference = "auto";  // no PSD in the inputs: no differences
  try {
    aggregate(l);
    ADD_FAILURE() << "a ragged row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv:2"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace psd::experiments
