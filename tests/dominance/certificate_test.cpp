#include "psd/dominance/certificate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/dominance/match.hpp"

namespace psd::dominance {

namespace {
SampleSet column(std::initializer_list<double> values, std::initializer_list<double> weights = {}) {
  Matrix f(static_cast<Eigen::Index>(values.size()), 1);
  Eigen::Index i = 0;
  for (double v : values) f(i++, 0) = v;
  Vector w(static_cast<Eigen::Index>(weights.size()));
  i = 0;
  for (double v : weights) w[i++] = v;
  return SampleSet(f, w);
}

// Every finite support point of the shifted distribution with its mass.
struct Atoms {
  Matrix points;
  Vector mass;
};
Atoms all_atoms(const ShiftedDistribution& s) {
  Atoms a;
  const Eigen::Index r = s.points.rows(), u = s.unreachable_points.rows();
  a.points.resize(r + u, s.points.cols());
  a.mass.resize(r + u);
  if (r > 0) a.points.topRows(r) = s.points;
  if (u > 0) a.points.bottomRows(u) = s.unreachable_points;
  a.mass << s.mass, s.unreachable_mass;
  return a;
}

// CMF of weighted rows at g, by definition: the mass of the rows <= g in every coordinate
double cmf_at(const Matrix& rows, const Vector& w, const Eigen::RowVectorXd& g) {
  double sum = 0;
  for (Eigen::Index j = 0; j < rows.rows(); ++j)
    if ((rows.row(j).array() <= g.array()).all()) sum += w[j];
  return sum;
}

// the grid of the demos' distinct coordinates, as a list of points
std::vector<Eigen::RowVectorXd> grid_of(const Matrix& d) {
  std::vector<std::vector<double>> axis(static_cast<std::size_t>(d.cols()));
  for (Eigen::Index c = 0; c < d.cols(); ++c) {
    auto& a = axis[static_cast<std::size_t>(c)];
    for (Eigen::Index j = 0; j < d.rows(); ++j) a.push_back(d(j, c));
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<Eigen::RowVectorXd> grid(1, Eigen::RowVectorXd(d.cols()));
  for (Eigen::Index c = 0; c < d.cols(); ++c) {
    std::vector<Eigen::RowVectorXd> next;
    for (const auto& g : grid)
      for (double v : axis[static_cast<std::size_t>(c)]) {
        Eigen::RowVectorXd h = g;
        h[c] = v;
        next.push_back(h);
      }
    grid = next;
  }
  return grid;
}

// random demos on a few levels per feature (ties on purpose), uniform weights
Matrix random_demos(int n, int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(0, 5);
  Matrix d(n, k);
  for (int j = 0; j < n; ++j)
    for (int c = 0; c < k; ++c) d(j, c) = level(rng) * 0.5;
  return d;
}
}  // namespace

// docs/math.md's worked example: rewards 1, 2, 3 (uniform), epsilon 0.2
TEST(Certificate, OneDimensionalShiftByHand) {
  const auto s = shifted_distribution(column({2, 1, 3}), 0.2, Sense::kReward);
  ASSERT_EQ(s.points.rows(), 3);
  EXPECT_EQ(s.points(0, 0), 1);
  EXPECT_EQ(s.points(2, 0), 3);
  EXPECT_NEAR(s.mass[0], 1.0 / 3 - 0.2, 1e-15);  // [F - eps]_+ at the lowest value
  EXPECT_NEAR(s.mass[1], 1.0 / 3, 1e-15);
  EXPECT_NEAR(s.mass[2], 1.0 / 3, 1e-15);
  EXPECT_NEAR(s.unrealizable_mass, 0.2, 1e-15);  // the epsilon at the unreachable best value
  EXPECT_EQ(s.extra_shift, 0.0);
  EXPECT_EQ(s.grid_points, 3);
}

TEST(Certificate, OneDimensionalDominatorIsCertifiedAndAnEmpiricalDominatorIsNot) {
  const SampleSet demos = column({1, 2, 3});
  // the unrealizable 0.2 goes to the best demonstration (3): beating the
  // shifted distribution needs P(r >= 3) >= 1/3 + 0.2 and P(r >= 2) >= 2/3 + 0.2
  const auto strong = certify_generalization(column({3, 2}, {0.6, 0.4}), demos, 0.2, Sense::kReward);
  EXPECT_TRUE(strong.certified);
  EXPECT_EQ(strong.matched_value, 0.0);
  EXPECT_EQ(strong.worst_case_demo, 2);
  EXPECT_NEAR(strong.confidence, std::max(0.0, 1 - 3 * std::exp(-2 * 3 * 0.04)), 1e-15);
  const SampleSet weak = column({3, 2}, {0.5, 0.5});
  // it dominates the demonstrations themselves (matched subdominance 0) ...
  EXPECT_EQ(match(weak, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(1), 0.0, Sense::kReward}).value, 0.0);
  // ... but not the epsilon-shifted distribution
  const auto c = certify_generalization(weak, demos, 0.2, Sense::kReward);
  EXPECT_FALSE(c.certified);
  EXPECT_NEAR(c.matched_value, (1.0 / 3 + 0.2 - 0.5) * 1.0, 1e-12);  // the missing mass at 3, one unit short
}

TEST(Certificate, CostSenseIsTheRewardSenseNegated) {
  const auto r = certify_generalization(column({3, 2}, {0.6, 0.4}), column({1, 2, 3}), 0.2, Sense::kReward);
  const auto c = certify_generalization(column({-3, -2}, {0.6, 0.4}), column({-1, -2, -3}), 0.2, Sense::kCost);
  EXPECT_EQ(r.certified, c.certified);
  EXPECT_EQ(r.matched_value, c.matched_value);
  EXPECT_EQ(r.unrealizable_mass, c.unrealizable_mass);
}

TEST(Certificate, TwoDimensionalUnrealizableCornerIsSetApart) {
  // rewards (1, 0) and (0, 1): the shifted CMF puts epsilon at (1, 1), which
  // no demonstration reaches (unrealizable), and epsilon at infinity
  Matrix d(2, 2);
  d << 1, 0, 0, 1;
  const SampleSet demos(d);
  const auto s = shifted_distribution(demos, 0.1, Sense::kReward);
  ASSERT_EQ(s.points.rows(), 2);
  EXPECT_NEAR(s.mass.sum(), 0.8, 1e-15);
  EXPECT_NEAR(s.unrealizable_mass, 0.2, 1e-15);
  Matrix best(1, 2);
  best << 1, 1;
  EXPECT_TRUE(certify_generalization(SampleSet(best), demos, 0.1, Sense::kReward).certified);
  // the demonstrations themselves: the worst case puts 0.2 more on one of them
  const auto self = certify_generalization(demos, demos, 0.1, Sense::kReward);
  EXPECT_FALSE(self.certified);
  EXPECT_NEAR(self.matched_value, 0.1, 1e-12);
}

// K = 2: [F^N - eps]_+ is a CMF, and the masses must be its finite
// differences H(g) - H(g - e1) - H(g - e2) + H(g - e1 - e2), computed here
// from the definition of the CMF at every grid point
TEST(Certificate, TwoDimensionalMassesAreTheFiniteDifferencesOfTheShiftedCmf) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Matrix d = random_demos(15, 2, seed);
    const SampleSet demos(d);
    const double eps = 0.05 * seed;
    const auto s = shifted_distribution(demos, eps, Sense::kReward);
    EXPECT_EQ(s.extra_shift, 0.0);
    const Atoms atoms = all_atoms(s);
    const auto grid = grid_of(d);
    const Vector w = demos.weights();
    for (const auto& g : grid) {
      auto shifted = [&](double dx, double dy) {
        Eigen::RowVectorXd h = g;
        h[0] -= dx;
        h[1] -= dy;
        return std::max(cmf_at(d, w, h) - eps, 0.0);
      };
      // the grid step below g in each coordinate (0.5 apart; below the grid the CMF is 0)
      const double diff = shifted(0, 0) - shifted(0.5, 0) - shifted(0, 0.5) + shifted(0.5, 0.5);
      double m = 0;
      for (Eigen::Index i = 0; i < atoms.points.rows(); ++i)
        if ((atoms.points.row(i).array() == g.array()).all()) m += atoms.mass[i];
      EXPECT_NEAR(m, diff, 1e-13) << "seed " << seed << " at " << g;
    }
    EXPECT_NEAR(atoms.mass.sum() + s.unrealizable_mass - atoms.mass.tail(s.unreachable_points.rows()).sum(), 1.0,
                1e-12);
  }
}

