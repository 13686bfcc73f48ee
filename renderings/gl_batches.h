// Drawing a DrawList with OpenGL: the GL state every Susano drawing uses and the one pass over
// its batches, shared by the frame renderer and the plots.
#pragma once

#include "renderings/draw_list.h"
#include "renderings/image.h"

namespace susano::render {

/// Sets the GL state that never changes between drawings (no depth test or culling, "over"
/// blending that keeps the image opaque, vertex arrays). The context must be current.
void prepare_gl_state();

/// Clears the framebuffer to `background` and draws the list's batches (the glyph texture must
/// be bound for text batches).
void draw_batches(const DrawList& list, Color background);

}  // namespace susano::render
