// H-Anim conformance checks: one report per humanoid, each finding with a severity, a stable
// code, a message, the element it is about and its location. The verb is `hanim check`.
//
// Codes (E = error, W = warning, N = note):
//   level of articulation
//     W loa-above-content     the declared loa is higher than the content's actual LOA
//     W loa-below-content     the content has every joint of a higher LOA than declared
//     N loa-not-declared      no loa field (or -1)
//     W loa-title-mismatch    a WorldInfo title/info or humanoid info says "LOA n", the content
//                             is another LOA (DiamondMan)
//     W missing-joint         a joint of the declared LOA is absent
//   joints
//     E duplicate-joint-name  two joints share a name (BoxMan's two l_knee)
//     W duplicate-standard-joint  two joints map to one standard joint (l_wrist + l_radiocarpal)
//     W unnamed-joint         a joint with an empty name
//     W non-standard-joint    a name that maps to no standard joint (l_metatarsal_2)
//     N course-joint-name     a French course name (POIGNET G.), mapped
//     W joint-name-variant    a known non-standard spelling, mapped (l_calcaneocuboid)
//     W joint-name-case / joint-name-prefixed   mapped after case folding / a prefix
//     W wrong-parent          a standard joint whose nearest standard ancestor is not its
//                             standard parent (absent standard joints skipped) (Korean hips)
//     W joint-not-listed / joints-field-empty   joints missing from the `joints` field
//     W legacy-joint-name     an H-Anim 1.1 name in a version 2.x humanoid
//     W version-2-joint-name  a 2019-only name in a version 1.x humanoid
//     W unknown-version       a version other than 1.0, 1.1, 2.0, 2.1 (or empty)
//     E limit-count / W limit-count   llimit/ulimit with neither 0 nor 3 values (E), one of
//                             them given alone (W)
//     E limit-order           llimit[k] > ulimit[k]
//     W stiffness-range       stiffness outside [0, 1] or not 3 values
//   segments and sites
//     W non-standard-segment, W non-standard-site
//   skin
//     E skin-without-coord, E skin-index-out-of-range, W skin-weight-missing/-extra/-not-finite,
//     W skin-binding-count, W skin-weight-sum (weights not summing to 1 for some vertices),
//     E displacer-index-out-of-range
//   glTF
//     N gltf-joint-names      how many joints were named from VRM bones, which name family, or
//                             kept their node names (gltf/read_gltf.h)
#pragma once

#include <string>
#include <vector>

#include "hanim/humanoid.h"
#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim {

struct Finding {
  parser::Severity severity = parser::Severity::Warning;
  std::string code;
  std::string message;
  std::string subject;  // the joint/segment/site name it is about, if any
  parser::SourceLoc loc;
};

struct HumanoidReport {
  std::string name;
  int declaredLoa = -1;
  int actualLoa = -1;  // -1: not even LOA 0 (no humanoid_root)
  int joints = 0, standardJoints = 0, nonStandardJoints = 0, listedJoints = 0;
  int segments = 0, sites = 0, skinVertices = 0;
  std::vector<Finding> findings;
  HAnimRecognition recognition;  // which rule made the node a humanoid (node_kind.h)
  // The PROTOs its joints, segments, sites and displacers are instances of, one entry per
  // PROTO in tree order, with the rule that recognised each.
  std::vector<HAnimRecognition> partRecognitions;

  int count(parser::Severity s) const;
  const Finding* find(const std::string& code, const std::string& subject = {}) const;
};

// The highest LOA n (0..4) whose standard joints are all present with, as nearest ancestor
// among LOA n joints, their standard LOA n parent; -1 when none. The H-Anim 1.1 LOA 1 set
// (vl1 and vc4 instead of vl5, no metatarsophalangeal joints) also counts as LOA 1.
int actualLoa(const Humanoid& h);

// Every check on one humanoid. `scene` (optional) is used for WorldInfo titles.
HumanoidReport checkHumanoid(const Humanoid& h, const parser::Scene* scene = nullptr);

// Findings as diagnostics in `file` (severity unchanged, or warnings as errors with `strict`).
parser::Diagnostics toDiagnostics(const HumanoidReport& r, const std::string& file,
                                  bool strict = false);

}  // namespace hanim
