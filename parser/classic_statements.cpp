// PROTO, EXTERNPROTO, ROUTE, IMPORT and EXPORT statements. Inside a node body they are hoisted
// into the enclosing scene or PROTO body.
#include "parser/detail/classic_parser.h"

namespace hanim::parser::detail {

void ClassicParser::parseInterface(ProtoDecl& proto, bool external) {
  const Token& open = lex_->peek();
  if (!open.is(TokenKind::LBracket)) {
    error("unexpected-token", open.loc,
          "expected '[' to begin the interface of " + proto.name + ", found " + tokenText(open));
    return;
  }
  Token openTok = lex_->next();
  while (!stopped()) {
    const Token& t = lex_->peek();
    if (t.is(TokenKind::RBracket)) {
      lex_->next();
      return;
    }
    if (t.is(TokenKind::End)) {
      unexpectedEof("']' to close the PROTO interface", openTok.loc);
      return;
    }
    std::optional<AccessType> acc =
        t.is(TokenKind::Identifier) ? accessTypeFromName(t.text) : std::nullopt;
    if (!acc) {
      error(t.is(TokenKind::RBrace) ? "unbalanced" : "unexpected-token", t.loc,
            "expected a field declaration (" +
                std::string(x3d_ ? "initializeOnly, inputOutput, inputOnly, outputOnly"
                                 : "field, exposedField, eventIn, eventOut") +
                ") in the interface of " + proto.name + ", found " + tokenText(t));
      if (t.is(TokenKind::RBrace)) return;
      skipBalanced();
      continue;
    }
    Token accTok = lex_->next();
    Token typeTok, nameTok;
    if (!expectId("a field type", typeTok) || !expectId("a field name", nameTok)) continue;
    std::optional<FieldType> ft = fieldTypeFromName(typeTok.text);
    FieldDecl d;
    d.access = *acc;
    d.type = ft ? *ft : FieldType::Unknown;
    if (!ft) d.typeName = std::string(typeTok.text);
    d.name = std::string(nameTok.text);
    d.loc = accTok.loc;
    if (!ft)
      warning("unknown-field-type", typeTok.loc,
              "unknown field type '" + std::string(typeTok.text) + "': kept as written");
    if (proto.findField(d.name))
      error("duplicate-field", nameTok.loc,
            "field '" + d.name + "' is declared twice in the interface of " + proto.name);
    const bool takesValue = *acc == AccessType::InitializeOnly || *acc == AccessType::InputOutput;
    if (!external && takesValue) {
      d.hasValue = true;
      bool ok = ft ? parseValue(*ft, d.value, nameTok) : parseGenericValue(d.value, nameTok);
      if (!ok) {
        // Skip to the next declaration or the end of the interface.
        while (!stopped()) {
          const Token& n = lex_->peek();
          if (n.is(TokenKind::End) || n.is(TokenKind::RBracket) || n.is(TokenKind::RBrace) ||
              (n.is(TokenKind::Identifier) && accessTypeFromName(n.text)))
            break;
          skipBalanced();
        }
      }
    }
    proto.interface.push_back(std::move(d));
  }
}

void ClassicParser::parseProto(const Token& kw) {
  Token name;
  if (!expectId("a PROTO name", name)) return;
  auto p = std::make_shared<ProtoDecl>();
  p->name = std::string(name.text);
  p->loc = kw.loc;
  parseInterface(*p, false);
  const Token& open = lex_->peek();
  if (!open.is(TokenKind::LBrace)) {
    error("unexpected-token", open.loc,
          "expected '{' to begin the body of PROTO " + p->name + ", found " + tokenText(open));
    return;
  }
  Token openTok = lex_->next();
  // A PROTO body is one more level of nesting: PROTOs declared inside PROTOs recurse here.
  if (depth_ >= options_.limits.maxNestingDepth) {
    error("nesting-too-deep", kw.loc,
          "PROTO declarations and nodes nested more than " +
              std::to_string(options_.limits.maxNestingDepth) + " deep; reading stopped");
    fatal_ = true;
    return;
  }
  Scope& outer = scope();
  Scope inner;
  inner.body = &p->body;
  inner.proto = p.get();
  inner.parent = &outer;
  scopes_.push_back(&inner);
  openProtos_.push_back(p.get());
  ++depth_;
  parseStatements(inner, true);
  --depth_;
  if (lex_->peek().is(TokenKind::RBrace))
    lex_->next();
  else
    unexpectedEof(("'}' to close the body of PROTO " + p->name).c_str(), openTok.loc);
  finishScope(inner);
  openProtos_.pop_back();
  scopes_.pop_back();
  if (p->body.statements.empty() && !stopped())
    warning("empty-proto-body", openTok.loc, "the body of PROTO " + p->name + " has no node");
  // The name is in scope from here on (not inside its own body).
  auto& slot = outer.protos[name.text];
  if (slot)
    warning("duplicate-proto", kw.loc,
            "PROTO " + p->name + " is declared again (first at " + std::to_string(slot->loc.line) +
                ":" + std::to_string(slot->loc.column) + "); later instances use this one");
  slot = p;
  allProtos_.push_back(p);
  outer.body->statements.emplace_back(std::move(p));
}

void ClassicParser::parseExternProto(const Token& kw) {
  Token name;
  if (!expectId("an EXTERNPROTO name", name)) return;
  auto p = std::make_shared<ProtoDecl>();
  p->name = std::string(name.text);
  p->loc = kw.loc;
  p->external = true;
  parseInterface(*p, true);
  FieldValue urls;
  Token urlTok = lex_->peek();
  if (!parseValue(FieldType::MFString, urls, urlTok)) return;
  p->urls = std::move(urls.strings);
  auto& slot = scope().protos[name.text];
  if (slot)
    warning("duplicate-proto", kw.loc,
            "EXTERNPROTO " + p->name + " is declared again; later instances use this one");
  slot = p;
  allProtos_.push_back(p);
  scope().body->statements.emplace_back(std::move(p));
}

void ClassicParser::parseRoute(const Token& kw) {
  Token fromNode, fromField, to, toNode, toField;
  auto period = [&]() {
    if (lex_->peek().is(TokenKind::Period)) {
      lex_->next();
      return true;
    }
    error("bad-route", lex_->peek().loc,
          "expected '.' between node and field name in ROUTE, found " + tokenText(lex_->peek()));
    return false;
  };
  if (!expectId("a node name after ROUTE", fromNode) || !period() ||
      !expectId("a field name", fromField))
    return;
  if (!lex_->peek().isId("TO")) {
    error("bad-route", lex_->peek().loc, "expected TO in ROUTE, found " + tokenText(lex_->peek()));
    return;
  }
  lex_->next();
  if (!expectId("a node name after TO", toNode) || !period() || !expectId("a field name", toField))
    return;
  Route r{std::string(fromNode.text), std::string(fromField.text), std::string(toNode.text),
          std::string(toField.text), kw.loc};
  Scope& s = scope();
  s.routes.push_back({r, fromNode.loc, fromField.loc, toNode.loc, toField.loc});
  s.body->statements.emplace_back(std::move(r));
}

void ClassicParser::parseImport(const Token& kw) {
  if (!x3d_) error("import-in-vrml97", kw.loc, "IMPORT is not allowed in VRML97 (X3D only)");
  Token inl, exported, as;
  if (!expectId("an Inline DEF name after IMPORT", inl)) return;
  if (!lex_->peek().is(TokenKind::Period)) {
    error("bad-import", lex_->peek().loc, "expected '.' after the Inline name in IMPORT");
    return;
  }
  lex_->next();
  if (!expectId("an exported name", exported)) return;
  Import im{std::string(inl.text), std::string(exported.text), {}, kw.loc};
  std::string_view local = exported.text;
  if (lex_->peek().isId("AS")) {
    lex_->next();
    if (!expectId("a name after AS", as)) return;
    im.as = std::string(as.text);
    local = as.text;
  }
  if (!x3d_) return;
  scope().imported.insert(local);
  scope().body->statements.emplace_back(std::move(im));
}

void ClassicParser::parseExport(const Token& kw) {
  bool keep = true;
  if (!x3d_) {
    error("export-in-vrml97", kw.loc, "EXPORT is not allowed in VRML97 (X3D only)");
    keep = false;
  } else if (scope().proto) {
    error("export-in-proto", kw.loc,
          "EXPORT is not allowed in a PROTO body (only in the top-level scene)");
    keep = false;
  }
  Token local, as;
  if (!expectId("a DEF name after EXPORT", local)) return;
  Export ex{std::string(local.text), {}, kw.loc};
  if (lex_->peek().isId("AS")) {
    lex_->next();
    if (!expectId("a name after AS", as)) return;
    ex.as = std::string(as.text);
  }
  if (keep) scope().body->statements.emplace_back(std::move(ex));
}

}  // namespace hanim::parser::detail
