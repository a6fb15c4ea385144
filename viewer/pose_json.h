// POSE.json: joint rotations and translations by joint name, as `hanim render --pose` reads and
// the viewer's "Save pose" writes:
//   {"rotations": {"l_elbow": [x, y, z, angle]}, "translations": {"humanoid_root": [x, y, z]}}
// Angles in radians (SFRotation); joints are found by name as written or by standard name.
// A minimal reader kept in viewer/ until hanim/pose_file.h (for `hanim fk --pose`) lands.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"

namespace hanim::viewer {

// Sets the joints the text names in `pose` (others keep their values). False with `error` set
// for text that is not such a JSON object or a value of the wrong shape; unknown joint names
// are skipped with a line in `warnings`.
bool applyPoseJson(std::string_view text, const Humanoid& humanoid, Pose& pose, std::string& error,
                   std::vector<std::string>* warnings = nullptr);
// The same from a file; the error names the path.
bool applyPoseFile(const std::string& path, const Humanoid& humanoid, Pose& pose,
                   std::string& error, std::vector<std::string>* warnings = nullptr);

// Every joint's rotation, and the translations that differ from `rest` (or are non-zero when no
// rest is given), keyed by the joint's name (DEF when it has none).
std::string poseToJson(const Humanoid& humanoid, const Pose& pose, const Pose* rest = nullptr);

}  // namespace hanim::viewer
