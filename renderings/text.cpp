// FreeType rasterisation into a shelf-packed alpha atlas, UTF-8 decoding and kerning.
#include "renderings/text.h"

#include <GL/gl.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace susano::render {
namespace {

constexpr int kAtlasSize = 2048;     // [texels] per side; an 11v11 frame at 3x uses ~10%
constexpr int kGlyphPadding = 1;     // [texels] between glyphs, so neighbours never bleed
constexpr int kMaxPixelSize = 512;   // [framebuffer px] larger text is clamped
constexpr int kFixedPointShift = 6;  // FreeType's 26.6 fixed point
constexpr long kFixedPointHalf = 32;
constexpr char32_t kReplacement = 0xFFFD;              // shown for invalid UTF-8
constexpr float kDejaVuCapHeight = 1493.0f / 2048.0f;  // capital height / em (DejaVu Sans)

constexpr const char* kRegularFile = "DejaVuSans.ttf";
constexpr const char* kBoldFile = "DejaVuSans-Bold.ttf";
constexpr const char* kFontPackage = "fonts-dejavu-core";

FT_Library ft(void* library) {
  return static_cast<FT_Library>(library);
}

// Decodes one UTF-8 sequence at text[i], advancing i; invalid bytes become U+FFFD.
char32_t next_codepoint(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i++);
  if (lead < 0x80) return lead;
  int extra = 0;
  char32_t cp = 0;
  if ((lead & 0xE0) == 0xC0) {
    extra = 1;
    cp = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    extra = 2;
    cp = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    extra = 3;
    cp = lead & 0x07;
  } else {
    return kReplacement;
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= text.size() || (byte(i) & 0xC0) != 0x80) return kReplacement;
    cp = (cp << 6) | (byte(i++) & 0x3F);
  }
  return cp > 0x10FFFF ? kReplacement : cp;
}

std::uint64_t glyph_key(FontFace face, int size, char32_t cp) {
  return (static_cast<std::uint64_t>(face) << 48) | (static_cast<std::uint64_t>(size) << 24) | cp;
}

}  // namespace

struct TextRenderer::Face {
  FT_Face face = nullptr;
  int current_size = 0;
  void set_size(int size) {
    if (size == current_size) return;
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size));
    current_size = size;
  }
};

FontPaths find_fonts(const std::string& directory) {
  const std::filesystem::path dir = directory.empty() ? std::filesystem::path(kDefaultFontDirectory)
                                                      : std::filesystem::path(directory);
  FontPaths paths{(dir / kRegularFile).string(), (dir / kBoldFile).string()};
  for (const std::string& p : {paths.regular, paths.bold}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      throw RenderError("font not found: " + p + " (install the Debian package " + kFontPackage +
                        ", or give the directory that holds " + kRegularFile + ")");
    }
  }
  return paths;
}

TextRenderer::TextRenderer(const FontPaths& paths, int supersample)
    : supersample_(std::max(1, supersample)),
      atlas_(static_cast<std::size_t>(kAtlasSize) * kAtlasSize, 0) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw RenderError("FreeType: cannot initialise");
  library_ = library;
  for (const std::string& path : {paths.regular, paths.bold}) {
    auto face = std::make_unique<Face>();
    if (FT_New_Face(library, path.c_str(), 0, &face->face) != 0) {
      for (auto& f : faces_) FT_Done_Face(f->face);
      FT_Done_FreeType(library);
      throw RenderError("FreeType: cannot read the font " + path);
    }
    faces_.push_back(std::move(face));
  }
  reset();
}

TextRenderer::~TextRenderer() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  for (auto& f : faces_) FT_Done_Face(f->face);
  FT_Done_FreeType(ft(library_));
}

void TextRenderer::reset() {
  std::fill(atlas_.begin(), atlas_.end(), 0);
  glyphs_.clear();
  shelf_x_ = 0;
  shelf_y_ = 0;
  shelf_height_ = 0;
  dirty_min_y_ = 0;
  dirty_max_y_ = kAtlasSize;  // the whole atlas goes up once after a reset
  overflowed_ = false;
}

int TextRenderer::pixel_size(float size) const {
  return std::clamp(static_cast<int>(std::lround(size * static_cast<float>(supersample_))), 1,
                    kMaxPixelSize);
}

bool TextRenderer::pack(int width, int height, int& x, int& y) {
  if (width + kGlyphPadding > kAtlasSize || height + kGlyphPadding > kAtlasSize) return false;
  if (shelf_x_ + width + kGlyphPadding > kAtlasSize) {  // start a new shelf
    shelf_y_ += shelf_height_ + kGlyphPadding;
    shelf_x_ = 0;
    shelf_height_ = 0;
  }
  if (shelf_y_ + height + kGlyphPadding > kAtlasSize) return false;
  x = shelf_x_;
  y = shelf_y_;
  shelf_x_ += width + kGlyphPadding;
  shelf_height_ = std::max(shelf_height_, height);
  return true;
}

