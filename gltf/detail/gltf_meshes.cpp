// glTF primitives and materials as X3D geometry and appearance.
#include <tiny_gltf.h>

#include "anim/clip_write.h"
#include "gltf/data_url.h"
#include "gltf/detail/gltf_scene.h"
#include "parser/scene_build.h"

namespace hanim::gltf::detail {

using parser::FieldType;
using parser::NodePtr;

namespace {

bool readVec3s(const GltfSource& src, int accessor, std::vector<Eigen::Vector3d>& out) {
  std::vector<double> v;
  if (!readAccessor(src, accessor, 3, v)) return false;
  out.resize(v.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return true;
}

// Triangles from the index list of a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN primitive.
std::vector<std::uint32_t> triangles(const std::vector<std::uint32_t>& idx, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return {idx.begin(), idx.end() - idx.size() % 3};
  std::vector<std::uint32_t> out;
  for (std::size_t i = 2; i < idx.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
      out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
    else if (i % 2 == 0)
      out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
    else
      out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
  }
  return out;
}

bool readInfluences(const GltfSource& src, const tinygltf::Primitive& prim, const std::string& ptr,
                    MeshData& out) {
  for (int set = 0;; ++set) {
    auto j = prim.attributes.find("JOINTS_" + std::to_string(set));
    auto w = prim.attributes.find("WEIGHTS_" + std::to_string(set));
    if (j == prim.attributes.end() || w == prim.attributes.end()) return true;
    std::vector<std::uint32_t> joints;
    std::vector<double> weights;
    if (!readAccessorInts(src, j->second, 4, joints) || !readAccessor(src, w->second, 4, weights))
      return false;
    if (joints.size() != 4 * out.positions.size() || weights.size() != joints.size()) {
      src.error("gltf-attribute-count", ptr + "/attributes/JOINTS_" + std::to_string(set),
                "JOINTS/WEIGHTS counts differ from the POSITION count");
      return false;
    }
    out.joints.push_back(std::move(joints));
    out.weights.push_back(std::move(weights));
  }
}

}  // namespace

bool readPrimitive(const GltfSource& src, int m, int p, MeshData& out) {
  const tinygltf::Primitive& prim = src.model->meshes[m].primitives[p];
  const std::string ptr = pointer("meshes", m) + "/primitives/" + std::to_string(p);
  out = MeshData{};
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      prim.mode != TINYGLTF_MODE_TRIANGLE_FAN && prim.mode != -1) {
    src.warning("gltf-primitive-mode", ptr + "/mode",
                "points and lines (mode " + std::to_string(prim.mode) + ") are not read");
    return false;
  }
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) {
    src.warning("gltf-no-position", ptr + "/attributes", "a primitive without POSITION; skipped");
    return false;
  }
  if (!readVec3s(src, pos->second, out.positions)) return false;
  const std::size_t n = out.positions.size();
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    if (!readVec3s(src, it->second, out.normals)) return false;
    if (out.normals.size() != n) {
      src.error(
          "gltf-attribute-count", ptr + "/attributes/NORMAL",
          std::to_string(out.normals.size()) + " normals for " + std::to_string(n) + " positions");
      return false;
    }
  }
  if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    std::vector<double> uv;
    if (!readAccessor(src, it->second, 2, uv)) return false;
    if (uv.size() != 2 * n) {
      src.error("gltf-attribute-count", ptr + "/attributes/TEXCOORD_0",
                "texture coordinate count differs from the POSITION count");
      return false;
    }
    out.texCoords.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.texCoords[i] = {uv[2 * i], 1.0 - uv[2 * i + 1]};
  }
  if (!readInfluences(src, prim, ptr, out)) return false;
  std::vector<std::uint32_t> idx;
  if (prim.indices >= 0) {
    if (!readAccessorInts(src, prim.indices, 1, idx)) return false;
    for (std::uint32_t i : idx)
      if (i >= n) {
        src.error(
            "gltf-index-range", ptr + "/indices",
            "index " + std::to_string(i) + " is beyond the " + std::to_string(n) + " vertices");
        return false;
      }
  } else {
    idx.resize(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
  }
  out.triangles = triangles(idx, prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode);
  out.material = prim.material;
  if (prim.material >= static_cast<int>(src.model->materials.size())) out.material = -1;
  if (out.material >= 0) out.doubleSided = src.model->materials[out.material].doubleSided;
  if (!prim.targets.empty())
    src.note("gltf-morph-targets", ptr + "/targets",
             std::to_string(prim.targets.size()) + " morph targets are not read");
  return true;
}

