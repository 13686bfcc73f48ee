// The `realistic` vision preset for tests that measure the AI against the simulator's ground
// truth. ER-Force's preset also miscalibrates the cameras (object_position_offset shifts every
// object a camera reports by 2 cm, camera_position_error misplaces the published camera by up to
// 0.25 m): a systematic error no tracker can remove, which would hide what a test measures.
// Those tests use the preset without it; one test per suite keeps the whole preset and bounds
// the error by the offset.
#pragma once

#include "sim/realism.h"

namespace susano::ai::testing {

/// `realistic` vision (noise, misses, false and hidden balls, delay) with ideal calibration.
inline sim::VisionRealism realistic_vision_calibrated() {
  sim::VisionRealism v = sim::realism_presets::realistic().vision;
  v.object_position_offset = 0.0;
  v.camera_position_error = 0.0;
  return v;
}

}  // namespace susano::ai::testing
