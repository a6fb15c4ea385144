// Poses written as JSON, for `hanim fk --pose` and tests:
//   {"rotations": {"JOINT": [x, y, z, angle_radians], ...},
//    "translations": {"JOINT": [x, y, z], ...}}
// Joints are named by any accepted name: the name as written, its standard name, the H-Anim 1.1
// name or the French course name (name_mapping.h). A pose replaces those joints' rotation or
// translation and leaves the others as they are.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hanim/humanoid.h"
#include "hanim/pose.h"

namespace hanim {

struct PoseFile {
  struct Rotation {
    std::string joint;
    Quat rotation;
    parser::SourceLoc loc;  // of the joint name in the JSON text
  };
  struct Translation {
    std::string joint;
    Vec3 translation;
    parser::SourceLoc loc;
  };
  std::string path;
  std::vector<Rotation> rotations;
  std::vector<Translation> translations;
};

// Parses the JSON text. Errors ("pose-json" with the line and column of a syntax error,
// "pose-format" for a value of the wrong shape) go to diagnostics; what could be read is kept.
Result<PoseFile> parsePoseFile(std::string_view text, const std::string& name);
// Reads a file ("pose-unreadable" when it cannot be opened).
Result<PoseFile> readPoseFile(const std::string& path);

// The tree index of the joint `name` designates in `h`, or -1.
int resolveJointName(const Humanoid& h, std::string_view name);

// Replaces the named joints' rotation/translation in `pose`. Unknown joints are errors
// "pose-unknown-joint" at the name's location in the pose file. False when there was one.
bool applyPoseFile(const Humanoid& h, const PoseFile& file, Pose& pose,
                   parser::Diagnostics& diagnostics);

}  // namespace hanim
