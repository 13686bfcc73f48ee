// The pass sampler (Division B): it finds the free receiver and not the marked one, returns
// distinct passes best first, refines by local search, and is deterministic and allocation-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <span>

#include "ai/evaluation/pass_sampler.h"
#include "allocation_counter.h"
#include "test_world.h"

namespace susano::ai {
namespace {

/// Our passer 0 holds the ball at the centre; receiver 1 is free at (1.5, 1.5); receiver 2 at
/// (1.5, -1.5) has an opponent on its lane and one beside it; their keeper is in goal.
WorldState scene() {
  WorldState w = fixture::world(Division::kB);
  w.our_keeper = 9;
  w.ours = {fixture::robot(0, true, Vec2(-0.1, 0.0)), fixture::robot(1, true, Vec2(1.5, 1.5)),
            fixture::robot(2, true, Vec2(1.5, -1.5)), fixture::robot(9, true, Vec2(-4.3, 0.0))};
  w.their_keeper = 5;
  w.theirs = {fixture::robot(3, false, Vec2(0.75, -0.75)),
              fixture::robot(4, false, Vec2(1.8, -1.2)), fixture::robot(5, false, Vec2(4.4, 0.0))};
  return w;
}

TEST(PassSampler, FindsTheFreeReceiver) {
  const WorldState w = scene();
  PassSampler sampler;
  const std::span<const PassRating> passes = sampler.sample(w, fixture::model(), 0u);
  ASSERT_FALSE(passes.empty());
  EXPECT_EQ(passes[0].receiver, 1u);
  for (const PassRating& p : passes) {
    EXPECT_NE(p.receiver, 2u);  // marked: an opponent 0.42 m from it gets there first
    EXPECT_NE(p.receiver, 0u);  // the passer
    EXPECT_NE(p.receiver, 9u);  // our keeper
    EXPECT_GT(p.rating, 0.0);
  }
  // The marked receiver's own spot, rated directly: the opponent beside it wins the ball.
  EXPECT_EQ(rate_pass(w, fixture::model(), w.ball.position, w.ours[2].position, &w.ours[2],
                      PassKind::kStraight)
                .rating,
            0.0);
}

TEST(PassSampler, BestFirstAndDistinct) {
  const WorldState w = scene();
  PassSampler sampler;
  const std::span<const PassRating> passes = sampler.sample(w, fixture::model(), 0u);
  ASSERT_EQ(passes.size(), 3u);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(passes[i - 1].rating, passes[i].rating);
    }
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((passes[i].to - passes[j].to).norm(), sampler.params().min_separation);
    }
  }
}

TEST(PassSampler, LocalSearchOnlyImproves) {
  const WorldState w = scene();
  PassSamplerParams coarse;
  coarse.refine_count = 0;
  PassSampler grid_only(coarse);
  PassSampler refined;
  const double grid_best = grid_only.sample(w, fixture::model(), 0u)[0].rating;
  const double refined_best = refined.sample(w, fixture::model(), 0u)[0].rating;
  EXPECT_GE(refined_best, grid_best);
  EXPECT_GT(refined.ratings(), grid_only.ratings());
}

TEST(PassSampler, DeterministicAndAllocationFree) {
  const WorldState w = scene();
  PassSampler a;
  PassSampler b;
  (void)a.sample(w, fixture::model(), 0u);
  const test::AllocationCounter counter;
  const std::span<const PassRating> first = a.sample(w, fixture::model(), 0u);
  EXPECT_EQ(counter.allocations(), 0u);
  const std::span<const PassRating> second = b.sample(w, fixture::model(), 0u);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].to, second[i].to);
    EXPECT_EQ(first[i].rating, second[i].rating);
    EXPECT_EQ(first[i].kind, second[i].kind);
  }
}

TEST(PassSampler, PlanningAheadWithAKickDelay) {
  // Passing now, the quick straight pass to the far side is too fast for receiver 1; with the
  // kick a second away it can be there.
  const WorldState w = scene();
  PassParams now;
  PassParams later;
  later.kick_delay = 1.0;
  const Vec2 to(0.7, 2.5);
  EXPECT_LT(
      rate_pass(w, fixture::model(), w.ball.position, to, &w.ours[1], PassKind::kStraight, now)
          .receiver_factor,
      0.5);
  EXPECT_EQ(
      rate_pass(w, fixture::model(), w.ball.position, to, &w.ours[1], PassKind::kStraight, later)
          .receiver_factor,
      1.0);
}