// K = 3: the finite differences of [F^N - eps]_+ go negative, so the
// construction must stay a distribution (masses >= 0) whose CMF lies at or
// below [F^N - eps]_+ at every grid point, and be maximal: at every grid
// point some constraint above it is tight, so no mass can be raised there.
TEST(Certificate, ThreeDimensionalShiftIsAMaximalCmfBelowTheShiftedEmpiricalCmf) {
  int below_somewhere = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Matrix d = random_demos(12, 3, seed);
    const SampleSet demos(d);
    const double eps = 0.04 + 0.03 * seed;
    const auto s = shifted_distribution(demos, eps, Sense::kReward);
    const Atoms atoms = all_atoms(s);
    ASSERT_GT(atoms.mass.size(), 0);
    EXPECT_GE(atoms.mass.minCoeff(), 0.0);
    EXPECT_NEAR(atoms.mass.sum() + eps + s.extra_shift, 1.0, 1e-12);
    EXPECT_NEAR(s.unrealizable_mass, eps + s.extra_shift + s.unreachable_mass.sum(), 1e-12);
    const auto grid = grid_of(d);
    const Vector w = demos.weights();
    std::vector<double> slack;
    for (const auto& g : grid) {
      const double h = std::max(cmf_at(d, w, g) - eps, 0.0);
      slack.push_back(h - cmf_at(atoms.points, atoms.mass, g));
      EXPECT_GE(slack.back(), -1e-12) << "seed " << seed << ": CMF above [F - eps]_+ at " << g;
    }
    for (std::size_t i = 0; i < grid.size(); ++i) {
      double tightest = 1;
      for (std::size_t j = 0; j < grid.size(); ++j)
        if ((grid[j].array() >= grid[i].array()).all()) tightest = std::min(tightest, slack[j]);
      EXPECT_LE(tightest, 1e-12) << "seed " << seed << ": mass at " << grid[i] << " could be raised";
    }
    if (*std::max_element(slack.begin(), slack.end()) > 1e-9) ++below_somewhere;
  }
  EXPECT_GT(below_somewhere, 0);  // the instances do exercise K >= 3's case: G < [F - eps]_+ somewhere
}

