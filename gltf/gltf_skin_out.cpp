// The skin of the glTF writer (gltf/write_gltf.h): the skin Shapes on the skinCoord as one
// skinned mesh at the scene root, joints in `joints` field order plus the remainder joint,
// inverse bind matrices T(−c_j)·B_j, and H-Anim's additive weights as glTF's normalised ones.
#include <algorithm>
#include <cmath>

#include "gltf/detail/gltf_builder.h"
#include "gltf/detail/gltf_geometry.h"
#include "hanim/detail/node_fields.h"

namespace hanim::gltf::detail {
namespace {

using hanim::detail::readNode;

// Influences per skinCoord point, `sets` groups of 4 (joint slot, weight), in glTF form.
struct SkinWeights {
  int sets = 1;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
};

using Influences = std::vector<std::pair<int, double>>;  // (skin slot, weight)

// Weights below this share of the vertex go unwritten (the float weights cannot hold them).
constexpr double kSmallestRemainder = 1e-7;

Influences influencesOf(const SkinBinding& s, int v, const std::vector<int>& slotOf,
                        int remainderSlot, GltfWriteReport& report) {
  Influences out;
  double sum = 0;
  for (std::int32_t k = s.start[v]; k < s.start[v + 1]; ++k) {
    const double w = s.weight[k];
    if (w < 0) {
      ++report.weightsNegative;
      continue;
    }
    const int slot = slotOf[s.joint[k]];
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == slot; });
    if (it != out.end())
      it->second += w;
    else
      out.emplace_back(slot, w);
    sum += w;
  }
  if (sum > 1 + 1e-9) {
    ++report.weightsRenormalised;
    for (auto& e : out) e.second /= sum;
  } else if (1 - sum >= kSmallestRemainder) {
    out.emplace_back(remainderSlot, 1 - sum);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

// Float weights that sum to 1 as closely as float allows (the validator checks the sum).
void normalisedFloats(const Influences& in, int sets, std::uint16_t* joints, float* weights) {
  double sum = 0;
  for (const auto& e : in) sum += e.second;
  const int slots = sets * 4;
  for (int k = 0; k < slots; ++k) {
    const bool used = k < static_cast<int>(in.size()) && sum > 0;
    joints[k] = used ? static_cast<std::uint16_t>(in[k].first) : 0;
    weights[k] = used ? static_cast<float>(in[k].second / sum) : 0.0f;
  }
  for (int round = 0; round < 3; ++round) {
    double total = 0;
    for (int k = 0; k < slots; ++k) total += weights[k];
    weights[0] = static_cast<float>(weights[0] + (1.0 - total));
  }
}

SkinWeights skinWeights(GltfBuilder& b, const SkinBinding& s, int& remainderSlot) {
  const Humanoid& h = *b.humanoid;
  std::vector<int> slotOf(h.jointCount(), 0);
  for (std::size_t i = 0; i < h.jointList.size(); ++i) slotOf[h.jointList[i]] = static_cast<int>(i);
  remainderSlot = static_cast<int>(h.jointList.size());
  std::vector<Influences> all(s.vertexCount);
  std::size_t most = 1;
  bool remainder = false;
  for (int v = 0; v < s.vertexCount; ++v) {
    all[v] = influencesOf(s, v, slotOf, remainderSlot, b.report);
    most = std::max(most, all[v].size());
    for (const auto& e : all[v]) remainder |= e.first == remainderSlot;
  }
  if (!remainder) remainderSlot = -1;
  SkinWeights out;
  out.sets = static_cast<int>((most + 3) / 4);
  out.joints.resize(static_cast<std::size_t>(s.vertexCount) * out.sets * 4);
  out.weights.resize(out.joints.size());
  for (int v = 0; v < s.vertexCount; ++v)
    normalisedFloats(all[v], out.sets, &out.joints[v * out.sets * 4],
                     &out.weights[v * out.sets * 4]);
  return out;
}

// JOINTS_n / WEIGHTS_n of one primitive, from its vertices' skinCoord indices.
void addWeights(GltfBuilder& b, tinygltf::Primitive& p, const MeshPart& part,
                const SkinWeights& w) {
  const int stride = w.sets * 4;
  for (int set = 0; set < w.sets; ++set) {
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    joints.reserve(part.vertexCount() * 4);
    weights.reserve(part.vertexCount() * 4);
    for (std::int32_t c : part.coordIndex)
      for (int k = 0; k < 4; ++k) {
        joints.push_back(w.joints[c * stride + set * 4 + k]);
        weights.push_back(w.weights[c * stride + set * 4 + k]);
      }
    p.attributes["JOINTS_" + std::to_string(set)] = b.addJointsAccessor(joints);
    p.attributes["WEIGHTS_" + std::to_string(set)] =
        b.addFloatAccessor(weights, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
}

void warnWeights(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  if (b.report.weightsNegative > 0)
    b.warn("gltf-weight-negative", h.origin.loc,
           std::to_string(b.report.weightsNegative) +
               " negative skin weights dropped: glTF weights are never negative, so those "
               "vertices move differently from H-Anim's additive skin");
  if (b.report.weightsRenormalised > 0)
    b.warn("gltf-weight-renormalised", h.origin.loc,
           std::to_string(b.report.weightsRenormalised) +
               " skin vertices have weights summing above 1, which glTF's normalised weights "
               "cannot hold: written divided by their sum");
}

int inverseBindMatrices(GltfBuilder& b, const SkinBinding& s, bool remainder) {
  const Humanoid& h = *b.humanoid;
  std::vector<float> m;
  auto add = [&](const Affine& a) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m.push_back(static_cast<float>(a.matrix()(r, c)));
  };
  for (int j : h.jointList) add(Eigen::Translation3d(-h.centers[j]) * s.bindings[j]);
  if (remainder) add(Affine::Identity());
  return b.addFloatAccessor(m, TINYGLTF_TYPE_MAT4, 0, false);
}

// The skin Shapes: those on the skinCoord are skinned; others are static in humanoid space.
std::vector<ShapeRef> skinShapes(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  std::vector<ShapeRef> shapes, skinned;
  collectShapes(h.skin, Affine::Identity(), shapes);
  for (const ShapeRef& s : shapes) {
    parser::NodePtr g = readNode(*s.shape, "geometry");
    parser::NodePtr coord = g ? readNode(*g, "coord") : nullptr;
    if (coord && coord == h.skinCoord)
      skinned.push_back(s);
    else
      b.humanoidShapes.push_back(s);
  }
  return skinned;
}

// A humanoid without a skinned mesh still gets a skin listing its joints: glTF tools (Blender,
// three.js, hanim's reader) take a skin as what makes nodes a skeleton.
void writeSkeletonSkin(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  if (h.jointList.empty()) return;
  Result<SkinBinding> bound = bindSkin(h, 0, b.file);  // bindings only, no vertices
  if (static_cast<int>(bound.value.bindings.size()) != h.jointCount())
    bound.value.bindings.assign(h.jointCount(), Affine::Identity());
  tinygltf::Skin skin;
  skin.name = b.model.nodes[b.humanoidNode].name + "_skeleton";
  for (int j : h.jointList) skin.joints.push_back(b.jointNodes[j]);
  skin.inverseBindMatrices = inverseBindMatrices(b, bound.value, false);
  skin.skeleton = b.humanoidNode;
  b.model.skins.push_back(std::move(skin));
}

}  // namespace

void writeSkin(GltfBuilder& b) {
  const Humanoid& h = *b.humanoid;
  std::vector<ShapeRef> shapes = skinShapes(b);
  const std::vector<Vec3> points = skinCoordPoints(h);
  if (shapes.empty() || points.empty()) return writeSkeletonSkin(b);
  Result<SkinBinding> bound = bindSkin(h, static_cast<int>(points.size()), b.file);
  b.diagnostics.append(bound.diagnostics);
  if (!bound.ok()) return;
  const SkinBinding& s = bound.value;
  if (!s.displacements.empty())
    b.warn("gltf-displacer-skipped", h.origin.loc,
           "HAnimDisplacers of the skin are not written to glTF (morph targets would blend "
           "them before skinning, which H-Anim does not)");
  int remainderSlot = -1;
  const SkinWeights weights = skinWeights(b, s, remainderSlot);
  warnWeights(b);

  tinygltf::Mesh mesh;
  mesh.name = b.model.nodes[b.humanoidNode].name + "_skin";
  for (const ShapeRef& shape : shapes) {
    MeshPart part;
    if (!shapePart(b, *shape.shape, part, &points)) continue;
    tinygltf::Primitive& p = addPrimitive(b, mesh, part, materialFor(b, *shape.shape));
    addWeights(b, p, part, weights);
  }
  if (mesh.primitives.empty()) return writeSkeletonSkin(b);
  if (remainderSlot >= 0) {
    tinygltf::Node rest;
    rest.name = uniqueNodeName(b, b.model.nodes[b.humanoidNode].name + "_skin_rest");
    b.remainderNode = b.addNode(std::move(rest));
    b.addChild(b.humanoidNode, b.remainderNode);
    b.report.remainderJoint = true;
  }
  tinygltf::Skin skin;
  skin.name = mesh.name;
  for (int j : h.jointList) skin.joints.push_back(b.jointNodes[j]);
  if (remainderSlot >= 0) skin.joints.push_back(b.remainderNode);
  skin.inverseBindMatrices = inverseBindMatrices(b, s, remainderSlot >= 0);
  skin.skeleton = b.humanoidNode;
  b.model.skins.push_back(std::move(skin));
  b.model.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = uniqueNodeName(b, b.model.meshes.back().name);
  node.mesh = static_cast<int>(b.model.meshes.size() - 1);
  node.skin = static_cast<int>(b.model.skins.size() - 1);
  b.skinMeshNode = b.addNode(std::move(node));
  b.addChild(-1, b.skinMeshNode);
}

}  // namespace hanim::gltf::detail
