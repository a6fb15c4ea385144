#include "parser/node_table.h"

#include <algorithm>

#include "parser/detail/node_table_data.h"

namespace hanim::parser {
namespace {

// Generated tables are sorted by name, so lookups are binary searches over constant data:
// nothing is built at run time, hence nothing to synchronise between threads.
// The order of string_view's operator<, decided on the first byte when that differs (most steps
// of a search) without calling memcmp: readers look names up for every element and attribute.
inline bool nameLess(std::string_view a, std::string_view b) {
  if (!a.empty() && !b.empty() && a[0] != b[0])
    return static_cast<unsigned char>(a[0]) < static_cast<unsigned char>(b[0]);
  return a < b;
}

template <typename T>
const T* findByName(std::span<const T> items, std::string_view name) {
  auto it =
      std::lower_bound(items.begin(), items.end(), name,
                       [](const T& item, std::string_view n) { return nameLess(item.name, n); });
  return it != items.end() && it->name == name ? &*it : nullptr;
}

const FieldInfo* findInputOutput(std::span<const FieldInfo> fields, std::string_view name) {
  const FieldInfo* f = findByName(fields, name);
  return f && f->access == AccessType::InputOutput ? f : nullptr;
}

}  // namespace

const FieldInfo* NodeTypeInfo::findField(std::string_view fieldName) const {
  if (const FieldInfo* f = findByName(fields, fieldName)) return f;
  // Real fields named set_X or X_changed (set_fraction, value_changed) matched above.
  constexpr std::string_view kSet = "set_", kChanged = "_changed";
  if (fieldName.starts_with(kSet)) {
    if (const FieldInfo* f = findInputOutput(fields, fieldName.substr(kSet.size()))) return f;
  }
  if (fieldName.ends_with(kChanged)) {
    fieldName.remove_suffix(kChanged.size());
    return findInputOutput(fields, fieldName);
  }
  return nullptr;
}

const NodeTypeInfo* findNodeType(std::string_view name) {
  return findByName(detail::builtinNodeTypes(), name);
}

std::span<const NodeTypeInfo> allNodeTypes() { return detail::builtinNodeTypes(); }

std::string_view x3dNameOfVrml97Field(std::string_view nodeType, std::string_view vrmlField) {
  for (const detail::Vrml97Rename& r : detail::vrml97Renames())
    if (r.nodeType == nodeType && r.vrml97Field == vrmlField) return r.x3dField;
  return {};
}

std::string_view vrml97NameOfX3dField(std::string_view nodeType, std::string_view x3dField) {
  for (const detail::Vrml97Rename& r : detail::vrml97Renames())
    if (r.nodeType == nodeType && r.x3dField == x3dField) return r.vrml97Field;
  return {};
}

bool isVendorField(std::string_view nodeType, std::string_view field) {
  return nodeType == "FontStyle" && field == "renderType";  // H3D API
}

}  // namespace hanim::parser
