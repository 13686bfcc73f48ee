// Rendering while a match plays (`susano match --render DIR`): an observer that draws every Nth
// tick into DIR/frame_000000.png, ...
#pragma once

#include <memory>
#include <string>

#include "common/field_geometry.h"
#include "sim/match.h"

namespace susano::cli {

/// Throws CLI::ValidationError for a bad size, std::runtime_error when DIR cannot be written.
std::unique_ptr<sim::MatchObserver> make_match_renderer(const std::string& directory, int every,
                                                        const std::string& size,
                                                        const FieldGeometry& field);

}  // namespace susano::cli
