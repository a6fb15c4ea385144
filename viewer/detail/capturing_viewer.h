// An examiner viewer that can copy what it has just drawn: actualRedraw runs with the GL
// context current and before the buffer swap, so the back buffer holds the finished frame.
// Shared by window.cpp and humanoid_window.cpp.
#pragma once

#include <GL/gl.h>
#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>

#include <cstdlib>
#include <cstring>

#include "viewer/image.h"

namespace hanim::viewer::detail {

class CapturingViewer : public SoQtExaminerViewer {
 public:
  explicit CapturingViewer(QWidget* parent) : SoQtExaminerViewer(parent) {}

  bool captureNextFrame = false;
  Image captured;
  int framesDrawn = 0;

 protected:
  void actualRedraw() override {
    SoQtExaminerViewer::actualRedraw();
    ++framesDrawn;
    if (!captureNextFrame) return;
    captureNextFrame = false;
    const SbVec2s size = getGLSize();
    Image bottomUp(size[0], size[1], 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(isDoubleBuffer() ? GL_BACK : GL_FRONT);
    glReadPixels(0, 0, size[0], size[1], GL_RGB, GL_UNSIGNED_BYTE, bottomUp.pixels.data());
    captured = Image(size[0], size[1], 3);
    const std::size_t row = static_cast<std::size_t>(size[0]) * 3;
    for (int y = 0; y < size[1]; ++y)
      std::memcpy(captured.pixels.data() + y * row,
                  bottomUp.pixels.data() + (size[1] - 1 - y) * row, row);
  }
};

// Whether Qt has a display to open (X11, Wayland, or a platform chosen explicitly).
inline bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  return (display && *display) || (wayland && *wayland) || (platform && *platform);
}

}  // namespace hanim::viewer::detail
