// Reading typed values from generic nodes: the field given on the node, else the PROTO (or
// resolved EXTERNPROTO) interface default, else the caller's X3D default.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hanim/transform.h"
#include "parser/scene.h"

namespace hanim::detail {

// The value the node has for `name`, or nullptr when neither node nor PROTO gives one.
const parser::FieldValue* findValue(const parser::Node& n, std::string_view name);

double readNumber(const parser::Node& n, std::string_view name, double fallback);
Vec3 readVec3(const parser::Node& n, std::string_view name, const Vec3& fallback);
Quat readRotation(const parser::Node& n, std::string_view name);  // default identity
std::string readString(const parser::Node& n, std::string_view name);
std::vector<std::string> readStrings(const parser::Node& n, std::string_view name);
std::vector<double> readNumbers(const parser::Node& n, std::string_view name);
std::vector<std::int32_t> readInts(const parser::Node& n, std::string_view name);
std::vector<Vec3> readVec3s(const parser::Node& n, std::string_view name);
std::vector<Quat> readRotations(const parser::Node& n, std::string_view name);
// SFNode or MFNode contents (NULL entries dropped).
std::vector<parser::NodePtr> readNodes(const parser::Node& n, std::string_view name);
parser::NodePtr readNode(const parser::Node& n, std::string_view name);
bool hasValue(const parser::Node& n, std::string_view name);

TransformFields readTransformFields(const parser::Node& n);

// Fields given on the node or by its PROTO interface whose names are not in `known`.
std::vector<parser::Field> extraFields(const parser::Node& n,
                                       std::span<const std::string_view> known);

}  // namespace hanim::detail
