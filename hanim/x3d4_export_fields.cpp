// fieldsForX3d4: fields X3D 4.0 lacks, or types differently, on built-in nodes (see
// detail/x3d4_export_steps.h).
#include <algorithm>

#include "hanim/detail/x3d4_export_steps.h"
#include "parser/node_table.h"

namespace hanim::detail {
namespace {

using parser::Field;
using parser::FieldType;
using parser::FieldValue;
using parser::Node;
using parser::NodePtr;

NodePtr newNode(const std::string& type) {
  auto n = std::make_shared<Node>();
  n->type = type;
  n->info = parser::findNodeType(type);
  return n;
}

Field stringField(const std::string& name, const std::string& value) {
  Field f{name, {}, {}};
  f.value.type = FieldType::SFString;
  f.value.strings = {value};
  return f;
}

// The node's metadata gets `extra` (Metadata* nodes): alone when the node had none and there is
// one, else in a MetadataSet "fieldsNotInX3D4" that also holds the old metadata. Written first:
// the schema wants the metadata element before the other children.
void addMetadata(Node& n, std::vector<NodePtr> extra) {
  if (extra.empty()) return;
  NodePtr old;
  if (Field* m = n.field("metadata"); m && !m->value.nodes.empty()) old = m->value.nodes.front();
  std::erase_if(n.fields, [](const Field& f) { return f.name == "metadata"; });
  NodePtr meta = extra.front();
  if (old || extra.size() > 1) {
    meta = newNode("MetadataSet");
    meta->fields.push_back(stringField("name", "fieldsNotInX3D4"));
    meta->fields.push_back(stringField("reference", n.type));
    Field v{"value", {}, {}};
    v.value.type = FieldType::MFNode;
    if (old) v.value.nodes.push_back(old);
    for (NodePtr& e : extra) v.value.nodes.push_back(std::move(e));
    meta->fields.push_back(std::move(v));
  }
  Field f{"metadata", {}, {}};
  f.value.type = FieldType::SFNode;
  f.value.nodes = {meta};
  n.fields.insert(n.fields.begin(), std::move(f));
}

// `v` (an MF list) as the SF type `to`: true when nothing was lost.
bool toSingle(FieldValue& v, FieldType to) {
  const std::size_t count = v.size();
  bool lossless = count <= 1;
  if (v.type == FieldType::MFBool && count > 1) {  // flags: on when any is on
    const bool any = std::any_of(v.numbers.begin(), v.numbers.end(), [](double b) { return b; });
    lossless = std::all_of(v.numbers.begin(), v.numbers.end(),
                           [&](double b) { return static_cast<bool>(b) == any; });
    v.numbers = {any ? 1.0 : 0.0};
  } else if (count > 1) {
    const auto width = static_cast<std::size_t>(parser::componentCount(to));
    v.numbers.resize(std::min(v.numbers.size(), width));
    v.strings.resize(std::min<std::size_t>(v.strings.size(), 1));
    v.nodes.resize(std::min<std::size_t>(v.nodes.size(), 1));
  }
  v.type = to;
  return lossless;
}

class FieldRules {
 public:
  FieldRules(const parser::Scene& scene, parser::Diagnostics& d, X3d4ExportReport& r)
      : scene_(scene), diags_(d), report_(r) {}

  void node(Node& n) {
    const parser::NodeTypeInfo* info = n.info;
    if (!info || n.proto || n.unknownType) return;
    std::vector<NodePtr> extra;
    std::vector<Field> kept;
    for (Field& f : n.fields) {
      const parser::FieldInfo* fi = info->findField(f.name);
      if (!fi) {
        lacking(n, f, extra);
      } else if (f.value.type != fi->type && f.value.type != FieldType::Unknown &&
                 parser::isMultiple(f.value.type) && parser::singleOf(f.value.type) == fi->type) {
        if (retype(n, f, fi->type, extra)) kept.push_back(std::move(f));
      } else {
        kept.push_back(std::move(f));
      }
    }
    n.fields = std::move(kept);
    addMetadata(n, std::move(extra));
  }

