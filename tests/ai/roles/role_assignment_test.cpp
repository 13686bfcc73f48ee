// Role assignment: the keeper first, tiers in priority order, rectangular tiers, the hysteresis
// (hand-made cost changes and a noisy cost), determinism and ties by id, time costs.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "ai/bang_bang.h"
#include "ai/roles/role_assignment.h"
#include "ai/roles/time_cost.h"
#include "allocation_counter.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

TEST(RoleAssignment, KeeperIsFixedAndOutOfTheTiers) {
  // Robot 3 is the referee's keeper and the cheapest for both roles: it still gets none.
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {1, 3, 5};
  const std::vector<Role> roles = {{10, 0}, {11, 0}};
  const std::vector<double> costs = {2, 3,   // robot 1
                                     0, 0,   // robot 3 (keeper)
                                     3, 2};  // robot 5
  const RoleAssignment a = assigner.assign(ids, 3u, roles, costs);
  EXPECT_EQ(a.keeper, 1);
  EXPECT_EQ(a.role_of_robot[1], -1);
  EXPECT_EQ(a.robot_of_role[0], 0);
  EXPECT_EQ(a.robot_of_role[1], 2);
  EXPECT_NEAR(a.total_cost, 4.0, kEps);
}

TEST(RoleAssignment, AbsentKeeperLeavesEveryoneFree) {
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {1, 3};
  const std::vector<Role> roles = {{10, 0}};
  const RoleAssignment a = assigner.assign(ids, 7u, roles, std::vector<double>{2, 1});
  EXPECT_EQ(a.keeper, -1);
  EXPECT_EQ(a.robot_of_role[0], 1);
}

TEST(RoleAssignment, EarlierTiersAreFilledFirst) {
  // X (tier 0) and Y (tier 1). One tier would pair 0-Y, 1-X (1.5 + 2 = 3.5 < 1 + 10), but X has
  // priority: the best robot for X gets it (robot 0), and Y takes what is left.
  const std::vector<std::uint32_t> ids = {0, 1};
  const std::vector<double> costs = {1, 1.5,  //
                                     2, 10};
  RoleAssigner tiered;
  const std::vector<Role> roles = {{1, 0}, {2, 1}};
  const RoleAssignment a = tiered.assign(ids, std::nullopt, roles, costs);
  EXPECT_EQ(a.robot_of_role[0], 0);
  EXPECT_EQ(a.robot_of_role[1], 1);
  EXPECT_NEAR(a.total_cost, 11.0, kEps);
  RoleAssigner flat;
  const std::vector<Role> one_tier = {{1, 0}, {2, 0}};
  const RoleAssignment b = flat.assign(ids, std::nullopt, one_tier, costs);
  EXPECT_EQ(b.robot_of_role[0], 1);
  EXPECT_EQ(b.robot_of_role[1], 0);
  EXPECT_NEAR(b.total_cost, 3.5, kEps);
}

TEST(RoleAssignment, TiersInAscendingOrderWhateverTheirOrderInTheList) {
  // The tier-2 role comes first in the list but is filled after the tier-0 role.
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {4};
  const std::vector<Role> roles = {{1, 2}, {2, 0}};
  const RoleAssignment a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1, 5});
  EXPECT_EQ(a.robot_of_role[0], -1);
  EXPECT_EQ(a.robot_of_role[1], 0);
}

TEST(RoleAssignment, RectangularTiers) {
  // Two field robots, a tier of one and a tier of two: the second tier gets one robot, on its
  // cheaper role (robot 1: B = 4 < C = 5).
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {0, 1, 2};
  const std::vector<Role> roles = {{1, 0}, {2, 1}, {3, 1}};
  const std::vector<double> costs = {1, 9, 9,   //
                                     3, 4, 5,   //
                                     0, 0, 0};  // the keeper
  const RoleAssignment a = assigner.assign(ids, 2u, roles, costs);
  EXPECT_EQ(a.robot_of_role[0], 0);
  EXPECT_EQ(a.robot_of_role[1], 1);
  EXPECT_EQ(a.robot_of_role[2], -1);
  // Three field robots and one role: the cheapest; the others have none.
  RoleAssigner single;
  const std::vector<Role> one = {{1, 0}};
  const RoleAssignment b = single.assign(ids, std::nullopt, one, std::vector<double>{3, 1, 2});
  EXPECT_EQ(b.robot_of_role[0], 1);
  EXPECT_EQ(b.role_of_robot[0], -1);
  EXPECT_EQ(b.role_of_robot[2], -1);
}

