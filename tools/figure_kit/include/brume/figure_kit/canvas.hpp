// Canvas: an RGBA8 image that tools draw plots, figure grids and labels into (5×7 bitmap font), written as PNG.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::figure_kit {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgba8 background);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  void fill_rect(int x0, int y0, int x1, int y1, Rgba8 c);  // half-open [x0,x1)×[y0,y1), clipped
  void hline(int x0, int x1, int y, Rgba8 c) { fill_rect(x0, y, x1, y + 1, c); }
  void vline(int x, int y0, int y1, Rgba8 c) { fill_rect(x, y0, x + 1, y1, c); }
  // Text at pixel scale `scale`; lower case is drawn as upper case. Returns the advance in pixels.
  int draw_text(int x, int y, std::string_view text, Rgba8 c, int scale = 1);
  static int text_width(std::string_view text, int scale = 1) { return static_cast<int>(text.size()) * 6 * scale; }

  [[nodiscard]] Status write_png(const std::string& path) const;
  [[nodiscard]] const std::vector<std::uint8_t>& pixels() const { return pixels_; }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
};

// Writes tightly packed RGBA8 rows (top row first) as a PNG; names the path on failure.
Status write_png_rgba8(const std::string& path, int width, int height, const std::uint8_t* rgba);

}  // namespace brume::figure_kit
