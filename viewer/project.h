// World points to pixel coordinates, with the camera a render used: lets tests and checks
// compare where something was drawn with where it should be.
#pragma once

#include <Inventor/SbMatrix.h>
#include <Inventor/SbVec3f.h>
#include <Inventor/SbViewVolume.h>

class SoCamera;
class SbViewportRegion;

namespace hanim::viewer {

// Continuous pixel coordinates, top row first: pixel (x, y) spans [x, x+1) x [y, y+1), so the
// image's centre is (width/2, height/2) — the convention of PixelBox::centerX/centerY.
struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

// The view volume `camera` renders with into `viewport`, seeing through `model` (the transforms
// above the camera). Works around Coin 4.0.0's SoCamera::getViewVolume(vp, resultvp, mm), which
// reads the aspect ratio from its output argument rather than from `vp`.
SbViewVolume cameraViewVolume(const SoCamera& camera, const SbViewportRegion& viewport,
                              const SbMatrix& model = SbMatrix::identity());

// Projects `world` through `viewVolume` (e.g. RenderResult::viewVolume) onto a width x height
// image. Points behind the camera come out mirrored; callers keep to visible points.
PixelPoint project(const SbViewVolume& viewVolume, const SbVec3f& world, int width, int height);

// The same with a camera that is not below any transform, for the given viewport (the camera's
// viewportMapping is honoured as Coin's render does).
PixelPoint project(const SoCamera& camera, const SbViewportRegion& viewport, const SbVec3f& world);

}  // namespace hanim::viewer