TEST(RoleAssignment, HysteresisKeepsRolesUnlessTheGainExceedsTheMargin) {
  RoleAssigner assigner;  // switch_margin 0.2 s
  const std::vector<std::uint32_t> ids = {0, 1};
  const std::vector<Role> roles = {{7, 0}, {8, 0}};
  RoleAssignment a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1, 2, 2, 1});
  EXPECT_EQ(a.robot_of_role[0], 0);
  // The swap now saves 2.2 - 2.0 = 0.2 s, not more than the margin: kept.
  a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1.1, 1.0, 1.0, 1.1});
  EXPECT_EQ(a.robot_of_role[0], 0);
  EXPECT_NEAR(a.total_cost, 2.2, kEps);
  // It saves 2.6 - 2.0 = 0.6 s: swapped.
  a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1.3, 1.0, 1.0, 1.3});
  EXPECT_EQ(a.robot_of_role[0], 1);
  // Without memory the optimum wins at once.
  assigner.reset();
  a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1.0, 1.1, 1.1, 1.0});
  EXPECT_EQ(a.robot_of_role[0], 0);
}

TEST(RoleAssignment, HysteresisFollowsRoleKeysNotPositions) {
  // Last tick robot 0 held key 7 at position 0; now key 7 is listed second: robot 0 keeps it.
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {0, 1};
  (void)assigner.assign(ids, std::nullopt, std::vector<Role>{{7, 0}, {8, 0}},
                        std::vector<double>{1, 2, 2, 1});
  const RoleAssignment a = assigner.assign(ids, std::nullopt, std::vector<Role>{{8, 0}, {7, 0}},
                                           std::vector<double>{1.05, 1, 1, 1.05});
  EXPECT_EQ(a.robot_of_role[1], 0);
  EXPECT_EQ(a.robot_of_role[0], 1);
}

TEST(RoleAssignment, AVanishedHolderFreesItsRole) {
  RoleAssigner assigner;
  const std::vector<Role> roles = {{7, 0}};
  RoleAssignment a = assigner.assign(std::vector<std::uint32_t>{0, 1, 2}, std::nullopt, roles,
                                     std::vector<double>{3, 1, 2});
  EXPECT_EQ(a.robot_of_role[0], 1);
  a = assigner.assign(std::vector<std::uint32_t>{0, 2}, std::nullopt, roles,
                      std::vector<double>{3, 2});
  EXPECT_EQ(a.robot_of_role[0], 1);  // robot id 2, index 1
}

/// Role changes over `ticks` ticks of `base` plus uniform noise of +-`noise` [s] per entry.
int role_changes(double switch_margin, double noise, int ticks) {
  RoleAssigner assigner(RoleAssignmentParams{switch_margin});
  const std::vector<std::uint32_t> ids = {0, 1, 2, 3};
  const std::vector<Role> roles = {{1, 0}, {2, 0}, {3, 0}, {4, 0}};
  // The optimum (diagonal, 4.0) beats the best alternative (swap 0 and 1: 4.1) by 0.1 s only.
  const std::array<double, 16> base = {1.0,  1.05, 3,   3,    //
                                       1.05, 1.0,  3,   3,    //
                                       3,    3,    1.0, 2.5,  //
                                       3,    3,    2.5, 1.0};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  std::vector<double> costs(16);
  std::array<int, kMaxAssignmentRows> last{};
  int changes = 0;
  for (int t = 0; t < ticks; ++t) {
    for (std::size_t i = 0; i < costs.size(); ++i) costs[i] = base[i] + jitter(rng);
    const RoleAssignment a = assigner.assign(ids, std::nullopt, roles, costs);
    if (t > 0 && a.role_of_robot != last) ++changes;
    last = a.role_of_robot;
  }
  return changes;
}

TEST(RoleAssignment, NoFlickerUnderNoisyCosts) {
  // +-0.05 s of noise per entry (a time-to-reach under vision noise) flips the optimum between
  // the two near-equal pairings often; the 0.2 s margin holds the roles.
  EXPECT_GT(role_changes(0.0, 0.05, 500), 10);
  EXPECT_EQ(role_changes(0.2, 0.05, 500), 0);
}

