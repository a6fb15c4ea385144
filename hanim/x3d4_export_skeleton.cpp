// humanoidContentForX3d4: the nodes X3D 4.0 allows in a humanoid's `viewpoints` and `skeleton`
// (see detail/x3d4_export_steps.h).
#include <cctype>
#include <unordered_set>

#include "hanim/detail/x3d4_export_steps.h"
#include "parser/node_table.h"

namespace hanim::detail {
namespace {

using parser::Field;
using parser::FieldType;
using parser::Node;
using parser::NodePtr;

bool isType(const Node& n, std::string_view type) {
  if (n.proto || n.unknownType) return false;
  const parser::NodeTypeInfo* info = n.info ? n.info : parser::findNodeType(n.type);
  return info && info->name == type;
}

// X3D 4.0 names are NMTOKENs: letters, digits and . - _ : (bytes >= 0x80 taken as letters).
std::string nmtoken(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80 && !std::isalnum(u) && c != '.' && c != '-' && c != '_' && c != ':') c = '_';
  }
  return s;
}

class ContentRules {
 public:
  ContentRules(Node& h, const parser::Scene& scene, parser::Diagnostics& d, X3d4ExportReport& r)
      : humanoid_(h), scene_(scene), diags_(d), report_(r) {
    for (const char* field : {"viewpoints", "skeleton"})
      if (const Field* f = h.field(field))
        for (const NodePtr& c : f->value.nodes)
          if (c && isType(*c, "HAnimSite")) used_.insert(name(*c));
  }

  void viewpoints() {
    Field* vp = humanoid_.field("viewpoints");
    if (!vp) return;
    for (NodePtr& v : vp->value.nodes) {
      if (!v || isType(*v, "HAnimSite") || v->proto) continue;
      std::string base = v->def;
      if (const Field* d = v->field("description"); base.empty() && d && !d->value.strings.empty())
        base = d->value.strings[0];
      const std::string site = siteName(base.empty() ? "viewpoint" : base, "_view");
      warn("viewpoint-wrapped", *v,
           v->type + (v->def.empty() ? "" : " " + v->def) +
               " in the humanoid's viewpoints is wrapped in HAnimSite '" + site +
               "' (X3D lists sites there)");
      v = wrapped(v, site);
      ++report_.viewpointsWrapped;
    }
  }

  void skeleton() {
    Field* sk = humanoid_.field("skeleton");
    if (!sk) return;
    std::vector<NodePtr> out;
    std::unordered_set<const Node*> seen;
    for (const NodePtr& c : sk->value.nodes) entry(c, out, seen);
    sk->value.nodes = std::move(out);
  }

 private:
  Node& humanoid_;
  const parser::Scene& scene_;
  parser::Diagnostics& diags_;
  X3d4ExportReport& report_;
  std::unordered_set<std::string> used_;  // site names in use

  void warn(std::string code, const Node& n, std::string msg) {
    diags_.warning(std::move(code), scene_.sourcePath, n.loc, std::move(msg));
  }

  static std::string name(const Node& n) {
    const Field* f = n.field("name");
    return f && !f->value.strings.empty() ? f->value.strings[0] : std::string();
  }

  std::string siteName(const std::string& base, const std::string& suffix) {
    const std::string b = nmtoken(base);
    std::string s = b + suffix;
    for (int k = 2; !used_.insert(s).second; ++k) s = b + "_" + std::to_string(k) + suffix;
    return s;
  }

  static NodePtr wrapped(const NodePtr& n, const std::string& siteName) {
    auto site = std::make_shared<Node>();
    site->type = "HAnimSite";
    site->info = parser::findNodeType("HAnimSite");
    site->loc = n->loc;
    Field name{"name", {}, n->loc};
    name.value.type = FieldType::SFString;
    name.value.strings = {siteName};
    site->fields.push_back(std::move(name));
    Field kids{"children", {}, n->loc};
    kids.value.type = FieldType::MFNode;
    kids.value.nodes = {n};
    site->fields.push_back(std::move(kids));
    return site;
  }

  void entry(const NodePtr& c, std::vector<NodePtr>& out, std::unordered_set<const Node*>& seen) {
    if (!c) return;
    if (c->proto || c->unknownType || isType(*c, "HAnimJoint") || isType(*c, "HAnimSite")) {
      out.push_back(c);
      return;
    }
    if (isType(*c, "Group") && seen.insert(c.get()).second) {
      const Field* kids = c->field("children");
      const std::size_t count = kids ? kids->value.nodes.size() : 0;
      warn("skeleton-group-removed", *c,
           "a Group" + (c->def.empty() ? "" : " " + c->def) +
               " in the humanoid's skeleton (X3D 4.0 allows only HAnimJoint and HAnimSite "
               "there) is replaced by its " +
               std::to_string(count) + " children");
      ++report_.skeletonGroupsRemoved;
      if (kids)
        for (const NodePtr& k : kids->value.nodes) entry(k, out, seen);
      return;
    }
    const std::string site = siteName(c->def.empty() ? c->type : c->def, "_site");
    warn("skeleton-node-wrapped", *c,
         "a " + c->type + (c->def.empty() ? "" : " " + c->def) +
             " in the humanoid's skeleton (X3D 4.0 allows only HAnimJoint and HAnimSite there) "
             "is wrapped in HAnimSite '" +
             site + "' (no transform of its own: nothing moves)");
    out.push_back(wrapped(c, site));
    ++report_.skeletonNodesWrapped;
  }
};

}  // namespace

void humanoidContentForX3d4(Node& humanoid, const parser::Scene& scene, parser::Diagnostics& diags,
                            X3d4ExportReport& report) {
  ContentRules rules(humanoid, scene, diags, report);
  rules.viewpoints();
  rules.skeleton();
}

}  // namespace hanim::detail
