// The X3D JSON encoding (ISO/IEC 19776-5) as the element tree of its XML equivalent, so that
// one reader (parser/detail/xml_reader.h) gives both encodings the same scene, checks and
// messages. The mapping is the one the JSON encoding is defined by: an object member
// {"Type": {...}} is an element, "@name" an attribute, "-name" the child elements in field
// `name` (their containerField), "#sourceCode" CDATA; "ProtoDeclare", "ProtoInterface",
// "ProtoBody", "field", "fieldValue", "IS" / "connect", "ROUTE", "IMPORT", "EXPORT" the
// elements of those names. JSON values become attribute text in the XML encoding's syntax.
// What only the JSON form can get wrong (a value of the wrong JSON type for its field, a
// repeated key, a member where none belongs) is reported here, at its line:column.
#pragma once

#include <string>

#include "parser/detail/json_tree.h"
#include "parser/detail/xml_tree.h"

namespace hanim::parser::detail {

// Builds `tree` (root <X3D>) and the locations of its elements and attributes. False when the
// document is not X3D JSON at all (no top-level "X3D" object), with an error.
bool jsonToXmlTree(const JsonDocument& doc, const std::string& file, Diagnostics& diagnostics,
                   XmlTree& tree, XmlTreeLocations& locations);

}  // namespace hanim::parser::detail
