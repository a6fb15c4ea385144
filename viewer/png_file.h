// PNG files for images (libpng). Writes are atomic so a reader never sees half a file.
#pragma once

#include <string>

#include "viewer/image.h"

namespace hanim::viewer {

// Writes `image` (RGB or RGBA) to `path`: first to a temporary file in the same folder, then
// renamed over `path`. Returns an empty string on success, else a message naming the path.
std::string writePng(const Image& image, const std::string& path);

// Reads a PNG into RGB (or RGBA when the file has alpha). Returns an empty image and sets
// `error` (when given) on failure.
Image readPng(const std::string& path, std::string* error = nullptr);

}  // namespace hanim::viewer
