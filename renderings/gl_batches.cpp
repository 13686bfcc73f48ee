#define GL_GLEXT_PROTOTYPES
#include "renderings/gl_batches.h"

#include <GL/gl.h>
#include <GL/glext.h>

namespace susano::render {

namespace {
constexpr float kChannelMax = 255.0f;
}  // namespace

void prepare_gl_state() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  // Colour blends "over"; alpha accumulates so that the image stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

void draw_batches(const DrawList& list, Color background) {
  glClearColor(background.r / kChannelMax, background.g / kChannelMax, background.b / kChannelMax,
               1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::span<const Vertex> v = list.vertices();
  if (v.empty()) return;
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].x);
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].u);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
  for (const Batch& b : list.batches()) {
    if (b.mode == BatchMode::kOpaque) {
      glDisable(GL_BLEND);
    } else {
      glEnable(GL_BLEND);
    }
    if (b.mode == BatchMode::kText) {
      glEnable(GL_TEXTURE_2D);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(b.first), static_cast<GLsizei>(b.count));
  }
}

}  // namespace susano::render
