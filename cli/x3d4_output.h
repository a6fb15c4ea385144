// Scene outputs of the verbs that write animation into a humanoid's file (animate, edit,
// import-bvh): when the file is written as X3D 4 (XML or classic, version 4.x, which an
// HAnimMotion always makes it), it gets the same web-export rewrites as `hanim export`
// (hanim/x3d4_export.h: joints/segments/sites lists filled, sites out of joints, unique XML
// DEF names, motions in `motions`, defaults left out, profile and components), so that X_ITE
// and X3DOM load it without errors or warnings and it validates against the X3D 4.0 schema.
// X3D 3 and VRML97 outputs are written as they are.
#pragma once

#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::cli {

// True when the scene was rewritten for X3D 4.0. A scene whose humanoid is a PROTO instance
// (H-Anim 1.1) is left as it is, with the note "x3d4-not-prepared". Warnings
// "motion-write-joints-field" already in `diagnostics` are dropped when the joints lists were
// filled.
bool prepareX3d4Output(parser::Scene& scene, parser::Encoding encoding,
                       parser::Diagnostics& diagnostics);

}  // namespace hanim::cli
