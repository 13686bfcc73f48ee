// Which of a team's robots play under the referee's max_allowed_bots (rules 8.4: a yellow card
// takes a robot off for 120 s, a red card for good). Susano's match takes the highest id off
// first and the keeper last; a controller that gives up the same robots never commands one that
// has left (the simulator rejects such commands).
#pragma once

#include <algorithm>
#include <iterator>
#include <vector>

#include "common/ids.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano {

/// Drops from `robots` (ordered by id, `id_of(robot)` giving a robot's id) those beyond `team`'s
/// max_allowed_bots in `referee`: the highest ids that are not the team's goalkeeper, then the
/// goalkeeper. Without that field nothing is dropped.
template <typename Robot, typename IdOf>
void keep_allowed_robots(std::vector<Robot>& robots, const Referee& referee, TeamColor team,
                         IdOf id_of) {
  const Referee_TeamInfo& info = team == TeamColor::kBlue ? referee.blue() : referee.yellow();
  if (!info.has_max_allowed_bots()) return;
  const std::uint32_t keeper = info.goalkeeper();
  while (robots.size() > info.max_allowed_bots()) {
    auto leaving = std::find_if(robots.rbegin(), robots.rend(),
                                [&](const Robot& r) { return id_of(r) != keeper; });
    if (leaving == robots.rend()) leaving = robots.rbegin();
    robots.erase(std::next(leaving).base());
  }
}

}  // namespace susano
