// The web-export rewrites for X3D 4 outputs of the animation verbs (see x3d4_output.h).
#include "cli/x3d4_output.h"

#include "hanim/x3d4_export.h"

namespace hanim::cli {

bool prepareX3d4Output(parser::Scene& scene, parser::Encoding encoding,
                       parser::Diagnostics& diagnostics) {
  // The writers put the scene's own version in an X3D header (3.3 for a VRML97 scene).
  if (encoding == parser::Encoding::Vrml97 || scene.encoding == parser::Encoding::Vrml97 ||
      !scene.version.starts_with("4."))
    return false;
  parser::Diagnostics d;
  X3d4ExportReport report = prepareForX3d4(scene, d);
  if (!report.ok) {
    // An X3D 4 file with an H-Anim 1.1 PROTO humanoid: written as it is (`hanim upgrade`
    // makes native nodes), which is no error of the verb's.
    diagnostics.add(parser::Severity::Note, "x3d4-not-prepared", scene.sourcePath, {},
                    "the humanoid is a PROTO instance (H-Anim 1.1): written without the X3D "
                    "4.0 web-export rewrites (`hanim upgrade` first for those)");
    return false;
  }
  // The joints list now holds every skeleton joint, so the warning that a motion drives an
  // unlisted joint (anim/clip_write.h, given before this) no longer holds.
  parser::Diagnostics kept;
  for (const parser::Diagnostic& x : diagnostics.all())
    if (x.code != "motion-write-joints-field")
      kept.add(x.severity, x.code, x.file, x.loc, x.message);
  kept.append(d);
  diagnostics = std::move(kept);
  return true;
}

}  // namespace hanim::cli
