#include "psd/env/reacher.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace psd::env {

TEST(Reacher, ModelLoadsAndTheFingertipAtZeroAnglesIsAtFullReach) {
  const Reacher r;
  auto s = r.new_state();
  float obs[10];
  r.reset(*s, 0, obs);
  r.set_joints(*s, 0, 0, 0, 0);
  double xy[2];
  r.position(*s, xy);
  EXPECT_NEAR(xy[0], 0.21, 1e-9);
  EXPECT_NEAR(xy[1], 0.0, 1e-9);
  r.set_joints(*s, M_PI / 2, 0, 0, 0);
  r.position(*s, xy);
  EXPECT_NEAR(xy[0], 0.0, 1e-9);
  EXPECT_NEAR(xy[1], 0.21, 1e-9);
}

TEST(Reacher, ZeroActionFromRestStaysAtRest) {
  const Reacher r;
  auto s = r.new_state();
  float obs[10];
  double f[2] = {0, 0};
  r.reset(*s, 0, obs);
  r.set_joints(*s, 0.3, -0.5, 0, 0);
  const float zero[2] = {0, 0};
  for (int t = 0; t < 20; ++t) r.step(*s, zero, obs, f);
  double q[4];
  r.joints(*s, q);
  EXPECT_NEAR(q[0], 0.3, 1e-9);
  EXPECT_NEAR(q[1], -0.5, 1e-9);
  EXPECT_NEAR(q[2], 0.0, 1e-9);
}

TEST(Reacher, TorquesTurnTheJointsTheirWayAndFeaturesSumDistances) {
  const Reacher r;
  auto s = r.new_state();
  float obs[10];
  double f[2] = {0, 0};
  r.reset(*s, 0, obs);
  r.set_joints(*s, 0, 0, 0, 0);
  const float push[2] = {1.0f, -1.0f};
  double expected_red = 0;
  for (int t = 0; t < 5; ++t) {
    r.step(*s, push, obs, f);
    double xy[2];
    r.position(*s, xy);
    expected_red += std::hypot(xy[0] - r.spec().red[0], xy[1] - r.spec().red[1]);
  }
  double q[4];
  r.joints(*s, q);
  EXPECT_GT(q[0], 0.0);  // positive torque on joint 0 turns it counterclockwise
  EXPECT_LT(q[1], 0.0);
  EXPECT_NEAR(f[0], expected_red, 1e-12);
  EXPECT_EQ(s->t, 5);
  // observation layout: fingertip minus red target
  double xy[2];
  r.position(*s, xy);
  EXPECT_NEAR(obs[6], xy[0] - r.spec().red[0], 1e-6);
}

TEST(Reacher, EpisodesTruncateAfterFiftyActionsAndResetIsSeeded) {
  const Reacher r;
  auto a = r.new_state(), b = r.new_state();
  float oa[10], ob[10];
  r.reset(*a, 42, oa);
  r.reset(*b, 42, ob);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(oa[i], ob[i]);
  double f[2] = {0, 0};
  const float zero[2] = {0, 0};
  StepOutcome out;
  for (int t = 0; t < 50; ++t) out = r.step(*a, zero, oa, f);
  EXPECT_TRUE(out.truncated);
  EXPECT_THROW(Reacher(ReacherSpec{{0.5, 0.0}, {0.1, 0.1}}), std::exception);  // unreachable target
}

}  // namespace psd::env
