// The glTF writer's driver (gltf/write_gltf.h): the builder's buffer helpers, the steps in
// order, and TinyGLTF's serialisation.
#include "gltf/write_gltf.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "anim/scene_animation.h"
#include "gltf/detail/gltf_builder.h"

namespace hanim::gltf {
namespace detail {

GltfBuilder::GltfBuilder() {
  model.asset.version = "2.0";
  model.asset.generator = "hanim";
  model.buffers.emplace_back();
}

void GltfBuilder::warn(const std::string& code, parser::SourceLoc loc, const std::string& message) {
  diagnostics.warning(code, file, loc, message);
}

int GltfBuilder::addNode(tinygltf::Node node) {
  model.nodes.push_back(std::move(node));
  return static_cast<int>(model.nodes.size() - 1);
}

void GltfBuilder::addChild(int parent, int child) {
  if (parent < 0)
    sceneRoots.push_back(child);
  else
    model.nodes[parent].children.push_back(child);
}

int GltfBuilder::addBufferView(const void* data, std::size_t size, int target) {
  std::vector<unsigned char>& buf = bytes();
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = size;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int GltfBuilder::addFloatAccessor(std::span<const float> values, int type, int target,
                                  bool bounds) {
  const int n = tinygltf::GetNumComponentsInType(type);
  tinygltf::Accessor a;
  a.bufferView = addBufferView(values.data(), values.size_bytes(), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = values.size() / static_cast<std::size_t>(n);
  if (bounds && a.count > 0) {
    a.minValues.assign(n, std::numeric_limits<double>::infinity());
    a.maxValues.assign(n, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % n;
      a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
      a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

int GltfBuilder::addIndexAccessor(std::span<const std::uint32_t> indices, std::size_t vertexCount) {
  tinygltf::Accessor a;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = indices.size();
  if (vertexCount < 65535) {
    std::vector<std::uint16_t> small(indices.begin(), indices.end());
    a.bufferView =
        addBufferView(small.data(), small.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  } else {
    a.bufferView =
        addBufferView(indices.data(), indices.size_bytes(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

int GltfBuilder::addJointsAccessor(std::span<const std::uint16_t> joints) {
  tinygltf::Accessor a;
  a.bufferView = addBufferView(joints.data(), joints.size_bytes(), TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  a.type = TINYGLTF_TYPE_VEC4;
  a.count = joints.size() / 4;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

bool decomposeTrs(const Affine& m, Trs& out) {
  out.t = m.translation();
  Eigen::Matrix3d a = m.linear();
  for (int c = 0; c < 3; ++c) out.s[c] = a.col(c).norm();
  if (a.determinant() < 0) out.s[0] = -out.s[0];
  Eigen::Matrix3d r = a;
  for (int c = 0; c < 3; ++c) r.col(c) /= out.s[c] != 0 ? out.s[c] : 1.0;
  // The nearest rotation (polar decomposition), in case r is not orthonormal.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rot = svd.matrixU() * svd.matrixV().transpose();
  if (rot.determinant() < 0) rot = -rot;
  out.r = Quat(rot).normalized();
  const double scale = std::max(1.0, out.s.cwiseAbs().maxCoeff());
  return (r - rot).cwiseAbs().maxCoeff() < 1e-9 &&
         (a - rot * out.s.asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff() < 1e-9 * scale;
}

std::vector<double> toVector(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> toVector(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }

std::string uniqueNodeName(GltfBuilder& b, std::string name) {
  if (b.nodeNames.insert(name).second) return name;
  for (int k = 2;; ++k)
    if (std::string candidate = name + "_" + std::to_string(k);
        b.nodeNames.insert(candidate).second)
      return candidate;
}

}  // namespace detail

std::optional<GltfFormat> gltfFormatFromExtension(const std::string& path, bool vrm0) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".glb") return GltfFormat{GltfContainer::Glb, VrmVersion::None};
  if (ext == ".gltf") return GltfFormat{GltfContainer::Gltf, VrmVersion::None};
  if (ext == ".vrm")
    return GltfFormat{GltfContainer::Glb, vrm0 ? VrmVersion::Vrm0 : VrmVersion::Vrm1};
  return std::nullopt;
}

namespace {

void countReport(detail::GltfBuilder& b) {
  GltfWriteReport& r = b.report;
  r.meshes = static_cast<int>(b.model.meshes.size());
  r.skins = static_cast<int>(b.model.skins.size());
  r.materials = static_cast<int>(b.model.materials.size());
  r.textures = static_cast<int>(b.model.textures.size());
  r.animations = static_cast<int>(b.model.animations.size());
  r.channels = 0;
  for (const tinygltf::Animation& a : b.model.animations)
    r.channels += static_cast<int>(a.channels.size());
  r.primitives = r.vertices = r.triangles = 0;
  for (const tinygltf::Mesh& m : b.model.meshes)
    for (const tinygltf::Primitive& p : m.primitives) {
      ++r.primitives;
      r.vertices += static_cast<int>(b.model.accessors[p.attributes.at("POSITION")].count);
      r.triangles += static_cast<int>(b.model.accessors[p.indices].count / 3);
    }
}

bool serialise(detail::GltfBuilder& b, std::string& out) {
  if (b.model.buffers[0].data.empty()) b.model.buffers.clear();
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  const bool binary = b.options.container == GltfContainer::Glb;
  if (!writer.WriteGltfSceneToStream(&b.model, stream, b.options.prettyPrint, binary)) return false;
  out = std::move(stream).str();
  return true;
}

}  // namespace

Result<GltfOutput> writeGltf(const parser::Scene& scene, const Humanoid& h,
                             const std::vector<anim::Clip>& clips,
                             const GltfWriteOptions& options) {
  detail::GltfBuilder b;
  b.scene = &scene;
  b.humanoid = &h;
  b.options = options;
  b.file = scene.sourcePath;
  detail::writeSkeleton(b);
  detail::writeSkin(b);
  detail::writeRigidMeshes(b);
  detail::warnSkippedGeometry(b);
  if (options.animations) detail::writeAnimations(b, clips);
  if (options.vrm != VrmVersion::None) detail::writeVrm(b);
  tinygltf::Scene s;
  s.name = h.name.empty() ? "humanoid" : h.name;
  s.nodes = b.sceneRoots;
  b.model.scenes.push_back(s);
  b.model.defaultScene = 0;
  countReport(b);
  Result<GltfOutput> result;
  if (!serialise(b, result.value.bytes))
    b.diagnostics.error("gltf-serialise", b.file, h.origin.loc,
                        "TinyGLTF could not write the model");
  result.value.report = std::move(b.report);
  result.diagnostics = std::move(b.diagnostics);
  return result;
}

Result<GltfOutput> writeGltf(const parser::Scene& scene, const GltfWriteOptions& options) {
  Result<Humanoid> h = buildHumanoid(scene);
  Result<GltfOutput> out;
  out.diagnostics = h.diagnostics;
  if (!h.ok()) return out;
  Result<std::vector<anim::Clip>> clips = anim::extractClips(scene, h.value);
  out.diagnostics.append(clips.diagnostics);
  Result<GltfOutput> written = writeGltf(scene, h.value, clips.value, options);
  out.value = std::move(written.value);
  out.diagnostics.append(written.diagnostics);
  return out;
}

}  // namespace hanim::gltf
