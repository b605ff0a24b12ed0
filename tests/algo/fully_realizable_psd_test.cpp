#include "psd/algo/fully_realizable_psd.hpp"

#include <gtest/gtest.h>

#include "ot/clp_reference.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::algo {

TEST(FullyRealizablePsd, PrunesDominatedCandidatesAndMatchesClp) {
  Matrix cand(4, 2), demo(3, 2);
  cand << 1, 5, 3, 3, 4, 4, 5, 1;  // (4, 4) is dominated by (3, 3)
  demo << 2, 7, 4, 5, 7, 2;
  const SampleSet candidates(cand), demos(demo);
  const auto r = fit_fully_realizable(candidates, demos, Sense::kCost);
  EXPECT_EQ(r.kept, (std::vector<int>{0, 1, 3}));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.imitator.weights().sum(), 1.0, 1e-12);
  // the same QP through Clp
  const Matrix cost = dominance::subdominance_matrix(candidates.subset(r.kept), demos, Vector::Ones(2), 0.5, Sense::kCost);
  const auto qp = test::clp_transport(Vector(), demos.weights(), cost, 1e-3, /*marginal_regularizer=*/true);
  ASSERT_TRUE(qp.optimal);
  EXPECT_NEAR(r.objective, qp.objective, 1e-7);
  // every demonstration is Pareto-dominated by a kept candidate, so the
  // imitator covers all three with positive mass
  EXPECT_GT(r.imitator.weights().minCoeff(), 0.0);
}

}  // namespace psd::algo
