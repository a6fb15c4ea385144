// The steps of upgradeScene (upgrade.h), one source file each.
#pragma once

#include <string>
#include <string_view>

#include "hanim/humanoid.h"
#include "hanim/upgrade.h"
#include "parser/diagnostic.h"
#include "parser/scene.h"

namespace hanim::detail {

// Step 1 (upgrade_protos.cpp): H-Anim PROTO instances -> native nodes; their declarations out.
void convertHAnimProtos(parser::Scene& scene, UpgradeReport& report, parser::Diagnostics& diags);

// Step 3 (upgrade_names.cpp): 2019 names for the joints, segments and sites of `humanoids`
// (built from `scene`), with DEFs, ROUTEs, EXPORTs and HAnimMotion joints following.
void renameToStandard(parser::Scene& scene, const std::vector<Humanoid>& humanoids,
                      UpgradeReport& report, parser::Diagnostics& diags);

// The DEF `def` renamed for a node whose name becomes `target`: the longest tail of `def` after
// a `_` (or all of it) that `standardOf` maps to `target` is replaced by `target`
// (hanim_l_wrist -> hanim_l_radiocarpal); `def` itself when no tail maps.
template <typename StandardOf>
std::string renamedDef(const std::string& def, const std::string& target, StandardOf standardOf) {
  for (std::size_t k = def.size(); k-- > 0;) {
    if (k > 0 && def[k - 1] != '_') continue;
    if (std::string(standardOf(std::string_view(def).substr(k))) == target)
      return def.substr(0, k) + target;
  }
  return def;
}

// Node helpers shared by the steps.
parser::Field* setStringField(parser::Node& n, const std::string& name, const std::string& value);
parser::Field* setNodesField(parser::Node& n, const std::string& name, parser::FieldType type);

}  // namespace hanim::detail
