// Profiles and components of X3D headers (see x3d4_export_components.h).
#include "hanim/x3d4_export_components.h"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "parser/node_table.h"

namespace hanim {
namespace x3d4_export_components_detail {

using parser::Node;
using parser::NodePtr;

// ISO/IEC 19775-1:2023 (X3D 4.0) profile tables: Annex A Core, B Interchange, C Interactive,
// D MPEG-4 interactive, E Immersive, F Full, H CADInterchange, and the Medical interchange
// profile of X3D 3.3 Annex L. X_ITE 15's SupportedProfiles agree.
const std::array<X3dProfile, 8>& profiles() {
  static const std::array<X3dProfile, 8> k = {{
      {"Core", false, {{"Core", 1}}},
      {"Interchange",
       false,
       {{"Core", 1},
        {"EnvironmentalEffects", 1},
        {"Geometry3D", 2},
        {"Grouping", 1},
        {"Interpolation", 2},
        {"Lighting", 1},
        {"Navigation", 1},
        {"Networking", 1},
        {"Rendering", 3},
        {"Shape", 1},
        {"Texturing", 2},
        {"Time", 1}}},
      {"Interactive",
       false,
       {{"Core", 1},
        {"EnvironmentalEffects", 1},
        {"EnvironmentalSensor", 1},
        {"EventUtilities", 1},
        {"Geometry3D", 3},
        {"Grouping", 2},
        {"Interpolation", 2},
        {"KeyDeviceSensor", 1},
        {"Lighting", 2},
        {"Navigation", 1},
        {"Networking", 2},
        {"PointingDeviceSensor", 1},
        {"Rendering", 3},
        {"Shape", 1},
        {"Texturing", 2},
        {"Time", 1}}},
      {"MPEG4Interactive",
       false,
       {{"Core", 1},
        {"EnvironmentalEffects", 1},
        {"EnvironmentalSensor", 1},
        {"Geometry3D", 2},
        {"Grouping", 2},
        {"Interpolation", 2},
        {"Lighting", 2},
        {"Navigation", 1},
        {"Networking", 2},
        {"PointingDeviceSensor", 1},
        {"Rendering", 1},
        {"Shape", 1},
        {"Texturing", 1},
        {"Time", 1}}},
      {"Immersive",
       false,
       {{"Core", 2},
        {"EnvironmentalEffects", 2},
        {"EnvironmentalSensor", 2},
        {"EventUtilities", 1},
        {"Geometry2D", 1},
        {"Geometry3D", 4},
        {"Grouping", 2},
        {"Interpolation", 2},
        {"KeyDeviceSensor", 2},
        {"Lighting", 2},
        {"Navigation", 2},
        {"Networking", 3},
        {"PointingDeviceSensor", 1},
        {"Rendering", 3},
        {"Scripting", 1},
        {"Shape", 2},
        {"Sound", 1},
        {"Text", 2},
        {"Texturing", 3},
        {"Time", 1}}},
      {"Full", true, {}},
      {"CADInterchange",
       false,
       {{"CADGeometry", 2},
        {"Core", 1},
        {"Grouping", 1},
        {"Lighting", 1},
        {"Navigation", 3},
        {"Networking", 2},
        {"Rendering", 4},
        {"Shaders", 1},
        {"Shape", 2},
        {"Texturing", 2}}},
      {"MedicalInterchange",
       false,
       {{"Core", 1},
        {"EnvironmentalEffects", 1},
        {"EventUtilities", 1},
        {"Geometry2D", 2},
        {"Geometry3D", 2},
        {"Grouping", 3},
        {"Interpolation", 2},
        {"Lighting", 1},
        {"Navigation", 3},
        {"Networking", 2},
        {"Rendering", 5},
        {"Shape", 3},
        {"Text", 2},
        {"Texturing", 2},
        {"Texturing3D", 2},
        {"Time", 1},
        {"VolumeRendering", 4}}},
  }};
  return k;
}

// The X3D 4.0 name of a component as a header may spell it (X3D 3 calls HAnim "H-Anim").
std::string_view canonicalName(std::string_view name) {
  return name == "H-Anim" ? std::string_view("HAnim") : name;
}

struct UseCollector {
  std::map<std::string, ComponentUse, std::less<>> byName;
  std::set<std::string>* unknown = nullptr;
  std::unordered_set<const Node*> seen;