TEST(RoleAssignment, EqualCostsGoToLowerIdsInRoleOrderDeterministically) {
  const std::vector<std::uint32_t> ids = {2, 5, 9};
  const std::vector<Role> roles = {{1, 0}, {2, 0}};
  const std::vector<double> costs(6, 1.0);
  RoleAssigner first;
  RoleAssigner second;
  const RoleAssignment a = first.assign(ids, std::nullopt, roles, costs);
  const RoleAssignment b = second.assign(ids, std::nullopt, roles, costs);
  EXPECT_EQ(a.robot_of_role[0], 0);
  EXPECT_EQ(a.robot_of_role[1], 1);
  EXPECT_EQ(a.role_of_robot[2], -1);
  EXPECT_EQ(a.robot_of_role, b.robot_of_role);
  EXPECT_EQ(a.role_of_robot, b.role_of_robot);
}

TEST(RoleAssignment, BadSizesGiveAnEmptyAssignment) {
  RoleAssigner assigner;
  const std::vector<std::uint32_t> ids = {0, 1};
  const std::vector<Role> roles = {{1, 0}};
  const RoleAssignment a = assigner.assign(ids, std::nullopt, roles, std::vector<double>{1});
  EXPECT_EQ(a.robot_of_role[0], -1);
  EXPECT_EQ(a.role_of_robot[0], -1);
}

TEST(RoleAssignment, TimeCostsAreBangBangTimes) {
  // At rest, 3 m along x with 3 m/s^2 up, 6 m/s^2 braking, 3 m/s: speed up 1 s (1.5 m), cruise
  // 0.25 s (0.75 m), brake 0.5 s (0.75 m): 1.75 s, in both models.
  std::vector<TrackedRobot> robots(2);
  robots[1].position = Vec2(1.0, 1.0);
  robots[1].velocity = Vec2(0.5, -0.2);
  const std::vector<Vec2> targets = {Vec2(3.0, 0.0), Vec2(-1.0, 2.0)};
  const RobotLimits limits;
  std::vector<double> costs(4);
  fill_time_costs(robots, targets, limits, costs);
  EXPECT_NEAR(costs[0], 1.75, kEps);
  fill_time_costs(robots, targets, limits, costs, TimeCostModel::kSynchronized);
  EXPECT_NEAR(costs[0], 1.75, kEps);
  EXPECT_EQ(costs[3],
            bang_bang_time_2d(robots[1].position, targets[1], robots[1].velocity, limits));
  // Moving across the line at 1.2 m/s to a target 0.05 m ahead: braking the 1.2 m/s (0.2 s,
  // 0.12 m aside) and coming back takes longer than the 0.05 m along the line.
  const Vec2 v(0.0, 1.2);
  EXPECT_EQ(time_cost(Vec2::Zero(), v, Vec2(0.05, 0.0), limits),
            bang_bang_time(0.0, 1.2, limits));
  EXPECT_GT(time_cost(Vec2::Zero(), v, Vec2(0.05, 0.0), limits),
            bang_bang_time(0.05, 0.0, limits));
  // The straight-line model never promises more than twice the synchronized time here, and
  // never less than the along-the-line part of it.
  const double fast = time_cost(robots[1].position, robots[1].velocity, targets[1], limits);
  const double exact = costs[3];
  EXPECT_GT(fast, 0.5 * exact);
  EXPECT_LE(fast, exact + 1e-6);
}

TEST(RoleAssignment, NoAllocationPerTick) {
  RoleAssigner assigner;
  std::vector<std::uint32_t> ids(11);
  std::vector<Role> roles(14);
  std::vector<double> costs(11 * 14);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint32_t>(i);
  for (std::size_t j = 0; j < roles.size(); ++j) {
    roles[j] = {static_cast<std::uint32_t>(j), static_cast<int>(j % 3)};
  }
  for (std::size_t k = 0; k < costs.size(); ++k) costs[k] = static_cast<double>((k * 13) % 17);
  (void)assigner.assign(ids, 0u, roles, costs);
  const test::AllocationCounter counter;
  const RoleAssignment a = assigner.assign(ids, 0u, roles, costs);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(a.keeper, 0);
}

}  // namespace
}  // namespace susano::ai
