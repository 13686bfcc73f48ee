// The match's stages as tables: which stages come before a half, are breaks or are played, the
// stage order, and how long each stage lasts (ssl-game-controller's Stage).
#pragma once

#include "sim/referee/referee_config.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano::sim {

/// A stage before a half is kicked off (NORMAL_FIRST_HALF_PRE, ...).
bool is_pre_stage(Referee_Stage stage);
/// A break between halves (half time, extra time break, ...): the stage clock runs on its own.
bool is_paused_stage(Referee_Stage stage);
/// A half being played (NORMAL_FIRST_HALF, ...).
bool is_playing_stage(Referee_Stage stage);
/// The GC's stage order (Stage.Next); Susano ends the match after the second half.
Referee_Stage next_stage(Referee_Stage stage);
/// How long `stage` lasts under `config` [s]; 0 for stages without a time limit.
double stage_duration(Referee_Stage stage, const RefereeConfig& config);

}  // namespace susano::sim
