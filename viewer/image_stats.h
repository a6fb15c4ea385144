// Measurements on rendered images, for tests and render checks: is anything drawn, and where.
// "Foreground" is every pixel whose colour differs from the background by more than a tolerance.
#pragma once

#include "viewer/image.h"

namespace hanim::viewer {

// Pixels are compared with this tolerance (per 8-bit component) unless told otherwise: enough
// to absorb rounding and dithering, far below any shaded surface's contrast.
inline constexpr int kDefaultTolerance = 8;

// An inclusive box of pixel indices (top row first). Empty when nothing was found.
struct PixelBox {
  int xmin = 0;
  int ymin = 0;
  int xmax = -1;
  int ymax = -1;

  bool empty() const { return xmax < xmin || ymax < ymin; }
  int width() const { return empty() ? 0 : xmax - xmin + 1; }
  int height() const { return empty() ? 0 : ymax - ymin + 1; }
  // The centre in continuous pixel coordinates, where pixel (x, y) spans [x, x+1) x [y, y+1):
  // the same coordinates `project` returns.
  double centerX() const { return (xmin + xmax + 1) / 2.0; }
  double centerY() const { return (ymin + ymax + 1) / 2.0; }
};

// Whether pixel (x, y) differs from `background` by more than `tolerance` in any of R, G, B.
bool isForeground(const Image& image, int x, int y, Color background,
                  int tolerance = kDefaultTolerance);

// The share in [0, 1] of pixels that are foreground; 0 for an empty image.
double foregroundShare(const Image& image, Color background, int tolerance = kDefaultTolerance);

// The smallest box holding every foreground pixel.
PixelBox foregroundBox(const Image& image, Color background, int tolerance = kDefaultTolerance);

// The mean colour of the foreground pixels (the background colour when there are none).
Color meanForegroundColor(const Image& image, Color background, int tolerance = kDefaultTolerance);

}  // namespace hanim::viewer
