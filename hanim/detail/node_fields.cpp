#include "hanim/detail/node_fields.h"

#include <algorithm>
#include <cmath>

namespace hanim::detail {

using parser::FieldValue;
using parser::Node;

const FieldValue* findValue(const Node& n, std::string_view name) {
  if (const parser::Field* f = n.field(name)) return &f->value;
  for (const parser::ProtoDecl* p = n.proto; p; p = p->external ? p->resolved.get() : nullptr) {
    if (const parser::FieldDecl* d = p->findField(name); d && d->hasValue) return &d->value;
  }
  return nullptr;
}

bool hasValue(const Node& n, std::string_view name) { return findValue(n, name) != nullptr; }

double readNumber(const Node& n, std::string_view name, double fallback) {
  const FieldValue* v = findValue(n, name);
  return v && !v->numbers.empty() ? v->numbers[0] : fallback;
}

Vec3 readVec3(const Node& n, std::string_view name, const Vec3& fallback) {
  const FieldValue* v = findValue(n, name);
  if (!v || v->numbers.size() < 3) return fallback;
  return {v->numbers[0], v->numbers[1], v->numbers[2]};
}

Quat readRotation(const Node& n, std::string_view name) {
  const FieldValue* v = findValue(n, name);
  if (!v || v->numbers.size() < 4) return Quat::Identity();
  const auto& x = v->numbers;
  return quaternionFromAxisAngle(x[0], x[1], x[2], x[3]);
}

std::string readString(const Node& n, std::string_view name) {
  const FieldValue* v = findValue(n, name);
  return v && !v->strings.empty() ? v->strings[0] : std::string();
}

std::vector<std::string> readStrings(const Node& n, std::string_view name) {
  const FieldValue* v = findValue(n, name);
  return v ? v->strings : std::vector<std::string>{};
}

std::vector<double> readNumbers(const Node& n, std::string_view name) {
  const FieldValue* v = findValue(n, name);
  return v ? v->numbers : std::vector<double>{};
}

std::vector<std::int32_t> readInts(const Node& n, std::string_view name) {
  std::vector<std::int32_t> out;
  if (const FieldValue* v = findValue(n, name)) {
    out.reserve(v->numbers.size());
    for (double d : v->numbers) out.push_back(static_cast<std::int32_t>(std::lround(d)));
  }
  return out;
}

std::vector<Vec3> readVec3s(const Node& n, std::string_view name) {
  std::vector<Vec3> out;
  if (const FieldValue* v = findValue(n, name))
    for (std::size_t i = 0; i + 2 < v->numbers.size(); i += 3)
      out.emplace_back(v->numbers[i], v->numbers[i + 1], v->numbers[i + 2]);
  return out;
}

std::vector<Quat> readRotations(const Node& n, std::string_view name) {
  std::vector<Quat> out;
  if (const FieldValue* v = findValue(n, name))
    for (std::size_t i = 0; i + 3 < v->numbers.size(); i += 4) {
      const double* x = &v->numbers[i];
      out.push_back(quaternionFromAxisAngle(x[0], x[1], x[2], x[3]));
    }
  return out;
}

std::vector<parser::NodePtr> readNodes(const Node& n, std::string_view name) {
  std::vector<parser::NodePtr> out;
  if (const FieldValue* v = findValue(n, name))
    for (const parser::NodePtr& c : v->nodes)
      if (c) out.push_back(c);
  return out;
}

parser::NodePtr readNode(const Node& n, std::string_view name) {
  auto nodes = readNodes(n, name);
  return nodes.empty() ? nullptr : nodes.front();
}

TransformFields readTransformFields(const Node& n) {
  TransformFields f;
  f.translation = readVec3(n, "translation", Vec3::Zero());
  f.rotation = readRotation(n, "rotation");
  f.scale = readVec3(n, "scale", Vec3::Ones());
  f.scaleOrientation = readRotation(n, "scaleOrientation");
  f.center = readVec3(n, "center", Vec3::Zero());
  return f;
}

std::vector<parser::Field> extraFields(const Node& n, std::span<const std::string_view> known) {
  auto isKnown = [&](std::string_view name) {
    return std::find(known.begin(), known.end(), name) != known.end();
  };
  std::vector<parser::Field> out;
  for (const parser::Field& f : n.fields)
    if (!isKnown(f.name)) out.push_back(f);
  for (const parser::ProtoDecl* p = n.proto; p; p = p->external ? p->resolved.get() : nullptr) {
    for (const parser::FieldDecl& d : p->interface) {
      if (!d.hasValue || isKnown(d.name) || n.field(d.name)) continue;
      bool already = std::any_of(out.begin(), out.end(),
                                 [&](const parser::Field& f) { return f.name == d.name; });
      if (!already) out.push_back(parser::Field{d.name, d.value, d.loc});
    }
  }
  return out;
}

}  // namespace hanim::detail