namespace {

std::string imageDataUrl(const GltfSource& src, int image) {
  if (image < 0 || static_cast<std::size_t>(image) >= src.imageBytes.size() ||
      src.imageBytes[image].empty())
    return {};
  return encodeDataUrl(src.imageMime[image], src.imageBytes[image]);
}

NodePtr makeTexture(const GltfSource& src, int textureIndex) {
  if (textureIndex < 0 || static_cast<std::size_t>(textureIndex) >= src.model->textures.size())
    return nullptr;
  const std::string url = imageDataUrl(src, src.model->textures[textureIndex].source);
  if (url.empty()) return nullptr;
  NodePtr tex = parser::makeNode("ImageTexture");
  parser::setStrings(*tex, "url", {url});
  return tex;
}

}  // namespace

NodePtr Appearances::get(int material, bool textured) {
  auto key = std::make_pair(material, textured);
  if (auto it = made_.find(key); it != made_.end()) return it->second;
  NodePtr app = parser::makeNode("Appearance");
  NodePtr mat = parser::makeNode("Material");
  if (material >= 0) {
    const tinygltf::Material& m = src_.model->materials[material];
    const auto& c = m.pbrMetallicRoughness.baseColorFactor;
    if (c.size() == 4) {
      parser::setNumbers(*mat, "diffuseColor", FieldType::SFColor, {c[0], c[1], c[2]});
      if (m.alphaMode == "BLEND" && c[3] < 1)
        parser::setNumbers(*mat, "transparency", FieldType::SFFloat, {1 - c[3]});
    }
    const auto& e = m.emissiveFactor;
    if (e.size() == 3 && (e[0] > 0 || e[1] > 0 || e[2] > 0))
      parser::setNumbers(*mat, "emissiveColor", FieldType::SFColor, {e[0], e[1], e[2]});
    if (textured)
      if (NodePtr tex = makeTexture(src_, m.pbrMetallicRoughness.baseColorTexture.index))
        parser::addChild(*app, "texture", tex);
  }
  parser::addChild(*app, "material", mat);
  made_[key] = app;
  return app;
}

NodePtr makeShape(const MeshData& mesh, Appearances& appearances, NodePtr coord, NodePtr normal,
                  std::uint32_t first) {
  NodePtr shape = parser::makeNode("Shape");
  parser::addChild(*shape, "appearance", appearances.get(mesh.material, !mesh.texCoords.empty()));
  NodePtr ifs = parser::makeNode("IndexedFaceSet");
  if (!coord) {
    coord = parser::makeNode("Coordinate");
    std::vector<double> pts;
    for (const auto& p : mesh.positions) pts.insert(pts.end(), {p.x(), p.y(), p.z()});
    parser::setNumbers(*coord, "point", FieldType::MFVec3f, std::move(pts));
    if (!mesh.normals.empty()) {
      normal = parser::makeNode("Normal");
      std::vector<double> ns;
      for (const auto& v : mesh.normals) ns.insert(ns.end(), {v.x(), v.y(), v.z()});
      parser::setNumbers(*normal, "vector", FieldType::MFVec3f, std::move(ns));
    }
  }
  std::vector<double> ci, ti;
  ci.reserve(mesh.triangles.size() / 3 * 4);
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      ci.push_back(first + mesh.triangles[t + k]);
      ti.push_back(mesh.triangles[t + k]);
    }
    ci.push_back(-1);
    ti.push_back(-1);
  }
  if (mesh.doubleSided) parser::setBool(*ifs, "solid", false);
  parser::setNumbers(*ifs, "coordIndex", FieldType::MFInt32, std::move(ci));
  if (!mesh.texCoords.empty()) {
    NodePtr tc = parser::makeNode("TextureCoordinate");
    std::vector<double> uv;
    for (const auto& p : mesh.texCoords) uv.insert(uv.end(), {p.x(), p.y()});
    parser::setNumbers(*tc, "point", FieldType::MFVec2f, std::move(uv));
    parser::addChild(*ifs, "texCoord", tc);
    if (first != 0) parser::setNumbers(*ifs, "texCoordIndex", FieldType::MFInt32, std::move(ti));
  }
  parser::addChild(*ifs, "coord", coord);
  if (normal) parser::addChild(*ifs, "normal", normal);
  parser::addChild(*shape, "geometry", ifs);
  return shape;
}

std::string DefNames::make(std::string_view wanted) {
  const std::string base = anim::defIdentifier(wanted);
  std::string name = base;
  for (int k = 2; used_.count(name); ++k) name = base + "_" + std::to_string(k);
  used_.insert(name);
  return name;
}

}  // namespace hanim::gltf::detail
