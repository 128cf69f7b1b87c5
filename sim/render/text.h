// Text on frames (FreeType): site labels, the caption, the legend and the scale bar are drawn into
// the read-back image, glyph by glyph with their coverage as alpha, so they are the same on either
// GL backend and sharp at any map scale.
#pragma once

#include <memory>
#include <string>

#include "sim/render/gl_context.h"

namespace romie::sim {

struct Rgb8 {
  std::uint8_t r, g, b;
};

class TextPainter {
 public:
  // throws RenderError when the font cannot be read
  TextPainter(const std::string& font_path, int pixel_height);
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  int height() const { return pixel_height_; }
  int width(const std::string& utf8) const;  // advance of the whole text in pixels
  // the text with its baseline at row `baseline`, starting at column x
  void draw(Image& img, int x, int baseline, const std::string& utf8, Rgb8 colour) const;

 private:
  struct Face;
  std::unique_ptr<Face> face_;
  int pixel_height_;
};

// a filled rectangle, blended with `alpha` (0-255) over what is there
void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 colour, int alpha = 255);

// the font the frames use (DejaVu Sans from fonts-dejavu-core, found at configure time)
const std::string& frame_font();

}  // namespace romie::sim
