// Shared by the headless viewer tests: every render in this binary runs with no X display, to
// prove the OSMesa path needs none.
#pragma once

#include <cstdlib>

#include "viewer/offscreen.h"

namespace hanim::test {

inline void initHeadless() {
  ::unsetenv("DISPLAY");
  viewer::initCoinOffscreen();
}

}  // namespace hanim::test
