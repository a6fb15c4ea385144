// The interactive humanoid viewer (`hanim view`): a SoQt examiner window on a CoinHumanoid with
// a joint tree; selecting a joint shows one slider per degree of freedom (joint_dofs.h), and
// moving a slider poses the avatar live. "Save pose…" writes POSE.json (pose_json.h).
//
// Test mode: a script of lines, run one after another once the window is shown —
//   select JOINT        select a joint in the tree (name as written or standard name)
//   set x|y|z DEGREES   move that slider of the selected joint (as a user would)
//   wait MS             let the window run
//   screenshot PATH     draw a frame now and write the 3D area to PATH (PNG)
//   save PATH           write the pose as POSE.json
//   quit                close the window (exit 0)
// Blank lines and lines starting with # are skipped. A failing line quits with exit 1.
#pragma once

#include <string>

#include "hanim/humanoid.h"
#include "hanim/pose.h"
#include "parser/scene.h"
#include "viewer/image.h"

namespace hanim::viewer {

struct HumanoidWindowOptions {
  std::string title = "hanim view";
  int width = 800;  // of the 3D area
  int height = 700;
  Color background{0.2f, 0.2f, 0.25f};
  bool skeleton = false;   // draw the skeleton overlay even when the file has geometry
  std::string testScript;  // path of a test script (see above); empty: interactive
};

// Opens the window and runs until it is closed (or the script quits). Needs a display: returns 1
// with `error` set when there is none, or on a script error. Once per process.
int runHumanoidWindow(const Humanoid& humanoid, const parser::Scene& scene, const Pose& pose,
                      const HumanoidWindowOptions& options, std::string* error = nullptr);

}  // namespace hanim::viewer
