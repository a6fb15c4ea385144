// The VRM extensions of the glTF writer (gltf/write_gltf.h): VRMC_vrm (VRM 1.0) or VRM (0.x),
// humanoid bones from the joints' 2019 names, meta from the scene's META statements.
#include <algorithm>
#include <filesystem>

#include "gltf/bone_names.h"
#include "gltf/detail/gltf_builder.h"

namespace hanim::gltf::detail {
namespace {

using tinygltf::Value;

std::string metaValue(const parser::Scene& scene, std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (const parser::Meta& m : scene.metas)
      if (m.name == name && !m.content.empty()) return m.content;
  return {};
}

struct VrmMeta {
  std::string name, version, author, reference;
};

VrmMeta vrmMeta(const GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  VrmMeta m;
  m.name = metaValue(*b.scene, {"title"});
  if (m.name.empty())
    m.name = !h.name.empty() ? h.name : std::filesystem::path(b.file).stem().string();
  if (m.name.empty()) m.name = "humanoid";
  m.version = metaValue(*b.scene, {"version"});
  if (m.version.empty()) m.version = h.version;
  m.author = metaValue(*b.scene, {"creator", "author"});
  if (m.author.empty()) m.author = "unknown";
  m.reference = metaValue(*b.scene, {"reference", "identifier"});
  return m;
}

// (VRM bone, node) for every joint with a VRM bone, first joint per bone.
std::vector<std::pair<std::string, int>> humanBones(GltfBuilder& b, bool vrm0) {
  const Humanoid& h = *b.humanoid;
  std::vector<std::pair<std::string, int>> out;
  for (int j = 0; j < h.jointCount(); ++j) {
    const std::string& standard = h.joints[j].standardName;
    if (standard.empty()) continue;
    const std::string bone(vrm0 ? vrm0BoneForHanimJoint(standard) : vrmBoneForHanimJoint(standard));
    if (bone.empty() ||
        std::any_of(out.begin(), out.end(), [&](const auto& e) { return e.first == bone; }))
      continue;
    out.emplace_back(bone, b.jointNodes[j]);
  }
  return out;
}

void checkRequired(GltfBuilder& b, const std::vector<std::pair<std::string, int>>& bones) {
  // The required bones have the same names in VRM 0.x and 1.0.
  for (std::string_view required : requiredVrmBones())
    if (std::none_of(bones.begin(), bones.end(),
                     [&](const auto& e) { return e.first == required; }))
      b.report.missingVrmBones.emplace_back(required);
  for (const auto& e : bones) b.report.vrmBones.push_back(e.first);
  if (b.report.missingVrmBones.empty()) return;
  std::string list;
  for (const std::string& s : b.report.missingVrmBones) list += (list.empty() ? "" : ", ") + s;
  b.warn("vrm-bones-missing", b.humanoid->origin.loc,
         "VRM requires the humanoid bones " + list +
             ", which no joint of this humanoid stands for: VRM applications refuse the file");
}

Value object(std::initializer_list<std::pair<const char*, Value>> members) {
  Value::Object o;
  for (const auto& [k, v] : members) o[k] = v;
  return Value(std::move(o));
}

Value vrm1(GltfBuilder& b, const std::vector<std::pair<std::string, int>>& bones) {
  const VrmMeta m = vrmMeta(b);
  Value::Object humanBonesObject;
  for (const auto& [bone, node] : bones) humanBonesObject[bone] = object({{"node", Value(node)}});
  Value::Object meta = object({{"name", Value(m.name)},
                               {"version", Value(m.version.empty() ? std::string("1") : m.version)},
                               {"authors", Value(Value::Array{Value(m.author)})},
                               {"licenseUrl", Value(std::string("https://vrm.dev/licenses/1.0/"))},
                               {"avatarPermission", Value(std::string("onlyAuthor"))},
                               {"allowExcessivelyViolentUsage", Value(false)},
                               {"allowExcessivelySexualUsage", Value(false)},
                               {"commercialUsage", Value(std::string("personalNonProfit"))},
                               {"allowPoliticalOrReligiousUsage", Value(false)},
                               {"allowAntisocialOrHateUsage", Value(false)},
                               {"creditNotation", Value(std::string("required"))},
                               {"allowRedistribution", Value(false)},
                               {"modification", Value(std::string("prohibited"))}})
                           .Get<Value::Object>();
  if (!m.reference.empty()) meta["references"] = Value(Value::Array{Value(m.reference)});
  return object({{"specVersion", Value(std::string("1.0"))},
                 {"meta", Value(std::move(meta))},
                 {"humanoid", object({{"humanBones", Value(std::move(humanBonesObject))}})}});
}

Value vec3(double x, double y, double z) {
  return object({{"x", Value(x)}, {"y", Value(y)}, {"z", Value(z)}});
}

Value curve(double range) {
  return object({{"curve", Value(Value::Array{Value(0.0), Value(0.0), Value(0.0), Value(1.0),
                                              Value(1.0), Value(1.0), Value(1.0), Value(0.0)})},
                 {"xRange", Value(90.0)},
                 {"yRange", Value(range)}});
}

// What three-vrm reads from a VRM 0.x file besides the bones: meta, firstPerson, empty blend
// shapes and spring bones, and one "use the glTF shader" entry per material.
Value vrm0(GltfBuilder& b, const std::vector<std::pair<std::string, int>>& bones) {
  const VrmMeta m = vrmMeta(b);
  Value::Array humanBonesArray;
  int head = -1;
  for (const auto& [bone, node] : bones) {
    humanBonesArray.push_back(
        object({{"bone", Value(bone)}, {"node", Value(node)}, {"useDefaultValues", Value(true)}}));
    if (bone == "head") head = node;
  }
  Value::Array materials;
  for (const tinygltf::Material& mat : b.model.materials)
    materials.push_back(
        object({{"name", Value(mat.name.empty() ? std::string("material") : mat.name)},
                {"shader", Value(std::string("VRM_USE_GLTFSHADER"))},
                {"renderQueue", Value(mat.alphaMode == "BLEND" ? 3000 : 2000)},
                {"floatProperties", Value(Value::Object())},
                {"vectorProperties", Value(Value::Object())},
                {"textureProperties", Value(Value::Object())},
                {"keywordMap", Value(Value::Object())},
                {"tagMap", Value(Value::Object())}}));
  return object(
      {{"exporterVersion", Value(std::string("hanim-0.1"))},
       {"specVersion", Value(std::string("0.0"))},
       {"meta", object({{"title", Value(m.name)},
                        {"version", Value(m.version)},
                        {"author", Value(m.author)},
                        {"reference", Value(m.reference)},
                        {"allowedUserName", Value(std::string("OnlyAuthor"))},
                        {"violentUssageName", Value(std::string("Disallow"))},
                        {"sexualUssageName", Value(std::string("Disallow"))},
                        {"commercialUssageName", Value(std::string("Disallow"))},
                        {"licenseName", Value(std::string("Redistribution_Prohibited"))}})},
       {"humanoid", object({{"humanBones", Value(std::move(humanBonesArray))},
                            {"armStretch", Value(0.05)},
                            {"legStretch", Value(0.05)},
                            {"upperArmTwist", Value(0.5)},
                            {"lowerArmTwist", Value(0.5)},
                            {"upperLegTwist", Value(0.5)},
                            {"lowerLegTwist", Value(0.5)},
                            {"feetSpacing", Value(0.0)},
                            {"hasTranslationDoF", Value(false)}})},
       {"firstPerson", object({{"firstPersonBone", Value(head)},
                               {"firstPersonBoneOffset", vec3(0, 0.06, 0)},
                               {"meshAnnotations", Value(Value::Array())},
                               {"lookAtTypeName", Value(std::string("Bone"))},
                               {"lookAtHorizontalInner", curve(10)},
                               {"lookAtHorizontalOuter", curve(10)},
                               {"lookAtVerticalDown", curve(10)},
                               {"lookAtVerticalUp", curve(10)}})},
       {"blendShapeMaster", object({{"blendShapeGroups", Value(Value::Array())}})},
       {"secondaryAnimation",
        object({{"boneGroups", Value(Value::Array())}, {"colliderGroups", Value(Value::Array())}})},
       {"materialProperties", Value(std::move(materials))}});
}

}  // namespace

void writeVrm(GltfBuilder& b) {
  const bool v0 = b.options.vrm == VrmVersion::Vrm0;
  const auto bones = humanBones(b, v0);
  checkRequired(b, bones);
  const std::string name = v0 ? "VRM" : "VRMC_vrm";
  b.model.extensions[name] = v0 ? vrm0(b, bones) : vrm1(b, bones);
  b.model.extensionsUsed.push_back(name);
}

}  // namespace hanim::gltf::detail
