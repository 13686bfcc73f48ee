// Threat rating (Division B, our keeper at (-4.4, 0), the ball at (1, 0)): the terms by hand, the
// ball holder first, markers that must not hide a threat, ties; and how threats, the seed's
// man-to-man position (TDP eq. (9)-(13)) and role assignment compose into a marking defense.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "ai/evaluation/threat.h"
#include "ai/man_to_man.h"
#include "ai/roles/role_assignment.h"
#include "ai/roles/time_cost.h"
#include "allocation_counter.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-6;

WorldState defended() {
  WorldState w = fixture::world(Division::kB, Vec2(1.0, 0.0));
  w.our_keeper = 0;
  w.ours.push_back(fixture::robot(0, true, Vec2(-4.4, 0.0)));
  return w;
}

const ThreatRating& rating_of(const Threats& t, std::uint32_t id) {
  for (const ThreatRating& r : t.view()) {
    if (r.id == id) return r;
  }
  return t.ratings[0];
}

TEST(Threat, TermsByHand) {
  // Opponent 1 at (-2.5, 0), 2 m from our goal: proximity 1; goal half angle atan(0.46 / 2) =
  // 0.226068, our keeper 1.9 m away blocks asin(0.1115 / 1.9) = 0.058718 of one half: open
  // 0.167350 rad (0.557835 of 0.3); nobody can intercept (the keeper does not): receive 1.
  // Threat 0.4 + 0.3 * 0.557835 + 0.3 = 0.867350. Opponent 2 at (2.5, 0), 7 m away: proximity
  // 0; open atan(0.46 / 7) - asin(0.1115 / 6.9) = 0.049460 rad; threat 0.049460 + 0.3.
  WorldState w = defended();
  w.theirs = {fixture::robot(1, false, Vec2(-2.5, 0.0)), fixture::robot(2, false, Vec2(2.5, 0.0))};
  const Threats t = rate_threats(w, fixture::model());
  ASSERT_EQ(t.count, 2);
  EXPECT_EQ(t.ratings[0].id, 1u);
  EXPECT_EQ(t.ratings[0].index, 0);
  EXPECT_NEAR(t.ratings[0].proximity, 1.0, kEps);
  EXPECT_NEAR(t.ratings[0].open_angle, 0.167350, kEps);
  EXPECT_NEAR(t.ratings[0].receive, 1.0, kEps);
  EXPECT_NEAR(t.ratings[0].threat, 0.867350, kEps);
  EXPECT_NEAR(t.ratings[1].proximity, 0.0, kEps);
  EXPECT_NEAR(t.ratings[1].open_angle, 0.049460, kEps);
  EXPECT_NEAR(t.ratings[1].threat, 0.349460, kEps);
}

TEST(Threat, BallHolderIsTheTopThreat) {
  WorldState w = defended();
  w.theirs = {fixture::robot(1, false, Vec2(-2.5, 0.0)), fixture::robot(3, false, Vec2(1.15, 0.0))};
  const Threats t = rate_threats(w, fixture::model());
  EXPECT_EQ(t.ratings[0].id, 3u);
  EXPECT_TRUE(t.ratings[0].has_ball);
  EXPECT_EQ(t.ratings[0].threat, 1.0);
  EXPECT_FALSE(t.ratings[1].has_ball);
}

TEST(Threat, AMarkerInTheLaneHidesTheThreatUnlessIgnored) {
  // Our robot 4 stands on the line from the ball to opponent 1: the pass is ours, receive 0,
  // threat 0.4 + 0.167350 = 0.567350. Ignoring it (it is the marker) restores 0.867350.
  WorldState w = defended();
  w.theirs = {fixture::robot(1, false, Vec2(-2.5, 0.0))};
  w.ours.push_back(fixture::robot(4, true, Vec2(-0.75, 0.0)));
  const Threats marked = rate_threats(w, fixture::model());
  EXPECT_NEAR(marked.ratings[0].receive, 0.0, kEps);
  EXPECT_NEAR(marked.ratings[0].threat, 0.567350, kEps);
  const std::array<std::uint32_t, 1> markers = {4};
  const Threats ignored = rate_threats(w, fixture::model(), {}, markers);
  EXPECT_NEAR(ignored.ratings[0].threat, 0.867350, kEps);
}

