#include "parser/scene.h"

namespace hanim::parser {

std::string_view encodingName(Encoding e) {
  switch (e) {
    case Encoding::Vrml97:
      return "VRML97";
    case Encoding::Classic:
      return "X3D classic";
    case Encoding::Xml:
      return "X3D XML";
    case Encoding::Json:
      return "X3D JSON";
  }
  return "?";
}

std::size_t FieldValue::size() const {
  if (!isMultiple(type)) return 1;
  if (isNodeType(type)) return nodes.size();
  if (isStringType(type)) return strings.size();
  int c = componentCount(type);
  if (c > 0) return numbers.size() / static_cast<std::size_t>(c);
  // MFImage: count images by walking width*height headers.
  std::size_t count = 0;
  for (std::size_t i = 0; i + 2 < numbers.size(); ++count) {
    double pixels = numbers[i] * numbers[i + 1];
    if (!(pixels >= 0) || pixels > static_cast<double>(numbers.size())) return count + 1;
    i += 3 + static_cast<std::size_t>(pixels);
  }
  return count;
}

const Field* Node::field(std::string_view name) const {
  for (const Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

Field* Node::field(std::string_view name) {
  for (Field& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

const FieldDecl* ProtoDecl::findField(std::string_view n) const {
  for (const FieldDecl& f : interface)
    if (f.name == n) return &f;
  return nullptr;
}

std::vector<NodePtr> Scene::rootNodes() const {
  std::vector<NodePtr> out;
  for (const Statement& s : body.statements)
    if (const NodePtr* n = std::get_if<NodePtr>(&s)) out.push_back(*n);
  return out;
}

}  // namespace hanim::parser
