#include "experiments/policy_tables.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace psd::experiments {

namespace {
PolicyRow row(const std::string& method, double strict, double average) {
  PolicyRow r;
  r.method = method;
  r.strict_rate = strict;
  r.pareto_avg = average;
  r.first_order = {0.0};
  return r;
}
}  // namespace

TEST(PolicyTables, ABimodalCellShowsItsMedianAndIqmBesideTheMean) {
  // strict rates of four seeds near 0 and one near 1: the mean (0.2) describes no seed; the sd by
  // hand: sqrt(((-.2)^2 + (-.18)^2 + .77^2 + (-.19)^2 + (-.2)^2) / 5) = sqrt(0.14828) = 0.3851
  std::vector<std::vector<PolicyRow>> per_seed;
  for (double strict : {0.0, 0.02, 0.97, 0.01, 0.0}) per_seed.push_back({row("PSD", strict, 0.30)});
  const std::vector<PolicyRow> mean = mean_over_seeds(per_seed);
  ASSERT_EQ(mean.size(), 1u);
  const PolicyRow& psd = mean[0];
  EXPECT_DOUBLE_EQ(psd.strict_rate, 0.2);
  EXPECT_DOUBLE_EQ(psd.median.strict_rate, 0.01);
  EXPECT_DOUBLE_EQ(psd.iqm.strict_rate, 0.01);  // the middle three of five, 0, 0.01, 0.02
  EXPECT_DOUBLE_EQ(psd.low.strict_rate, 0.0);
  EXPECT_DOUBLE_EQ(psd.high.strict_rate, 0.97);
  EXPECT_TRUE(bimodal(psd, &PolicyStats::strict_rate));
  EXPECT_FALSE(bimodal(psd, &PolicyStats::pareto_avg));  // every seed at 0.30
  EXPECT_EQ(seeds_cell(psd, &PolicyStats::strict_rate), "0.200 ± 0.385 (median 0.010, IQM 0.010)");
  EXPECT_EQ(seeds_cell(psd, &PolicyStats::pareto_avg), "0.300 ± 0.000");
  const std::string md = table_markdown(mean, {"f"}, "share");
  EXPECT_NE(md.find("| PSD | 0.000 ± 0.000 | 0.300 ± 0.000 | 0.000 ± 0.000 | 0.000 ± 0.000 | 0.200 ± 0.385 (median 0.010, IQM 0.010) |"),
            std::string::npos)
      << md;
  // one seed: no interval, nothing bimodal
  const PolicyRow single = mean_over_seeds({{row("PSD", 0.97, 0.3)}})[0];
  EXPECT_FALSE(bimodal(single, &PolicyStats::strict_rate));
  EXPECT_EQ(seeds_cell(single, &PolicyStats::strict_rate), "0.970");
}

}  // namespace psd::experiments
