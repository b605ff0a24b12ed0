#include "psd/io/plan.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "psd/core/error.hpp"
#include "test_util.hpp"

namespace psd::io {

namespace {

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / ("psd_plan_" + name)).string(); }

dominance::MatchResult regularised() {
  dominance::MatchResult r;
  r.solver = dominance::MatchSolver::kSinkhorn;
  Matrix plan(2, 3);
  plan << 0.25, 1e-20, 0.25, 0.0, 0.5, 3e-13;
  r.plan = dominance::Plan(plan);
  r.row_dual = Vector::Zero(2);
  r.col_dual = Vector::Zero(3);
  return r;
}

dominance::MatchResult exact() {
  dominance::MatchResult r;
  r.solver = dominance::MatchSolver::kExact;
  r.plan = dominance::Plan(2, 3, {{0, 1}, {2, 0}, {0.5, 0.1 + 0.2}});
  r.row_dual = Vector::Zero(2);
  r.col_dual = Vector::Zero(3);
  return r;
}

// the array of a .npy file written by write_plan: shape and values
std::pair<std::string, std::vector<double>> read_npy(const std::string& path) {
  const std::string bytes = test::read_text(path);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header = static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  EXPECT_EQ((10 + header) % 64, 0u) << "the data starts at a multiple of 64 bytes";
  const std::string dict = bytes.substr(10, header);
  std::vector<double> values((bytes.size() - 10 - header) / sizeof(double));
  std::memcpy(values.data(), bytes.data() + 10 + header, values.size() * sizeof(double));
  return {dict, values};
}

}  // namespace

TEST(PlanFile, RegularisedCsvDropsTheEntriesBelowTheThresholdAndSaysHowMuchMass) {
  const std::string path = temp("reg.csv");
  const PlanFileReport r = write_plan(path, regularised());
  EXPECT_EQ(r.entries, 3u);
  EXPECT_DOUBLE_EQ(r.dropped_mass, 1e-20 + 3e-13);
  EXPECT_EQ(test::read_text(path), "i,j,mass\n0,0,0.25\n0,2,0.25\n1,1,0.5\n");
  PlanFileOptions all;
  all.threshold = 0.0;  // every non-zero entry
  EXPECT_EQ(write_plan(path, regularised(), all).entries, 5u);
  EXPECT_EQ(test::read_text(path), "i,j,mass\n0,0,0.25\n0,1,1e-20\n0,2,0.25\n1,1,0.5\n1,2,3e-13\n");
}

TEST(PlanFile, ExactCsvKeepsEveryEntryInShortestRoundTripForm) {
  const std::string path = temp("exact.csv");
  EXPECT_EQ(write_plan(path, exact()).entries, 2u);
  EXPECT_EQ(test::read_text(path), "i,j,mass\n0,2,0.5\n1,0,0.30000000000000004\n");
}

TEST(PlanFile, NpyHoldsTripletsOrTheDenseArray) {
  const std::string path = temp("plan.npy");
  write_plan(path, exact());
  auto [dict, values] = read_npy(path);
  EXPECT_NE(dict.find("'descr': '<f8', 'fortran_order': False, 'shape': (2, 3)"), std::string::npos) << dict;
  EXPECT_EQ(values, (std::vector<double>{0, 2, 0.5, 1, 0, 0.1 + 0.2}));
  PlanFileOptions dense;
  dense.dense = true;
  EXPECT_EQ(write_plan(path, regularised(), dense).entries, 6u);
  std::tie(dict, values) = read_npy(path);
  EXPECT_NE(dict.find("'shape': (2, 3)"), std::string::npos) << dict;
  EXPECT_EQ(values, (std::vector<double>{0.25, 1e-20, 0.25, 0.0, 0.5, 3e-13}));  // untouched, row-major
  write_plan(path, exact(), dense);
  std::tie(dict, values) = read_npy(path);
  EXPECT_EQ(values, (std::vector<double>{0, 0, 0.5, 0.1 + 0.2, 0, 0}));
}

TEST(PlanFile, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const std::string path = temp("refused.csv");
  std::filesystem::remove(path);
  PlanFileOptions o;
  EXPECT_THROW(o.validate(temp("plan.txt"), dominance::MatchSolver::kExact), InvalidArgument);
  o.threshold = 1.0;
  EXPECT_THROW(o.validate(path, dominance::MatchSolver::kSinkhorn), InvalidArgument);
  o.threshold = 1e-9;
  EXPECT_THROW(o.validate(path, dominance::MatchSolver::kExact), InvalidArgument);  // the exact plan is kept whole
  EXPECT_NO_THROW(o.validate(path, dominance::MatchSolver::kQuadratic));
  PlanFileOptions dense;
  dense.dense = true;
  EXPECT_THROW(write_plan(path, exact(), dense), InvalidArgument);  // dense needs .npy
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace psd::io
