#include "viewer/image.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hanim::viewer {

std::uint8_t toByte(float component) {
  const float clamped = std::clamp(component, 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

Image::Image(int w, int h, int c, Color fill) : width(w), height(h), channels(c) {
  assert(c == 3 || c == 4);
  const std::uint8_t rgba[4] = {toByte(fill.r), toByte(fill.g), toByte(fill.b), 255};
  pixels.resize(static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0) * c);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = rgba[i % c];
}

}  // namespace hanim::viewer
