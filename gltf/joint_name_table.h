// The joint name table a glTF / VRM reading applied, from each HAnimJoint's "gltf-node"
// metadata (gltf/read_gltf.h), in the text form anim::readBvhNameMap reads back (--map).
#pragma once

#include <string>

#include "parser/scene.h"

namespace hanim::gltf {

// One `NODE HANIM  # source [from]` line per joint read from glTF, `-` where the joint kept its
// own name; empty when the scene holds no such joints.
std::string jointNameTable(const parser::Scene& scene);

}  // namespace hanim::gltf
