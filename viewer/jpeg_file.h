// JPEG files for textures (libjpeg), and reading a texture image by its content (PNG or JPEG).
#pragma once

#include <string>

#include "viewer/image.h"

namespace hanim::viewer {

// Reads a baseline or progressive JPEG (greyscale, RGB or YCbCr, CMYK refused) into RGB, top
// row first. Returns an empty image and sets `error` (when given) on failure.
Image readJpeg(const std::string& path, std::string* error = nullptr);

// PNG or JPEG by the file's first bytes (not its name); an empty image and `error` otherwise.
Image readTextureImage(const std::string& path, std::string* error = nullptr);

}  // namespace hanim::viewer
