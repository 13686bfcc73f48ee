#include "sim/contact_router.h"

#include <box2d/b2_contact.h>
#include <box2d/b2_fixture.h>

#include "sim/ball.h"
#include "sim/fixture_tag.h"
#include "sim/robot.h"
#include "sim/units.h"

namespace susano::sim {

namespace {
// Robot-robot contacts a step can report before further ones are dropped (more than 11 v 11
// can touch at once); the vector is reserved once so that steps do not allocate.
constexpr std::size_t kMaxRobotContactsPerStep = 256;
}  // namespace

ContactRouter::ContactRouter(const ContactParams& params, const Ball& ball,
                             const std::vector<Robot>& robots, double goal_height)
    : params_(params), ball_(ball), robots_(robots), goal_height_(goal_height) {
  robot_contacts_.reserve(kMaxRobotContactsPerStep);
}

void ContactRouter::BeginContact(b2Contact* contact) {
  FixtureTag a = FixtureTag::of(contact->GetFixtureA());
  FixtureTag b = FixtureTag::of(contact->GetFixtureB());
  if (b.kind == FixtureKind::kBall) std::swap(a, b);

  double restitution = 0.0, friction = 0.0;
  if (a.kind == FixtureKind::kBall) {
    switch (b.kind) {
      case FixtureKind::kRobotHull:
        restitution = params_.ball_robot_restitution;
        friction = params_.ball_robot_friction;
        break;
      case FixtureKind::kRobotFront:
        restitution = robots_[b.robot_index].dribbler_on()
                          ? params_.ball_front_restitution_dribbling
                          : params_.ball_front_restitution;
        friction = params_.ball_front_friction;
        break;
      case FixtureKind::kWall:
        restitution = params_.ball_wall_restitution;
        friction = params_.ball_wall_friction;
        break;
      case FixtureKind::kGoalSide:
        restitution = params_.ball_goal_restitution;
        friction = params_.ball_goal_friction;
        break;
      case FixtureKind::kGoalBack:
        restitution = params_.ball_goal_back_restitution;
        friction = params_.ball_goal_friction;
        break;
      default:
        break;
    }
  } else if (a.kind == FixtureKind::kRobotBody && b.kind == FixtureKind::kRobotBody) {
    restitution = params_.robot_robot_restitution;
    friction = params_.robot_robot_friction;
    if (robot_contacts_.size() < kMaxRobotContactsPerStep) {
      // Velocities here are those at the start of the step, before the solver separates them.
      const b2Body* body_a = contact->GetFixtureA()->GetBody();
      const b2Body* body_b = contact->GetFixtureB()->GetBody();
      const Vec2 pa = from_b2(body_a->GetPosition());
      const Vec2 pb = from_b2(body_b->GetPosition());
      const Vec2 between = pb - pa;
      const double distance = between.norm();
      const Vec2 n = distance > 0.0 ? Vec2(between / distance) : Vec2(1.0, 0.0);
      RobotContactBegin begin;
      begin.robot_a = FixtureTag::of(contact->GetFixtureA()).robot_index;
      begin.robot_b = FixtureTag::of(contact->GetFixtureB()).robot_index;
      begin.point = (pa + pb) / 2.0;
      begin.speed_a = from_b2(body_a->GetLinearVelocity()).dot(n);
      begin.speed_b = -from_b2(body_b->GetLinearVelocity()).dot(n);
      robot_contacts_.push_back(begin);
    }
  } else {
    restitution = params_.robot_wall_restitution;
    friction = params_.robot_wall_friction;
  }
  contact->SetRestitution(static_cast<float>(restitution));
  contact->SetFriction(static_cast<float>(friction));
}

void ContactRouter::PreSolve(b2Contact* contact, const b2Manifold* /*old_manifold*/) {
  FixtureTag a = FixtureTag::of(contact->GetFixtureA());
  FixtureTag b = FixtureTag::of(contact->GetFixtureB());
  if (b.kind == FixtureKind::kBall) std::swap(a, b);
  if (a.kind != FixtureKind::kBall || !ball_.airborne()) return;
  // A ball in the air passes over whatever it is higher than.
  switch (b.kind) {
    case FixtureKind::kRobotHull:
    case FixtureKind::kRobotFront:
      if (ball_.z() > robots_[b.robot_index].specs().height) contact->SetEnabled(false);
      break;
    case FixtureKind::kGoalSide:
    case FixtureKind::kGoalBack:
      if (ball_.z() > goal_height_) contact->SetEnabled(false);
      break;
    default:
      break;
  }
}

}  // namespace susano::sim