TEST(Certificate, ThreeDimensionalDominatorIsCertifiedAndTheDemonstrationsAreNot) {
  const Matrix d = random_demos(40, 3, 7);
  const SampleSet demos(d);
  Matrix top(1, 3);
  top = d.colwise().maxCoeff();
  const auto c = certify_generalization(SampleSet(top), demos, 0.1, Sense::kReward);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.matched_value, 0.0);
  const auto self = certify_generalization(demos, demos, 0.1, Sense::kReward);
  EXPECT_FALSE(self.certified);
  EXPECT_GT(self.matched_value, 0.0);
  // cost sense: the same instance negated
  const Matrix negated = -d;
  const auto cost = certify_generalization(SampleSet(negated), SampleSet(negated), 0.1, Sense::kCost);
  EXPECT_EQ(cost.certified, self.certified);
  EXPECT_NEAR(cost.matched_value, self.matched_value, 1e-12);
}

TEST(Certificate, RejectsEpsilonOutsideTheUnitInterval) {
  EXPECT_THROW(shifted_distribution(column({1, 2}), 0.0, Sense::kCost), InvalidArgument);
  EXPECT_THROW(shifted_distribution(column({1, 2}), 1.5, Sense::kCost), InvalidArgument);
}

}  // namespace psd::dominance
