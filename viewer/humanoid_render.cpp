#include "viewer/humanoid_render.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hanim::viewer {

std::optional<CameraView> cameraViewFromName(std::string_view name) {
  if (name == "front") return CameraView::Front;
  if (name == "side") return CameraView::Side;
  if (name == "top") return CameraView::Top;
  if (name == "viewpoint") return CameraView::Viewpoint;
  return std::nullopt;
}

std::string_view cameraViewName(CameraView view) {
  switch (view) {
    case CameraView::Front:
      return "front";
    case CameraView::Side:
      return "side";
    case CameraView::Top:
      return "top";
    case CameraView::Viewpoint:
      return "viewpoint";
  }
  return "front";
}

SoPerspectiveCamera* makeCamera(CameraView view, SoNode* scene, const SbViewportRegion& viewport,
                                const std::vector<ViewpointCandidate>& viewpoints,
                                std::string* error) {
  constexpr float kHalfPi = std::numbers::pi_v<float> / 2;
  auto* camera = new SoPerspectiveCamera;
  switch (view) {
    case CameraView::Front:
      break;  // Coin's default looks down -Z
    case CameraView::Side:
      camera->orientation = SbRotation(SbVec3f(0, 1, 0), kHalfPi);
      break;
    case CameraView::Top:
      camera->orientation = SbRotation(SbVec3f(1, 0, 0), -kHalfPi);
      break;
    case CameraView::Viewpoint: {
      if (viewpoints.empty()) {
        if (error) *error = "the file has no Viewpoint (use --camera front, side or top)";
        camera->ref();
        camera->unref();
        return nullptr;
      }
      const ViewpointCandidate& v = viewpoints.front();
      camera->position = v.position;
      camera->orientation = v.orientation;
      const float aspect = viewport.getViewportAspectRatio();
      camera->heightAngle =
          aspect >= 1.0f ? v.fieldOfView : 2.0f * std::atan(std::tan(v.fieldOfView / 2) / aspect);
      SoGetBoundingBoxAction box(viewport);
      box.apply(scene);
      const SbBox3f b = box.getBoundingBox();
      if (!b.isEmpty()) {
        SbVec3f direction;
        v.orientation.multVec(SbVec3f(0, 0, -1), direction);
        const float radius = (b.getMax() - b.getMin()).length() / 2;
        const float distance = direction.dot(b.getCenter() - v.position);
        camera->nearDistance = std::max(distance - radius * 1.05f, radius * 0.01f);
        camera->farDistance = std::max(distance + radius * 1.05f, radius * 0.02f);
      }
      return camera;
    }
  }
  camera->viewAll(scene, viewport);
  return camera;
}

RenderResult renderHumanoid(CoinHumanoid& humanoid, const HumanoidRenderOptions& options) {
  const bool wasVisible = humanoid.skeletonVisible();
  humanoid.setSkeletonVisible(options.skeleton.value_or(!humanoid.hasGeometry()));
  const SbViewportRegion viewport(static_cast<short>(options.width),
                                  static_cast<short>(options.height));
  RenderResult result;
  std::string error;
  SoPerspectiveCamera* camera =
      options.width > 0 && options.height > 0
          ? makeCamera(options.camera, humanoid.root(), viewport, humanoid.viewpoints(), &error)
          : nullptr;
  if (!camera) {
    result.error = error.empty() ? "renderHumanoid: image size must be positive" : error;
  } else {
    auto* graph = new SoSeparator;
    graph->ref();
    graph->addChild(camera);
    graph->addChild(humanoid.root());
    RenderOptions render;
    render.width = options.width;
    render.height = options.height;
    render.background = options.background;
    result = renderToImage(graph, render);
    graph->unref();
  }
  humanoid.setSkeletonVisible(wasVisible);
  return result;
}

}  // namespace hanim::viewer
