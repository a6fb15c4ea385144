#pragma once

#include <unordered_set>

namespace hanim::parser {
namespace detail {

template <typename Fn>
void walkNode(const NodePtr& n, std::unordered_set<const Node*>& seen, Fn& fn) {
  if (!n || !seen.insert(n.get()).second) return;
  fn(n);
  for (const Field& f : n->fields)
    for (const NodePtr& c : f.value.nodes) walkNode(c, seen, fn);
  for (const FieldDecl& f : n->userFields)
    for (const NodePtr& c : f.value.nodes) walkNode(c, seen, fn);
}

}  // namespace detail

template <typename Fn>
void forEachNode(const Body& body, Fn&& fn) {
  std::unordered_set<const Node*> seen;
  for (const Statement& s : body.statements)
    if (const NodePtr* n = std::get_if<NodePtr>(&s)) detail::walkNode(*n, seen, fn);
}

}  // namespace hanim::parser
