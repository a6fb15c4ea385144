// Profiles and components of an X3D header: which components the built-in nodes of a scene
// need (each at the lowest level that covers its nodes, from the X3D 4.0 node table), what
// the X3D profiles provide (ISO/IEC 19775-1:2023 annexes), and the COMPONENT statements a
// header needs on top of its profile. Browsers build a node only when its component is
// declared (X_ITE: "Unknown node type 'HAnimHumanoid'" when the HAnim component was never
// loaded, "does not match component/profile statements" when another file loaded it).
// prepareForX3d4 (x3d4_export.h) chooses profile and components from these; `hanim convert`
// keeps the scene's own header and only adds what it lacks (declareMissingComponents).
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim {

using ComponentLevels = std::map<std::string, int, std::less<>>;

struct X3dProfile {
  std::string_view name;
  bool everything = false;  // Full: every component at every level
  ComponentLevels components;
};

// The profile of that name (Core, Interchange, CADInterchange, Interactive, MPEG4Interactive
// or its alias MPEG-4, Immersive, MedicalInterchange, Full), or nullptr.
const X3dProfile* findX3dProfile(std::string_view name);

// One component the scene's nodes need: the highest level any of its nodes needs, and the
// first node (document order) that needs that level.
struct ComponentUse {
  std::string name;  // X3D 4.0 spelling ("HAnim")
  int level = 0;
  std::string nodeType;
  parser::SourceLoc loc;
};

// Every component the built-in nodes of the scene need, PROTO bodies and PROTO field
// defaults included (the browser builds those nodes too), sorted by name. Node types X3D 4.0
// does not define are added to `unknownTypes` when given.
std::vector<ComponentUse> componentsUsed(const parser::Scene& scene,
                                         std::set<std::string>* unknownTypes = nullptr);

// The entries of `used` that neither the profile nor a COMPONENT statement of `declared`
// provides at the level needed. "H-Anim" (the X3D 3 name) in `declared` counts as "HAnim".
std::vector<ComponentUse> componentsLacking(const std::vector<ComponentUse>& used,
                                            const X3dProfile& profile,
                                            const std::vector<parser::Component>& declared);

// The component's name as a header of the scene's X3D version spells it: "H-Anim" before
// X3D 4.0 (a VRML97 scene written as X3D is 3.3), "HAnim" from 4.0 on; others unchanged.
std::string componentNameForVersion(std::string_view name, const parser::Scene& scene);

// For writers that keep the scene's own header (`hanim convert` to X3D): every component the
// nodes need and the header does not provide gets a COMPONENT statement at the lowest level
// that covers the nodes (a statement naming it at a lower level is raised instead), with a
// note at the first node that needs it: "component-added" / "component-raised". An empty
// profile counts as Immersive (what the writers write); an unknown profile name is left alone.
// Returns the statements added or raised.
std::vector<parser::Component> declareMissingComponents(parser::Scene& scene,
                                                        parser::Diagnostics& diagnostics);

}  // namespace hanim