TEST(Threat, TiesGoToTheLowerIdAndBehindTheLineHasNoAngle) {
  WorldState w = defended();
  w.theirs = {fixture::robot(7, false, Vec2(-2.5, 1.0)), fixture::robot(5, false, Vec2(-2.5, -1.0)),
              fixture::robot(6, false, Vec2(-4.7, 0.8))};
  const Threats t = rate_threats(w, fixture::model());
  EXPECT_EQ(t.ratings[0].id, 5u);
  EXPECT_EQ(t.ratings[1].id, 7u);
  EXPECT_EQ(t.ratings[0].threat, t.ratings[1].threat);
  EXPECT_EQ(rating_of(t, 6).open_angle, 0.0);
}

TEST(Threat, ABadTrackRatesZeroAndSortsLast) {
  WorldState w = defended();
  w.theirs = {fixture::robot(1, false, Vec2(std::nan(""), 0.0)),
              fixture::robot(2, false, Vec2(2.5, 0.0))};
  const Threats t = rate_threats(w, fixture::model());
  EXPECT_EQ(t.ratings[0].id, 2u);
  EXPECT_EQ(t.ratings[1].id, 1u);
  EXPECT_EQ(t.ratings[1].threat, 0.0);
}

TEST(Threat, ComposesWithManToManAndRoleAssignment) {
  // Man2Man in three steps: rate the threats, put a marker position (TDP eq. (9)-(13)) on each
  // of the top two, assign our two field robots by time to reach them.
  WorldState w = defended();
  w.theirs = {fixture::robot(1, false, Vec2(-2.5, 0.5), Vec2(0.0, 0.5)),
              fixture::robot(2, false, Vec2(-1.0, -1.5)), fixture::robot(3, false, Vec2(3.0, 2.0))};
  w.ours.push_back(fixture::robot(4, true, Vec2(-3.5, -1.0)));
  w.ours.push_back(fixture::robot(5, true, Vec2(-3.0, 1.0)));
  const test::AllocationCounter counter;
  const Threats threats = rate_threats(w, fixture::model());
  std::array<Vec2, 2> targets;
  std::array<Role, 2> roles;
  for (int k = 0; k < 2; ++k) {
    const TrackedRobot& opponent = w.theirs[threats.ratings[k].index];
    targets[k] = marker_position_for(opponent, w).position;
    roles[k] = {100 + opponent.id, 0};
  }
  std::array<std::uint32_t, 3> ids = {0, 4, 5};
  std::array<double, 6> costs;
  fill_time_costs(w.ours, targets, RobotLimits{}, costs);
  RoleAssigner assigner;
  const RoleAssignment a = assigner.assign(ids, w.our_keeper, roles, costs);
  EXPECT_EQ(counter.allocations(), 0u);
  // The two near our goal are the top threats; the one at (3, 2) is not marked.
  EXPECT_EQ(threats.ratings[2].id, 3u);
  // Robot 5 (upper) marks opponent 1 (upper), robot 4 marks opponent 2.
  EXPECT_EQ(a.keeper, 0);
  for (int k = 0; k < 2; ++k) {
    const std::uint32_t marker = ids[a.robot_of_role[k]];
    EXPECT_EQ(marker, threats.ratings[k].id == 1 ? 5u : 4u);
  }
  // Each target is eq. (12) on the opponent's position 0.3 s ahead (eq. (13)).
  const Vec2 ahead = w.theirs[0].position + 0.3 * w.theirs[0].velocity;
  const int k1 = threats.ratings[0].id == 1 ? 0 : 1;
  EXPECT_NEAR((targets[k1] - marker_position(ahead, w.field).position).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace susano::ai
