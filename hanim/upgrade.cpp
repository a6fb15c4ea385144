#include "hanim/upgrade.h"

#include <algorithm>
#include <cctype>

#include "hanim/checks.h"
#include "hanim/detail/upgrade_steps.h"
#include "hanim/humanoid.h"
#include "hanim/x3d4_export.h"
#include "parser/node_table.h"
#include "parser/proto_inline.h"

namespace hanim {
namespace upgrade_impl {

using parser::Field;
using parser::FieldType;
using parser::Node;
using parser::NodePtr;

// NMTOKEN: letters, digits and . - _ : (bytes >= 0x80 are taken as letters).
std::string nmtoken(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x80 || std::isalnum(u) || c == '.' || c == '-' || c == '_' || c == ':') continue;
    c = '_';
  }
  return out;
}

bool isInstance(const Node& n) { return n.proto != nullptr; }

class ContentRules {
 public:
  ContentRules(parser::Scene& scene, UpgradeReport& report, parser::Diagnostics& diags)
      : scene_(scene), report_(report), diags_(diags) {}

  void run() {
    std::vector<NodePtr> nodes;
    parser::forEachNode(scene_.body, [&](const NodePtr& n) { nodes.push_back(n); });
    for (const NodePtr& n : nodes) {
      if (!n->info || hanimKind(*n) == HAnimKind::None) continue;
      name(*n);
      if (hanimKind(*n) == HAnimKind::Joint) joint(*n);
    }
  }

 private:
  parser::Scene& scene_;
  UpgradeReport& report_;
  parser::Diagnostics& diags_;

  void warn(std::string code, const Node& n, std::string msg) {
    diags_.warning(std::move(code), scene_.sourcePath, n.loc, std::move(msg));
  }

  // X3D 4.0 names are NMTOKENs: an empty name is left out, other characters become `_`.
  void name(Node& n) {
    for (std::size_t i = 0; i < n.fields.size(); ++i) {
      Field& f = n.fields[i];
      if (f.name != "name" || f.value.type != FieldType::SFString) continue;
      const std::string old = f.value.strings.empty() ? std::string() : f.value.strings[0];
      if (old.empty()) {
        n.fields.erase(n.fields.begin() + static_cast<long>(i));
        return;
      }
      const std::string fixed = nmtoken(old);
      if (fixed == old) return;
      f.value.strings = {fixed};
      warn("name-changed", n,
           n.type + " name '" + old + "' is not an X3D NMTOKEN; written as '" + fixed + "'");
      return;
    }
  }

  // An HAnimJoint holds joints, segments (and displacers); anything else moves into its only
  // segment, which shares the joint's coordinate system.
  void joint(Node& j) {
    Field* ch = j.field("children");
    if (!ch) return;
    std::vector<NodePtr> keep, move;
    Node* segment = nullptr;
    int segments = 0;
    const std::vector<NodePtr> kids = ch->value.nodes;  // j.fields may grow below
    for (const NodePtr& c : kids) {
      if (!c) continue;
      const HAnimKind k = hanimKind(*c);
      if (k == HAnimKind::Segment) {
        segment = c.get();
        ++segments;
      }
      if (k == HAnimKind::Joint || k == HAnimKind::Segment || isInstance(*c)) {
        keep.push_back(c);
      } else if (k == HAnimKind::Displacer) {
        detail::setNodesField(j, "displacers", FieldType::MFNode)->value.nodes.push_back(c);
        ++report_.childrenMoved;
      } else {
        move.push_back(c);
      }
    }
    if (move.empty()) {
      j.field("children")->value.nodes = std::move(keep);
      return;
    }
    if (segments != 1) {
      for (const NodePtr& c : move)
        warn("child-not-allowed", *c,
             "a " + c->type + " directly in HAnimJoint " + label(j) +
                 " is not allowed by X3D 4.0, and the joint has " + std::to_string(segments) +
                 " segments to move it into; kept in place");
      return;
    }
    Field* sc = detail::setNodesField(*segment, "children", FieldType::MFNode);
    for (const NodePtr& c : move) {
      sc->value.nodes.push_back(c);
      warn("child-moved", *c,
           "a " + c->type + " directly in HAnimJoint " + label(j) +
               " is moved into its segment (X3D 4.0 allows only joints and segments there)");
      ++report_.childrenMoved;
    }
    j.field("children")->value.nodes = std::move(keep);
  }

  static std::string label(const Node& n) {
    if (const Field* f = n.field("name"); f && !f->value.strings.empty())
      return "'" + f->value.strings[0] + "'";
    return n.def.empty() ? std::string("(unnamed)") : "DEF " + n.def;
  }
};

// Per humanoid: the LOA of the content (or the one asked for). The version goes with
// prepareForX3d4: X3D 4.0 allows only "2.0", its default.
void setVersionAndLoa(parser::Scene& scene, const UpgradeOptions& options, UpgradeReport& report,
                      parser::Diagnostics& diags) {
  Result<std::vector<Humanoid>> built = buildHumanoids(scene);
  for (const Humanoid& h : built.value) {
    Node& n = *h.origin.node;
    if (!n.info) continue;  // a PROTO humanoid that was not converted
    const int content = actualLoa(h);
    const int loa = options.loa >= 0 ? options.loa : content;
    if (options.loa > content)
      diags.warning("loa-above-content", scene.sourcePath, n.loc,
                    "--loa " + std::to_string(options.loa) +
                        " is above the LOA of the joint set (" + std::to_string(content) + ")");
    std::erase_if(n.fields, [](const Field& f) { return f.name == "loa"; });
    if (loa >= 0) {
      Field f{"loa", {}, {}};
      f.value.type = FieldType::SFInt32;
      f.value.numbers = {static_cast<double>(loa)};
      n.fields.push_back(std::move(f));
    }
    report.loa.push_back(loa);
  }
}

}  // namespace upgrade_impl

UpgradeReport upgradeScene(parser::Scene& scene, const UpgradeOptions& options,
                           parser::Diagnostics& diagnostics) {
  UpgradeReport report;
  detail::convertHAnimProtos(scene, report, diagnostics);
  if (options.inlineProtos) {
    parser::InlineReport ir = parser::inlineProtoInstances(scene, diagnostics);
    report.protosInlined = ir.protos;
    report.instancesInlined = ir.instances;
    std::erase_if(report.protosKept, [&](const std::string& p) {
      return std::find(ir.declsRemoved.begin(), ir.declsRemoved.end(), p) != ir.declsRemoved.end();
    });
  }
  if (options.names == UpgradeNames::Standard2019) {
    Result<std::vector<Humanoid>> built = buildHumanoids(scene);
    detail::renameToStandard(scene, built.value, report, diagnostics);
  }
  upgrade_impl::ContentRules(scene, report, diagnostics).run();
  upgrade_impl::setVersionAndLoa(scene, options, report, diagnostics);
  // Viewpoints, skeleton content and fields X3D 4.0 lacks are export rules (x3d4_export.h).
  X3d4ExportReport web = prepareForX3d4(scene, diagnostics);
  report.x3d4 = web.ok;
  report.viewpointsWrapped = web.viewpointsWrapped;
  if (scene.encoding == parser::Encoding::Vrml97) scene.encoding = parser::Encoding::Xml;
  return report;
}

}  // namespace hanim