const TextRenderer::Glyph* TextRenderer::glyph(FontFace face_id, int size, char32_t cp) {
  const std::uint64_t key = glyph_key(face_id, size, cp);
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return &it->second;

  Face& face = *faces_[static_cast<std::size_t>(face_id)];
  face.set_size(size);
  FT_UInt index = FT_Get_Char_Index(face.face, cp);
  if (index == 0 && cp != kReplacement) index = FT_Get_Char_Index(face.face, kReplacement);
  if (FT_Load_Glyph(face.face, index, FT_LOAD_RENDER) != 0) return nullptr;
  const FT_GlyphSlot slot = face.face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;

  Glyph g;
  g.width = static_cast<int>(bitmap.width);
  g.height = static_cast<int>(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = slot->advance.x;
  g.index = index;
  if (g.width > 0 && g.height > 0) {
    if (bitmap.pixel_mode != FT_PIXEL_MODE_GRAY || !pack(g.width, g.height, g.atlas_x, g.atlas_y)) {
      overflowed_ = true;
      return nullptr;
    }
    for (int row = 0; row < g.height; ++row) {
      const unsigned char* from = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
      std::memcpy(&atlas_[static_cast<std::size_t>(g.atlas_y + row) * kAtlasSize + g.atlas_x], from,
                  static_cast<std::size_t>(g.width));
    }
    dirty_min_y_ = std::min(dirty_min_y_, g.atlas_y);
    dirty_max_y_ = std::max(dirty_max_y_, g.atlas_y + g.height);
  }
  return &glyphs_.emplace(key, g).first->second;
}

long TextRenderer::kerning(FontFace face_id, int size, unsigned left, unsigned right) {
  Face& face = *faces_[static_cast<std::size_t>(face_id)];
  if (!FT_HAS_KERNING(face.face) || left == 0 || right == 0) return 0;
  const std::uint64_t key = (static_cast<std::uint64_t>(face_id) << 62) |
                            (static_cast<std::uint64_t>(size) << 40) |
                            (static_cast<std::uint64_t>(left) << 20) | right;
  if (const auto it = kerning_.find(key); it != kerning_.end()) return it->second;
  face.set_size(size);
  FT_Vector delta{0, 0};
  FT_Get_Kerning(face.face, left, right, FT_KERNING_DEFAULT, &delta);
  kerning_.emplace(key, delta.x);
  return delta.x;
}

template <typename Visit>
long TextRenderer::layout(std::string_view text, FontFace face, int size, Visit visit) {
  long pen = 0;  // [1/64 framebuffer px]
  unsigned previous = 0;
  for (std::size_t i = 0; i < text.size();) {
    const char32_t cp = next_codepoint(text, i);
    const Glyph* g = glyph(face, size, cp);
    if (g == nullptr) continue;
    pen += kerning(face, size, previous, g->index);
    visit(*g, pen);
    pen += g->advance;
    previous = g->index;
  }
  return pen;
}

float TextRenderer::measure(std::string_view text, float size, FontFace face) {
  const long pen = layout(text, face, pixel_size(size), [](const Glyph&, long) {});
  return static_cast<float>(pen) / static_cast<float>(1 << kFixedPointShift) /
         static_cast<float>(supersample_);
}

float TextRenderer::cap_height(float size, FontFace face) {
  const Glyph* h = glyph(face, pixel_size(size), U'H');
  return h != nullptr ? static_cast<float>(h->top) / static_cast<float>(supersample_)
                      : size * kDejaVuCapHeight;
}

float TextRenderer::draw(DrawList& list, std::string_view text, GlVec2 position, float size,
                         Color color, FontFace face, Align align, VAlign valign) {
  const int px = pixel_size(size);
  const float s = static_cast<float>(supersample_);
  const float width = measure(text, size, face);
  float x = position.x;
  if (align == Align::kCenter) x -= width / 2.0f;
  if (align == Align::kRight) x -= width;
  float baseline = position.y;
  if (valign == VAlign::kMiddle) baseline += cap_height(size, face) / 2.0f;
  if (valign == VAlign::kTop) baseline += cap_height(size, face);
  // The pen starts on the framebuffer's pixel grid, so every glyph lands on it.
  const long origin_x = std::lround(x * s);
  const long origin_y = std::lround(baseline * s);
  constexpr float kInvAtlas = 1.0f / kAtlasSize;
  layout(text, face, px, [&](const Glyph& g, long pen) {
    if (g.width == 0 || g.height == 0) return;
    const long gx = origin_x + ((pen + kFixedPointHalf) >> kFixedPointShift) + g.left;
    const long gy = origin_y - g.top;
    const GlVec2 min{static_cast<float>(gx) / s, static_cast<float>(gy) / s};
    const GlVec2 max{static_cast<float>(gx + g.width) / s, static_cast<float>(gy + g.height) / s};
    list.textured_rect(
        min, max,
        {static_cast<float>(g.atlas_x) * kInvAtlas, static_cast<float>(g.atlas_y) * kInvAtlas},
        {static_cast<float>(g.atlas_x + g.width) * kInvAtlas,
         static_cast<float>(g.atlas_y + g.height) * kInvAtlas},
        color);
  });
  return width;
}

void TextRenderer::upload_and_bind() {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (texture_ == 0) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kAtlasSize, kAtlasSize, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 atlas_.data());
    dirty_min_y_ = kAtlasSize;
    dirty_max_y_ = 0;
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  if (dirty_max_y_ > dirty_min_y_) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, dirty_min_y_, kAtlasSize, dirty_max_y_ - dirty_min_y_,
                    GL_ALPHA, GL_UNSIGNED_BYTE,
                    &atlas_[static_cast<std::size_t>(dirty_min_y_) * kAtlasSize]);
    dirty_min_y_ = kAtlasSize;
    dirty_max_y_ = 0;
  }
}

}  // namespace susano::render