 private:
  const parser::Scene& scene_;
  parser::Diagnostics& diags_;
  X3d4ExportReport& report_;

  void lacking(const Node& n, const Field& f, std::vector<NodePtr>& extra) {
    const std::string what = n.type + "." + f.name + " is not an X3D 4.0 field";
    if (NodePtr m = metadataFor(f.name, f.value)) {
      extra.push_back(std::move(m));
      ++report_.fieldsAsMetadata;
      diags_.warning("field-as-metadata", scene_.sourcePath, f.loc,
                     what + " (a browser extension or an older version's field): kept as " +
                         extra.back()->type + " '" + f.name + "' in the node's metadata");
      return;
    }
    ++report_.fieldsDropped;
    diags_.warning("field-dropped", scene_.sourcePath, f.loc,
                   what + ", and its nodes cannot be metadata: dropped");
  }

  // False when the field goes: an empty list, which the X3D 4.0 default stands for.
  bool retype(const Node& n, Field& f, FieldType to, std::vector<NodePtr>& extra) {
    const FieldValue before = f.value;
    const std::string from(parser::fieldTypeName(before.type));
    const bool lossless = toSingle(f.value, to);
    ++report_.fieldsRetyped;
    std::string msg = n.type + "." + f.name + " is " + from + " in this file and " +
                      std::string(parser::fieldTypeName(to)) + " in X3D 4.0";
    if (!lossless) {
      if (NodePtr m = metadataFor(f.name, before)) extra.push_back(std::move(m));
      msg += ": written as one value, the " + std::to_string(before.size()) +
             " values kept in the node's metadata";
    }
    if (before.size() == 0) msg += ": the empty list left out (the X3D 4.0 default)";
    diags_.warning("field-retyped", scene_.sourcePath, f.loc, msg);
    return before.size() > 0;
  }
};

}  // namespace

void forEachBody(parser::Body& body, const std::function<void(parser::Body&)>& fn) {
  fn(body);
  for (parser::Statement& s : body.statements)
    if (auto* p = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&s); p && *p && !(*p)->external)
      forEachBody((*p)->body, fn);
}

NodePtr metadataFor(const std::string& name, const FieldValue& v) {
  FieldValue value = v;
  std::string type;
  const FieldType t = parser::singleOf(v.type);
  if (v.type == FieldType::Unknown) {
    type = "MetadataString";
    value.type = FieldType::MFString;
    value.strings = {v.raw};
    value.raw.clear();
  } else if (parser::isStringType(t)) {
    type = "MetadataString";
    value.type = FieldType::MFString;
  } else if (parser::isBoolType(t)) {
    type = "MetadataBoolean";
    value.type = FieldType::MFBool;
  } else if (parser::isIntegerType(t)) {
    type = "MetadataInteger";
    value.type = FieldType::MFInt32;
  } else if (parser::isNodeType(t)) {
    for (const NodePtr& c : v.nodes)
      if (!c || !c->type.starts_with("Metadata")) return nullptr;
    type = "MetadataSet";
    value.type = FieldType::MFNode;
  } else {
    const std::string_view tn = parser::fieldTypeName(t);
    const bool dbl = t == FieldType::SFDouble || t == FieldType::SFTime || tn.ends_with("d");
    type = dbl ? "MetadataDouble" : "MetadataFloat";
    value.type = dbl ? FieldType::MFDouble : FieldType::MFFloat;
  }
  NodePtr m = newNode(type);
  m->fields.push_back(stringField("name", name));
  m->fields.push_back(Field{"value", std::move(value), {}});
  return m;
}

void fieldsForX3d4(parser::Scene& scene, parser::Diagnostics& diags, X3d4ExportReport& report) {
  FieldRules rules(scene, diags, report);
  forEachBody(scene.body, [&](parser::Body& b) {
    std::vector<NodePtr> nodes;  // collected first: the rules add metadata nodes
    parser::forEachNode(b, [&](const NodePtr& n) { nodes.push_back(n); });
    for (const NodePtr& n : nodes) rules.node(*n);
  });
}

}  // namespace hanim::detail
