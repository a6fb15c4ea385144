#include "viewer/image_stats.h"

#include <algorithm>
#include <cstdlib>

namespace hanim::viewer {

bool isForeground(const Image& image, int x, int y, Color background, int tolerance) {
  const std::uint8_t* p = image.at(x, y);
  const int bg[3] = {toByte(background.r), toByte(background.g), toByte(background.b)};
  for (int c = 0; c < 3; ++c)
    if (std::abs(static_cast<int>(p[c]) - bg[c]) > tolerance) return true;
  return false;
}

double foregroundShare(const Image& image, Color background, int tolerance) {
  if (image.empty()) return 0.0;
  long count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += isForeground(image, x, y, background, tolerance);
  return static_cast<double>(count) / (static_cast<double>(image.width) * image.height);
}

PixelBox foregroundBox(const Image& image, Color background, int tolerance) {
  PixelBox box{image.width, image.height, -1, -1};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (!isForeground(image, x, y, background, tolerance)) continue;
      box.xmin = std::min(box.xmin, x);
      box.ymin = std::min(box.ymin, y);
      box.xmax = std::max(box.xmax, x);
      box.ymax = std::max(box.ymax, y);
    }
  return box.empty() ? PixelBox{} : box;
}

Color meanForegroundColor(const Image& image, Color background, int tolerance) {
  double sum[3] = {0, 0, 0};
  long count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (!isForeground(image, x, y, background, tolerance)) continue;
      const std::uint8_t* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++count;
    }
  if (count == 0) return background;
  return {static_cast<float>(sum[0] / count / 255.0), static_cast<float>(sum[1] / count / 255.0),
          static_cast<float>(sum[2] / count / 255.0)};
}

}  // namespace hanim::viewer
