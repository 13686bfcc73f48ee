// Fixed, realistic scenes for the benchmark, the tests and the README picture: nothing random,
// so that every run draws the same pixels.
#pragma once

#include <vector>

#include "common/field_geometry.h"
#include "common/trace.h"
#include "renderings/ball_trail.h"

namespace susano::render {

/// An 11 v 11 Division A moment: blue attacks towards +x and passes, yellow defends man to man;
/// both teams annotate (strategy, possession, tactics, targets, a pass line, an intercept point).
TraceFrame sample_frame_11v11();
/// The ball's last second before sample_frame_11v11(): a pass rolling towards the receiver.
std::vector<TrailPoint> sample_trail_11v11();

}  // namespace susano::render
