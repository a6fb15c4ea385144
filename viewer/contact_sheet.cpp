#include "viewer/contact_sheet.h"

#include <algorithm>
#include <cmath>

namespace hanim::viewer {

Image contactSheet(const std::vector<Image>& frames, const ContactSheetOptions& options) {
  if (frames.empty()) return {};
  const int n = static_cast<int>(frames.size());
  int columns = options.columns > 0
                    ? options.columns
                    : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)) - 1e-9));
  columns = std::clamp(columns, 1, n);
  const int rows = (n + columns - 1) / columns;
  const int gap = std::max(options.gap, 0);
  int cellW = 0, cellH = 0, channels = 3;
  for (const Image& f : frames) {
    cellW = std::max(cellW, f.width);
    cellH = std::max(cellH, f.height);
    if (f.channels == 4) channels = 4;
  }
  Image sheet(columns * cellW + (columns - 1) * gap, rows * cellH + (rows - 1) * gap, channels,
              options.background);
  for (int i = 0; i < n; ++i) {
    const Image& f = frames[i];
    const int x0 = (i % columns) * (cellW + gap);
    const int y0 = (i / columns) * (cellH + gap);
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        const std::uint8_t* src = f.at(x, y);
        std::uint8_t* dst = sheet.at(x0 + x, y0 + y);
        for (int c = 0; c < 3; ++c) dst[c] = src[c];
        if (channels == 4) dst[3] = f.channels == 4 ? src[3] : 255;
      }
  }
  return sheet;
}

}  // namespace hanim::viewer
