// A JSON document with the byte offset of every value and object key, built from nlohmann_json's
// SAX events. nlohmann_json keeps no positions, so the input is read through an iterator that
// counts the bytes the lexer has taken; at each event the value starts at the first byte after
// the previous event that is not blank, ',' or ':'. Members keep document order and repeated
// keys (the X3D JSON reader reports them). Arrays of plain numbers are stored flat.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "parser/diagnostic.h"

namespace hanim::parser::detail {

struct JsonValue {
  enum class Kind : std::uint8_t { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0;
  std::size_t offset = 0;        // first byte of the value
  std::string key;               // as an object member: its key, decoded
  std::size_t keyOffset = 0;     // as an object member: first byte of the key (its quote)
  std::vector<double> numbers;   // Array: leading elements that are numbers, when all are
  std::vector<JsonValue> items;  // Array elements (after `numbers`) / Object members
  std::string string;            // String: decoded

  bool isArray() const { return kind == Kind::Array; }
  bool isObject() const { return kind == Kind::Object; }
  std::size_t arraySize() const { return numbers.size() + items.size(); }
};

struct JsonDocument {
  JsonValue root;
  std::vector<std::size_t> lineStarts;
  SourceLoc at(std::size_t offset) const;  // line and column (bytes, from 1)
};

// Parses strict JSON (no comments). Syntax errors, nesting deeper than `maxDepth` arrays and
// objects, and more than `maxValues` values and keys give one located error in `diagnostics`
// and false. Memory: about 150 bytes per value and key, 8 per number in an array of numbers.
bool parseJsonDocument(std::string_view text, const std::string& file, int maxDepth,
                       std::size_t maxValues, Diagnostics& diagnostics, JsonDocument& doc);

}  // namespace hanim::parser::detail
