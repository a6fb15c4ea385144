// One field inside a node body: typed from the node table, the PROTO interface or a Script's
// own declarations; `IS` connections; user-field declarations.
#include "parser/detail/classic_parser.h"

namespace hanim::parser::detail {
namespace {

bool isEvent(AccessType a) { return a == AccessType::InputOnly || a == AccessType::OutputOnly; }

std::string accessWord(AccessType a, bool x3d) {
  return std::string(x3d ? accessTypeName(a) : vrml97AccessTypeName(a));
}

}  // namespace

bool ClassicParser::parseFieldInBody(Node& node, const NodeTyping& ty, const Token& nameTok) {
  mfWithoutBrackets_ = false;
  lastFieldName_ = nameTok.text;
  lastFieldLoc_ = nameTok.loc;
  const std::string_view name = nameTok.text;
  const bool isIs = lex_->peek().isId("IS");

  // A value given to an event: consume it with its type so reading goes on, then drop it.
  auto eventValue = [&](FieldType type, AccessType acc) {
    error("event-assignment", nameTok.loc,
          "cannot assign a value to " + accessWord(acc, x3d_) + " '" + std::string(name) +
              "' (only fields and " + (x3d_ ? "inputOutput" : "exposedField") +
              "s take values in a node body)");
    FieldValue tmp;
    return parseValue(type, tmp, nameTok);
  };
  auto skipUnknown = [&]() {
    if (isIs) {
      lex_->next();
      Token pt;
      return expectId("an interface field name after IS", pt);
    }
    FieldValue tmp;
    return parseGenericValue(tmp, nameTok);
  };

  if (ty.proto) {
    const FieldDecl* fd = ty.proto->findField(name);
    if (!fd) {
      std::string msg = std::string(ty.proto->external ? "EXTERNPROTO " : "PROTO ") +
                        ty.proto->name + " has no field '" + std::string(name) + "'";
      if (isIs) {
        error("unknown-field", nameTok.loc, msg);
        return skipUnknown();
      }
      // Browsers warn and go on (x_ite-tests/unknowns.x3dv); keep the value as written so
      // that writing the scene (in any encoding) loses nothing.
      warning("unknown-field", nameTok.loc, msg + ": kept as written");
      Field f{std::string(name), {}, nameTok.loc};
      const bool ok = parseGenericValue(f.value, nameTok);
      node.fields.push_back(std::move(f));
      return ok;
    }
    if (isIs) {
      parseIs(node, nameTok, name, fd->type, fd->access, true);
      return true;
    }
    if (isEvent(fd->access)) return eventValue(fd->type, fd->access);
    Field f{std::string(name), {}, nameTok.loc};
    const bool ok = parseValue(fd->type, f.value, nameTok);
    if (ok) node.fields.push_back(std::move(f));
    return ok;
  }

  if (ty.info) {
    std::string_view lookup = name;
    std::string_view renamed = currentFieldName(ty.info->name, name, version());
    if (!renamed.empty()) lookup = renamed;
    const FieldInfo* fi = ty.info->findField(lookup);
    if (!fi) {
      for (const FieldDecl& d : node.userFields) {
        if (d.name == name && isIs) {
          parseIs(node, nameTok, name, d.type, d.access, true);
          return true;
        }
      }
      if (isVendorField(ty.info->name, name) && !isIs) {
        warning("vendor-field", nameTok.loc,
                node.type + " has no field '" + std::string(name) +
                    "' (a browser extension; kept as written)");
        Field f{std::string(name), {}, nameTok.loc};
        const bool ok = parseGenericValue(f.value, nameTok);
        node.fields.push_back(std::move(f));
        return ok;
      }
      if (ty.hanimAlias) {
        // H-Anim 1.x fields on a PROTO-less Joint/Humanoid: keep them as written.
        warning("unknown-field", nameTok.loc,
                node.type + " (read as " + std::string(ty.info->name) + ") has no field '" +
                    std::string(name) + "': kept as written");
        if (isIs) {
          lex_->next();
          Token pt;
          if (!expectId("an interface field name after IS", pt)) return false;
          if (scope().proto)
            node.is.push_back({std::string(name), std::string(pt.text), nameTok.loc});
          return true;
        }
        Field f{std::string(name), {}, nameTok.loc};
        const bool ok = parseGenericValue(f.value, nameTok);
        node.fields.push_back(std::move(f));
        return ok;
      }
      std::string msg = node.type + " has no field '" + std::string(name) + "'";
      std::string_view hint = x3dNameOfVrml97Field(ty.info->name, name);
      if (x3d_ && !hint.empty())
        msg += "; did you mean '" + std::string(hint) + "' ('" + std::string(name) +
               "' is the VRML97 name)?";
      error("unknown-field", nameTok.loc, msg);
      return skipUnknown();
    }
    const FieldType ftype = legacyFieldType(ty.info->name, fi->name, version()).value_or(fi->type);
    AccessType acc = fi->access;
    if (fi->name != lookup)
      acc = lookup.starts_with("set_") ? AccessType::InputOnly : AccessType::OutputOnly;
    if (isIs) {
      parseIs(node, nameTok, fi->name != lookup ? lookup : fi->name, ftype, acc, true);
      return true;
    }
    if (isEvent(acc)) return eventValue(ftype, acc);
    Field f{std::string(fi->name), {}, nameTok.loc};
    const bool ok = parseValue(ftype, f.value, nameTok);
    if (ok) node.fields.push_back(std::move(f));
    return ok;
  }

  // Unknown node type: nothing to check, keep the value as written.
  if (isIs) {
    parseIs(node, nameTok, name, FieldType::Unknown, AccessType::InputOutput, false);
    return true;
  }
  Field f{std::string(name), {}, nameTok.loc};
  const bool ok = parseGenericValue(f.value, nameTok);
  node.fields.push_back(std::move(f));
  return ok;
}

bool ClassicParser::parseUserField(Node& node, const Token& accessTok, bool allowed) {
  mfWithoutBrackets_ = false;
  const AccessType acc = *accessTypeFromName(accessTok.text);
  Token typeTok, nameTok;
  if (!expectId("a field type", typeTok)) return false;
  if (!expectId("a field name", nameTok)) return false;
  lastFieldName_ = nameTok.text;
  lastFieldLoc_ = nameTok.loc;
  std::optional<FieldType> ft = fieldTypeFromName(typeTok.text);
  // As the XML reader: a warning, and the declaration is kept with its type name and its value
  // as written (X_ITE's SFQuaternion).
  if (!ft)
    warning("unknown-field-type", typeTok.loc,
            "unknown field type '" + std::string(typeTok.text) + "': kept as written");
  if (!allowed)
    error("user-field-not-allowed", accessTok.loc,
          node.type + " cannot declare fields (only Script and shader nodes can)");
  FieldDecl d;
  d.access = acc;
  d.type = ft ? *ft : FieldType::Unknown;
  if (!ft) d.typeName = std::string(typeTok.text);
  d.name = std::string(nameTok.text);
  d.loc = accessTok.loc;
  bool ok = true;
  if (lex_->peek().isId("IS")) {
    parseIs(node, nameTok, nameTok.text, d.type, acc, ft.has_value());
  } else if (!isEvent(acc)) {
    d.hasValue = true;
    ok = ft ? parseValue(*ft, d.value, nameTok) : parseGenericValue(d.value, nameTok);
  }
  if (allowed) node.userFields.push_back(std::move(d));
  return ok;
}

void ClassicParser::parseIs(Node& node, const Token& fieldTok, std::string_view storedName,
                            FieldType type, AccessType access, bool checked) {
  Token isTok = lex_->next();
  Token pt;
  if (!expectId("an interface field name after IS", pt)) return;
  if (!scope().proto) {
    error("is-outside-proto", isTok.loc, "IS is only allowed inside a PROTO body");
    return;
  }
  node.is.push_back({std::string(storedName), std::string(pt.text), fieldTok.loc});
  if (checked) {
    checkIs(fieldTok, type, access, pt);
  } else if (!scope().proto->findField(pt.text)) {
    error(
        "is-unknown-field", pt.loc,
        "PROTO " + scope().proto->name + " has no interface field '" + std::string(pt.text) + "'");
  }
}

}  // namespace hanim::parser::detail
