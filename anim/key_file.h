// Key files: keyframes written by hand as JSON, turned into a Clip for a given humanoid (the
// format, with a full example, is in docs/key-files.md).
//
//   {"name": "wave", "duration": 2, "loop": true, "interpolation": "linear",
//    "joints": {"EPAULE D.": [{"time": 0}, {"time": 1, "F": -30, "P": 120}, ...],
//               "COUDE D.": {"interpolation": "step", "keys": [...]}},
//    "root": [{"time": 0, "translation": [0, 0, 0]}, {"time": 2, "translation": [0, 0, 1]}]}
//
// - Joints by any name the humanoid answers to: its name or DEF, the 2019 standard name, an
//   H-Anim 1.1 name, a French course name ("POIGNET D.", name_mapping.h). "root" is the
//   humanoid's (first) root joint.
// - A key is {"time": seconds} plus a rotation, a translation [x, y, z] (metres, the joint's
//   `translation` field), or both. The rotation is either per DOF in degrees, "F" (X, flexion),
//   "T" (Y, twist), "P" (Z, pivot) about the axes of the joint's limitOrientation frame L,
//   composed as rotation = L · Rx(F) · Ry(T) · Rz(P) · L⁻¹ (ik/dofs.h; missing DOFs are 0), or
//   "axis": [x, y, z] with "angle" in degrees (the joint's `rotation` field as SFRotation).
//   Rotations are the joint's whole `rotation` field, not a change from its rest pose.
// - Limits (llimit / ulimit, the rule of ik::axisLimit): a DOF outside its range is clamped
//   (warning "keys-limit" at the value); an axis-angle key is split into L-frame X·Y·Z angles
//   (θy in [−90°, 90°]), clamped, and put back together.
// - Clip: named after "name" (else the file's stem), cycleInterval = "duration" (else the last
//   key's time), keys = time / duration, one rotation and/or translation track per joint.
//
// Diagnostics ("file:line:column", columns in bytes): errors "keys-json" (syntax; comments
// are allowed), "keys-format" (a value of the wrong type or a missing one), "keys-unknown-joint"
// (with the nearest name the humanoid has), "keys-duplicate-joint" (two entries for one joint),
// "keys-time" (negative, or past the duration), "keys-duration"; warnings "keys-unknown-field",
// "keys-duplicate-key" (a JSON key repeated: the last one is used), "keys-not-increasing" (the
// keys are sorted), "keys-limit". Every entry is checked, so one run reports every problem;
// a syntax error stops at once. The Clip holds what could be read.
#pragma once

#include <string>
#include <string_view>

#include "anim/clip.h"
#include "hanim/humanoid.h"

namespace hanim::anim {

// The clip a key file describes for `h`. `name` is used in diagnostics and for the default
// clip name.
Result<Clip> parseKeyFile(std::string_view text, const std::string& name, const Humanoid& h);
// Reads the file ("keys-unreadable" when it cannot be opened).
Result<Clip> readKeyFile(const std::string& path, const Humanoid& h);

// The joint `name` designates (name, DEF, standard, 1.1 or course name; "root"), or -1.
int resolveKeyJoint(const Humanoid& h, std::string_view name);
// The humanoid's joint name nearest to `name` (edit distance of the folded spellings), for
// "did you mean" messages; empty when nothing is near.
std::string suggestJointName(const Humanoid& h, std::string_view name);

}  // namespace hanim::anim
