// Text with FreeType: DejaVu Sans glyphs rasterised once into a texture atlas and drawn as
// textured rectangles in the same draw list as the shapes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "renderings/draw_list.h"
#include "renderings/image.h"

namespace susano::render {

enum class FontFace : std::uint8_t { kRegular, kBold };
enum class Align : std::uint8_t { kLeft, kCenter, kRight };
/// What the y of a text position means.
enum class VAlign : std::uint8_t {
  kBaseline,  // the baseline
  kMiddle,    // half the capital height above the baseline (centres digits and capitals)
  kTop,       // the top of the capitals
};

/// The font files of the two faces.
struct FontPaths {
  std::string regular;
  std::string bold;
};

/// Where Debian's fonts-dejavu-core installs DejaVu Sans.
inline constexpr std::string_view kDefaultFontDirectory = "/usr/share/fonts/truetype/dejavu";

/// DejaVuSans.ttf and DejaVuSans-Bold.ttf in `directory` (the Debian path when empty).
/// Throws RenderError naming the missing file and the package that installs it.
FontPaths find_fonts(const std::string& directory = "");

/// Lays out and draws text. Sizes are pixel heights of the em square in output pixels; glyphs
/// are rasterised at size * supersample framebuffer pixels and placed on the framebuffer's
/// pixel grid, so that they are sampled one texel per pixel (sharp, no filtering).
class TextRenderer {
 public:
  /// Opens the faces (no OpenGL needed yet). Throws RenderError when FreeType cannot read them.
  TextRenderer(const FontPaths& paths, int supersample);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  /// Width of `text` [output px].
  float measure(std::string_view text, float size, FontFace face = FontFace::kRegular);
  /// Capital height at `size` [output px].
  float cap_height(float size, FontFace face = FontFace::kRegular);
  /// Appends the glyphs of `text` (UTF-8) at `position`; returns the width [output px].
  float draw(DrawList& list, std::string_view text, GlVec2 position, float size, Color color,
             FontFace face = FontFace::kRegular, Align align = Align::kLeft,
             VAlign valign = VAlign::kBaseline);

  /// Creates the atlas texture on first use, uploads glyphs added since the last call and binds
  /// it. The OpenGL context must be current.
  void upload_and_bind();
  /// True when a glyph did not fit into the atlas since the last reset (it was left out).
  bool overflowed() const { return overflowed_; }
  /// Empties the atlas (the caller then lays out its text again).
  void reset();

 private:
  struct Glyph {
    int atlas_x = 0, atlas_y = 0, width = 0, height = 0;  // [texels]
    int left = 0, top = 0;                                // bitmap offset from the pen [px]
    long advance = 0;                                     // [1/64 px]
    unsigned index = 0;                                   // FreeType glyph index, for kerning
  };
  struct Face;

  const Glyph* glyph(FontFace face, int pixel_size, char32_t codepoint);
  bool pack(int width, int height, int& x, int& y);
  long kerning(FontFace face, int pixel_size, unsigned left, unsigned right);
  int pixel_size(float size) const;
  template <typename Visit>
  long layout(std::string_view text, FontFace face, int size, Visit visit);

  int supersample_;
  void* library_ = nullptr;  // FT_Library
  std::vector<std::unique_ptr<Face>> faces_;
  std::unordered_map<std::uint64_t, Glyph> glyphs_;
  std::unordered_map<std::uint64_t, long> kerning_;
  std::vector<std::uint8_t> atlas_;  // kAtlasSize x kAtlasSize alpha texels
  int shelf_x_ = 0, shelf_y_ = 0, shelf_height_ = 0;
  int dirty_min_y_ = 0, dirty_max_y_ = 0;  // rows to upload [min, max)
  unsigned texture_ = 0;
  bool overflowed_ = false;
};

}  // namespace susano::render
