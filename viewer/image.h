// An 8-bit RGB or RGBA raster, top row first: what renders produce and PNG files hold.
// Plain data, no Coin, so image checks and PNG I/O can be used (and tested) on their own.
#pragma once

#include <cstdint>
#include <vector>

namespace hanim::viewer {

// A colour with components in [0, 1].
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
};

// The 8-bit value a component in [0, 1] is stored as (clamped, rounded).
std::uint8_t toByte(float component);

struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;                  // 3 = RGB, 4 = RGBA
  std::vector<std::uint8_t> pixels;  // width * height * channels bytes, row y at y*width*channels

  Image() = default;
  // An image filled with `fill` (alpha 255 when channels is 4).
  Image(int w, int h, int c = 3, Color fill = {});

  bool empty() const { return width <= 0 || height <= 0 || pixels.empty(); }
  std::uint8_t* at(int x, int y) {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
};

}  // namespace hanim::viewer
