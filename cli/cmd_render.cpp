// hanim render FILE -o OUT.png: a picture of the humanoid, headless (no display needed).
// Built only with the viewer (HANIM_HAVE_VIEWER).
#ifdef HANIM_HAVE_VIEWER
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "cli/viewer_input.h"
#include "viewer/coin_humanoid.h"
#include "viewer/humanoid_render.h"
#include "viewer/png_file.h"

namespace hanim::cli {
namespace {

struct Opts {
  std::string file, out, pose, size = "480x640", camera = "front", clip;
  double time = -1;
  int frames = 0;
  bool skeleton = false;
};

int run(const Opts& o) {
  int width = 0, height = 0;
  char tail = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 ||
      height <= 0 || width > 8192 || height > 8192) {
    std::cerr << "hanim render: error: --size must be WxH (e.g. 480x640), not '" << o.size << "'\n";
    return kExitUnreadable;
  }
  const auto camera = viewer::cameraViewFromName(o.camera);
  if (!camera) {
    std::cerr << "hanim render: error: --camera must be front, side, top or viewpoint, not '"
              << o.camera << "'\n";
    return kExitUnreadable;
  }
  // Clips (anim/clip.h, anim/scene_animation.h) are not on main yet.
  if (o.time >= 0 || !o.clip.empty() || o.frames > 0) {
    std::cerr << "hanim render: error: --time, --clip and --frames are not yet supported "
                 "(they need the animation clips); render a --pose instead\n";
    return kExitUnreadable;
  }
  ViewerInput input;
  if (const int code = loadViewerInput("render", o.file, o.pose, input); code >= 0) return code;

  viewer::CoinHumanoid coin(input.humanoid, input.scene);
  for (const std::string& w : coin.warnings()) std::cerr << o.file << ": warning: " << w << '\n';
  coin.update(input.pose);
  viewer::HumanoidRenderOptions options;
  options.width = width;
  options.height = height;
  options.camera = *camera;
  if (o.skeleton) options.skeleton = true;
  const viewer::RenderResult render = viewer::renderHumanoid(coin, options);
  if (!render.ok()) {
    std::cerr << "hanim render: error: " << render.error << '\n';
    return kExitErrors;
  }
  if (const std::string error = viewer::writePng(render.image, o.out); !error.empty()) {
    std::cerr << "hanim render: error: " << error << '\n';
    return kExitErrors;
  }
  std::cout << "wrote " << o.out << " (" << width << "x" << height << ", " << o.camera
            << " camera)\n";
  return input.hadErrors ? kExitErrors : kExitOk;
}

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<Opts>();
  CLI::App* cmd =
      app.add_subcommand("render", "Draw the humanoid into a PNG, headless (no display needed)");
  cmd->add_option("FILE", opts->file, "Input file (.wrl .x3dv .x3d, gzip too)")->required();
  cmd->add_option("-o,--output", opts->out, "Output PNG")->required();
  cmd->add_option("--pose", opts->pose,
                  "POSE.json: {\"rotations\": {\"JOINT\": [x, y, z, angle]}, "
                  "\"translations\": {\"JOINT\": [x, y, z]}}");
  cmd->add_option("--size", opts->size, "Image size WxH (default 480x640)");
  cmd->add_option("--camera", opts->camera,
                  "front (along -Z), side (along -X), top (down -Y) or viewpoint (the file's "
                  "first Viewpoint); default front");
  cmd->add_flag("--skeleton", opts->skeleton,
                "Draw the skeleton (joint spheres, bones, sites) over the geometry");
  cmd->add_option("--time", opts->time, "Time in seconds into the clip (not yet supported)");
  cmd->add_option("--clip", opts->clip, "Clip name (not yet supported)");
  cmd->add_option("--frames", opts->frames, "N frames in a contact sheet (not yet supported)");
  cmd->callback([opts, &exitCode] { exitCode = run(*opts); });
}

HANIM_REGISTER_COMMAND(40, "render", addRenderCommand);

}  // namespace
}  // namespace hanim::cli
#endif  // HANIM_HAVE_VIEWER