  void node(const NodePtr& n) {
    if (!n || !seen.insert(n.get()).second) return;
    const parser::NodeTypeInfo* info = n->info;
    if (!info && !n->proto && !n->unknownType && !n->type.empty())
      info = parser::findNodeType(n->type);
    if (info) {
      ComponentUse& u = byName[std::string(info->component)];
      if (info->level > u.level) {
        u.name = std::string(info->component);
        u.level = info->level;
        u.nodeType = std::string(info->name);
        u.loc = n->loc;
      }
    } else if (n->unknownType && unknown) {
      unknown->insert(n->type);
    }
    for (const parser::Field& f : n->fields)
      if (parser::isNodeType(f.value.type))
        for (const NodePtr& c : f.value.nodes) node(c);
    for (const parser::FieldDecl& f : n->userFields)
      if (parser::isNodeType(f.type))
        for (const NodePtr& c : f.value.nodes) node(c);
  }

  void body(const parser::Body& b) {
    for (const parser::Statement& s : b.statements) {
      if (const NodePtr* n = std::get_if<NodePtr>(&s)) node(*n);
      if (const auto* p = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&s)) {
        if (!*p) continue;
        body((*p)->body);
        for (const parser::FieldDecl& f : (*p)->interface)
          for (const NodePtr& c : f.value.nodes) node(c);
      }
    }
  }
};

}  // namespace x3d4_export_components_detail

const X3dProfile* findX3dProfile(std::string_view name) {
  using namespace x3d4_export_components_detail;
  if (name == "MPEG-4") name = "MPEG4Interactive";
  for (const X3dProfile& p : profiles())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<ComponentUse> componentsUsed(const parser::Scene& scene,
                                         std::set<std::string>* unknownTypes) {
  x3d4_export_components_detail::UseCollector c;
  c.unknown = unknownTypes;
  c.body(scene.body);
  std::vector<ComponentUse> out;
  for (auto& [name, use] : c.byName) out.push_back(std::move(use));
  return out;
}

std::vector<ComponentUse> componentsLacking(const std::vector<ComponentUse>& used,
                                            const X3dProfile& profile,
                                            const std::vector<parser::Component>& declared) {
  using x3d4_export_components_detail::canonicalName;
  std::vector<ComponentUse> out;
  if (profile.everything) return out;
  for (const ComponentUse& u : used) {
    int have = 0;
    if (auto it = profile.components.find(u.name); it != profile.components.end())
      have = it->second;
    for (const parser::Component& c : declared)
      if (canonicalName(c.name) == u.name) have = std::max(have, c.level);
    if (have < u.level) out.push_back(u);
  }
  return out;
}

std::string componentNameForVersion(std::string_view name, const parser::Scene& scene) {
  // The version the writers put in the header (parser/write.h: 3.3 for a VRML97 scene).
  bool x3d4 = scene.encoding != parser::Encoding::Vrml97 && scene.version.starts_with("4.");
  if (x3d4 || (name != "HAnim" && name != "H-Anim")) return std::string(name);
  return "H-Anim";
}

std::vector<parser::Component> declareMissingComponents(parser::Scene& scene,
                                                        parser::Diagnostics& diagnostics) {
  using x3d4_export_components_detail::canonicalName;
  std::string profileName = scene.profile.empty() ? "Immersive" : scene.profile;
  const X3dProfile* profile = findX3dProfile(profileName);
  std::vector<parser::Component> changed;
  if (!profile) return changed;
  for (const ComponentUse& u :
       componentsLacking(componentsUsed(scene), *profile, scene.components)) {
    auto existing =
        std::find_if(scene.components.begin(), scene.components.end(),
                     [&](const parser::Component& c) { return canonicalName(c.name) == u.name; });
    std::string why = u.nodeType + " needs " + u.name + " level " + std::to_string(u.level);
    if (existing != scene.components.end()) {
      diagnostics.add(parser::Severity::Note, "component-raised", scene.sourcePath, u.loc,
                      why + ": COMPONENT " + existing->name + ":" +
                          std::to_string(existing->level) + " raised to level " +
                          std::to_string(u.level));
      existing->level = u.level;
      changed.push_back(*existing);
      continue;
    }
    parser::Component c;
    c.name = componentNameForVersion(u.name, scene);
    c.level = u.level;
    diagnostics.add(parser::Severity::Note, "component-added", scene.sourcePath, u.loc,
                    why + ", which profile " + profileName + " does not provide: COMPONENT " +
                        c.name + ":" + std::to_string(c.level) + " added to the header");
    scene.components.push_back(c);
    changed.push_back(c);
  }
  return changed;
}

}  // namespace hanim
