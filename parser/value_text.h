// Field values from X3D XML attribute text ("0 1 0, 1 0 0", "true", "\"a\" \"b\"", SFImage).
// Shared by the XML reader, the node table's defaults and anyone else holding attribute-syntax
// text. Problems are reported with their byte offset in the text, so callers can give a column.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "parser/diagnostic.h"
#include "parser/field_type.h"
#include "parser/scene.h"

namespace hanim::parser {

// One problem found in a value. Codes:
//   bad-number           a token that is not a number (or not an integer for SFInt32/SFImage),
//                        NaN / infinity, or a number too large for a double (1e400)
//   number-underflow     a number too close to zero for a double (1e-400), read as 0 [warning]
//   bad-bool             neither true nor false
//   uppercase-bool       TRUE / FALSE (classic spelling), accepted           [warning]
//   wrong-count          too few / too many numbers for the type
//   unterminated-string  an MFString quote that is never closed
//   bad-string           text outside the quotes of an MFString
//   unquoted-mfstring    an MFString without inner quotes, read as one string  [warning]
//   bad-node             SFNode/MFNode text other than NULL / empty
struct ValueTextIssue {
  Severity severity = Severity::Error;
  const char* code = "";   // one of the codes above (static strings)
  std::size_t offset = 0;  // byte offset in the text where the problem starts
  std::string message;     // without the field name: "'(0.5' is not a number"
};

// Parses `text` as a value of `type` into `out` (out.type = type; the lists are replaced).
// SFString takes the text as is; FieldType::Unknown keeps it in `raw`. Returns false when there
// is an error; issues (errors and warnings) are appended to `issues` when it is non-null. On
// error `out` holds what could be read.
bool parseValueText(std::string_view text, FieldType type, FieldValue& out,
                    std::vector<ValueTextIssue>* issues = nullptr);

// Convenience: the value, ignoring problems (for trusted text such as node-table defaults).
FieldValue valueFromText(std::string_view text, FieldType type);

}  // namespace hanim::parser
