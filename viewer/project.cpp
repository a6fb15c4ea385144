#include "viewer/project.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/nodes/SoCamera.h>

namespace hanim::viewer {

SbViewVolume cameraViewVolume(const SoCamera& camera, const SbViewportRegion& viewport,
                              const SbMatrix& model) {
  SbViewportRegion used = viewport;  // must hold the viewport on entry, see the header
  return camera.getViewVolume(viewport, used, model);
}

PixelPoint project(const SbViewVolume& viewVolume, const SbVec3f& world, int width, int height) {
  SbVec3f normalized;  // x, y in [0, 1] with y up
  viewVolume.projectToScreen(world, normalized);
  return {static_cast<double>(normalized[0]) * width,
          (1.0 - static_cast<double>(normalized[1])) * height};
}

PixelPoint project(const SoCamera& camera, const SbViewportRegion& viewport, const SbVec3f& world) {
  // The CROP_* mappings draw into a sub-rectangle ("used") of the viewport.
  SbViewportRegion used = viewport;  // see cameraViewVolume
  const SbViewVolume volume = camera.getViewVolume(viewport, used);
  const SbVec2s full = viewport.getViewportSizePixels();
  const SbVec2s origin = used.getViewportOriginPixels();
  const SbVec2s size = used.getViewportSizePixels();
  const PixelPoint inUsed = project(volume, world, size[0], size[1]);
  return {origin[0] + inUsed.x, (full[1] - origin[1] - size[1]) + inUsed.y};
}

}  // namespace hanim::viewer
