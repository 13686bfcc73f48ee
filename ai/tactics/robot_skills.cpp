#include "ai/tactics/robot_skills.h"

namespace susano::ai {

SkillBank::SkillBank(const AiParams& params) {
  for (RobotSkills& s : slots_) s = RobotSkills(params);
}

RobotSkills& SkillBank::begin(std::uint32_t id, std::string_view tactic) {
  RobotSkills& s = of(id);
  if (s.tactic != tactic) {
    s.kick.reset();
    s.trap.reset();
    s.dribble.reset();
    s.held = HeldKick{};
    s.placed = false;
    s.watch_since = -1.0;
    s.tactic = tactic;
  }
  return s;
}

void SkillBank::reset() {
  for (RobotSkills& s : slots_) {
    s.kick.reset();
    s.trap.reset();
    s.dribble.reset();
    s.held = HeldKick{};
    s.placed = false;
    s.tactic = {};
  }
}

}  // namespace susano::ai
