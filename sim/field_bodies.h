// The static bodies of the field: walls at the carpet edge and the two goals (side walls and a
// back wall, 0.02 thick), built from a FieldGeometry.
#pragma once

#include <box2d/b2_world.h>

#include "common/field_geometry.h"

namespace susano::sim {

/// Creates the walls and goals in `world` and returns the static body that holds them.
b2Body* create_field_bodies(b2World& world, const FieldGeometry& geometry);

}  // namespace susano::sim