TEST(PassSamplerUpdate, SpreadOverTicksItFindsAtLeastAsGoodAPass) {
  // Division B's grid has 36 points: two ticks of 18. Kept passes keep improving afterwards.
  const WorldState w = scene();
  PassSampler full;
  const double best_at_once = full.sample(w, fixture::model(), 0u)[0].rating;
  PassSampler ticks;
  const int interval = ticks.params().update_interval;
  std::span<const PassRating> passes;
  int most_ratings = 0;
  for (int t = 0; t < 6 * interval; ++t) {
    passes = ticks.update(w, fixture::model(), 0u);
    most_ratings = std::max(most_ratings, ticks.ratings());
  }
  ASSERT_FALSE(passes.empty());
  EXPECT_GE(passes[0].rating, best_at_once);
  EXPECT_EQ(passes[0].receiver, 1u);
  // Each tick does a bounded share of the work.
  EXPECT_GT(most_ratings, 0);
  EXPECT_LT(most_ratings, full.ratings());
}

TEST(PassSamplerUpdate, SearchesOnEveryIntervalthCallOrForANewPasser) {
  const WorldState w = scene();
  PassSampler sampler;
  ASSERT_GE(sampler.params().update_interval, 2);
  (void)sampler.update(w, fixture::model(), 0u);
  const int searched = sampler.ratings();
  EXPECT_GT(searched, 0);
  const PassRating first = sampler.update(w, fixture::model(), 0u)[0];
  EXPECT_EQ(sampler.ratings(), 0);  // between searches: the last search's passes
  (void)sampler.update(w, fixture::model(), 2u);
  EXPECT_GT(sampler.ratings(), 0);  // another passer: a search at once
  (void)sampler.update(w, fixture::model(), 0u);
  EXPECT_GT(sampler.ratings(), 0);
  sampler.reset();
  (void)sampler.update(w, fixture::model(), 0u);
  EXPECT_GT(sampler.ratings(), 0);  // after a reset: at once
  EXPECT_GT(first.rating, 0.0);
}

TEST(PassSamplerUpdate, FollowsAMovingReceiver) {
  WorldState w = scene();
  PassSampler sampler;
  for (int t = 0; t < 4; ++t) (void)sampler.update(w, fixture::model(), 0u);
  // Receiver 1 runs from (1.5, 1.5) to (-1, 2.2) over 30 ticks.
  const Vec2 start = w.ours[1].position;
  const Vec2 end(-1.0, 2.2);
  std::span<const PassRating> passes;
  for (int t = 1; t <= 30; ++t) {
    w.ours[1].position = start + (end - start) * (t / 30.0);
    passes = sampler.update(w, fixture::model(), 0u);
  }
  for (int t = 0; t < 4; ++t) passes = sampler.update(w, fixture::model(), 0u);
  ASSERT_FALSE(passes.empty());
  EXPECT_EQ(passes[0].receiver, 1u);
  EXPECT_LT((passes[0].to - end).norm(), 1.5);
}

TEST(PassSamplerUpdate, DeterministicResettableAndAllocationFree) {
  const WorldState w = scene();
  PassSampler a;
  PassSampler b;
  for (int t = 0; t < 3; ++t) {
    (void)a.update(w, fixture::model(), 0u);
    (void)b.update(w, fixture::model(), 0u);
  }
  const test::AllocationCounter counter;
  const std::span<const PassRating> pa = a.update(w, fixture::model(), 0u);
  EXPECT_EQ(counter.allocations(), 0u);
  const std::span<const PassRating> pb = b.update(w, fixture::model(), 0u);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].to, pb[i].to);
    EXPECT_EQ(pa[i].rating, pb[i].rating);
  }
  // After a reset the first update sees only our robots' spots and the first grid slice.
  a.reset();
  (void)a.update(w, fixture::model(), 0u);
  PassSampler fresh;
  (void)fresh.update(w, fixture::model(), 0u);
  EXPECT_EQ(a.ratings(), fresh.ratings());
}

}  // namespace
}  // namespace susano::ai
