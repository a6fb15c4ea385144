// Step 3 of upgradeScene: the ISO/IEC 19774-1:2019 names, and the DEF names, ROUTEs, EXPORTs
// and HAnimMotion joint lists that refer to the old ones.
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "hanim/detail/upgrade_steps.h"
#include "hanim/name_mapping.h"

namespace hanim::detail {
namespace upgrade_names_impl {

using parser::Node;
using parser::NodePtr;

class Renamer {
 public:
  Renamer(parser::Scene& scene, UpgradeReport& report, parser::Diagnostics& diags)
      : scene_(scene), report_(report), diags_(diags) {
    parser::forEachNode(scene_.body, [&](const NodePtr& n) {
      if (!n->def.empty()) defs_.insert(n->def);
    });
  }

  void humanoid(const Humanoid& h) {
    std::unordered_map<std::string, const Node*> taken;  // name -> node, per kind
    auto run = [&](const std::string& kind, const std::string& name, const std::string& standard,
                   const NodePtr& node, auto standardOf) {
      if (!node || standard.empty() || standard == name) return;
      if (auto it = taken.find(kind + ":" + standard);
          it != taken.end() && it->second != node.get()) {
        diags_.warning("name-kept", scene_.sourcePath, node->loc,
                       kind + " '" + name + "' keeps its name: another " + kind +
                           " of the humanoid already has the 2019 name '" + standard + "'");
        return;
      }
      taken[kind + ":" + standard] = node.get();
      setStringField(*node, "name", standard);
      report_.renamed.push_back({kind, name, standard});
      if (kind == "joint" && !name.empty()) jointNames_[name] = standard;
      if (node->def.empty()) return;
      std::string def = renamedDef(node->def, standard, standardOf);
      if (def == node->def) return;
      if (defs_.count(def)) {
        diags_.warning("def-kept", scene_.sourcePath, node->loc,
                       "DEF " + node->def + " is kept: the DEF name " + def + " is already used");
        return;
      }
      defs_.insert(def);
      defMap_[node->def] = def;
      node->def = def;
      ++report_.defsRenamed;
    };
    for (const Joint& j : h.joints) taken["joint:" + j.name] = j.origin.node.get();
    for (const Segment& s : h.segments) taken["segment:" + s.name] = s.origin.node.get();
    for (const Site& s : h.sites) taken["site:" + s.name] = s.origin.node.get();
    for (const Joint& j : h.joints) {
      if (j.standardName.empty() && matchJointName(j.name).kind == NameMatchKind::CourseNonStandard)
        diags_.warning("name-kept", scene_.sourcePath, j.origin.loc,
                       "joint '" + j.name + "' has no 2019 joint (it shares the centre of " +
                           std::string(matchJointName(j.name).related) + "); name kept");
      run("joint", j.name, j.standardName, j.origin.node, standardJointName);
    }
    for (const Segment& s : h.segments)
      run("segment", s.name, s.standardName, s.origin.node, standardSegmentName);
    for (const Site& s : h.sites)
      if (!s.viewpoint) run("site", s.name, s.standardName, s.origin.node, standardSiteName);
  }

  // References by DEF name (ROUTE, EXPORT) and by joint name (HAnimMotion.joints).
  void references() {
    for (parser::Statement& s : scene_.body.statements) {
      if (parser::Route* r = std::get_if<parser::Route>(&s)) {
        bool changed = false;
        for (std::string* end : {&r->fromNode, &r->toNode})
          if (auto it = defMap_.find(*end); it != defMap_.end()) {
            *end = it->second;
            changed = true;
          }
        report_.routesRewritten += changed ? 1 : 0;
      } else if (parser::Export* e = std::get_if<parser::Export>(&s)) {
        if (auto it = defMap_.find(e->localDef); it != defMap_.end()) e->localDef = it->second;
      }
    }
    if (jointNames_.empty()) return;
    parser::forEachNode(scene_.body, [&](const NodePtr& n) {
      if (n->type != "HAnimMotion") return;
      parser::Field* f = n->field("joints");
      if (!f || f->value.strings.empty()) return;
      std::istringstream words(f->value.strings[0]);
      std::string out;
      for (std::string w; words >> w;) {
        if (auto it = jointNames_.find(w); it != jointNames_.end()) w = it->second;
        out += (out.empty() ? "" : " ") + w;
      }
      f->value.strings[0] = out;
    });
  }

 private:
  parser::Scene& scene_;
  UpgradeReport& report_;
  parser::Diagnostics& diags_;
  std::unordered_set<std::string> defs_;
  std::unordered_map<std::string, std::string> defMap_;
  std::unordered_map<std::string, std::string> jointNames_;
};

}  // namespace upgrade_names_impl

void renameToStandard(parser::Scene& scene, const std::vector<Humanoid>& humanoids,
                      UpgradeReport& report, parser::Diagnostics& diags) {
  upgrade_names_impl::Renamer r(scene, report, diags);
  for (const Humanoid& h : humanoids) r.humanoid(h);
  r.references();
}

}  // namespace hanim::detail
