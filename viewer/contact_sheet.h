// Several frames laid out in a grid in one image (for `--frames N` renders).
#pragma once

#include <vector>

#include "viewer/image.h"

namespace hanim::viewer {

struct ContactSheetOptions {
  int columns = 0;     // 0: ceil(sqrt(N)), so the sheet is about square
  int gap = 0;         // pixels between cells (not around the border)
  Color background{};  // fills the gaps and the unused cells
};

// Frames are placed left to right, top to bottom, each at the top-left of a cell as large as
// the largest frame. The sheet has 4 channels if any frame has. Empty when `frames` is.
Image contactSheet(const std::vector<Image>& frames, const ContactSheetOptions& options = {});

}  // namespace hanim::viewer
