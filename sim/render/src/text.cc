#include "sim/render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

namespace romie::sim {

struct TextPainter::Face {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
};

namespace {

// UTF-8 to code points; a malformed byte becomes U+FFFD
std::u32string decode(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    const int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) {
      out.push_back(0xFFFD), ++i;
      continue;
    }
    char32_t cp = n == 1 ? c : c & (0x7F >> n);
    for (int k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += n;
  }
  return out;
}

}  // namespace

TextPainter::TextPainter(const std::string& font_path, int pixel_height) : face_(std::make_unique<Face>()), pixel_height_(pixel_height) {
  if (FT_Init_FreeType(&face_->lib) != 0) throw RenderError("FreeType: cannot start");
  if (FT_New_Face(face_->lib, font_path.c_str(), 0, &face_->face) != 0) {
    FT_Done_FreeType(face_->lib);
    throw RenderError("FreeType: cannot read the font " + font_path + " (Debian package fonts-dejavu-core)");
  }
  FT_Set_Pixel_Sizes(face_->face, 0, pixel_height);
}

TextPainter::~TextPainter() {
  FT_Done_Face(face_->face);
  FT_Done_FreeType(face_->lib);
}

int TextPainter::width(const std::string& utf8) const {
  long w = 0;
  for (char32_t cp : decode(utf8))
    if (FT_Load_Char(face_->face, cp, FT_LOAD_DEFAULT) == 0) w += face_->face->glyph->advance.x >> 6;
  return static_cast<int>(w);
}

void TextPainter::draw(Image& img, int x, int baseline, const std::string& utf8, Rgb8 c) const {
  for (char32_t cp : decode(utf8)) {
    if (FT_Load_Char(face_->face, cp, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face_->face->glyph;
    for (unsigned row = 0; row < g->bitmap.rows; ++row)
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int px = x + g->bitmap_left + static_cast<int>(col), py = baseline - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
        const int a = g->bitmap.buffer[row * g->bitmap.pitch + col];
        std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(py) * img.width + px) * 3];
        p[0] = static_cast<std::uint8_t>((c.r * a + p[0] * (255 - a)) / 255);
        p[1] = static_cast<std::uint8_t>((c.g * a + p[1] * (255 - a)) / 255);
        p[2] = static_cast<std::uint8_t>((c.b * a + p[2] * (255 - a)) / 255);
      }
    x += static_cast<int>(g->advance.x >> 6);
  }
}

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 c, int alpha) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(img.width, x1), y1 = std::min(img.height, y1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
      p[0] = static_cast<std::uint8_t>((c.r * alpha + p[0] * (255 - alpha)) / 255);
      p[1] = static_cast<std::uint8_t>((c.g * alpha + p[1] * (255 - alpha)) / 255);
      p[2] = static_cast<std::uint8_t>((c.b * alpha + p[2] * (255 - alpha)) / 255);
    }
}

const std::string& frame_font() {
  static const std::string path = ROMIE_FRAME_FONT;
  return path;
}

}  // namespace romie::sim
