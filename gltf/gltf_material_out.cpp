// Appearances as glTF materials (gltf/write_gltf.h): Material, PhysicalMaterial and
// UnlitMaterial fields, and ImageTexture files embedded in the buffer.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "gltf/detail/gltf_builder.h"
#include "hanim/detail/node_fields.h"
#include "parser/local_url.h"

namespace hanim::gltf::detail {
namespace {

using hanim::detail::readNode;
using hanim::detail::readNumber;
using hanim::detail::readStrings;
using hanim::detail::readVec3;

std::vector<double> rgba(const Vec3& c, double alpha) {
  return {std::clamp(c.x(), 0.0, 1.0), std::clamp(c.y(), 0.0, 1.0), std::clamp(c.z(), 0.0, 1.0),
          std::clamp(alpha, 0.0, 1.0)};
}
std::vector<double> rgb(const Vec3& c) {
  return {std::clamp(c.x(), 0.0, 1.0), std::clamp(c.y(), 0.0, 1.0), std::clamp(c.z(), 0.0, 1.0)};
}

// "image/png" or "image/jpeg" from the first bytes; empty for anything else.
std::string imageMime(const std::string& bytes) {
  if (bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "image/png";
  if (bytes.size() > 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
      static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF)
    return "image/jpeg";
  return {};
}

// The image of an ImageTexture: the first url that is a local PNG / JPEG file.
int imageFor(GltfBuilder& b, const parser::Node& texture) {
  std::string why;
  for (const std::string& url : readStrings(texture, "url")) {
    parser::LocalUrl local = parser::resolveLocalUrl(b.file, url, b.options.allowOutsideFolder);
    if (local.path.empty()) {
      why += (why.empty() ? "" : "; ") + local.refusal;
      continue;
    }
    if (auto it = b.images.find(local.path); it != b.images.end()) return it->second;
    std::ifstream in(local.path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string mime = imageMime(bytes);
    if (mime.empty()) {
      why += (why.empty() ? "'" : "; '") + url + "' is not a PNG or JPEG file here";
      continue;
    }
    tinygltf::Image image;
    image.name = std::filesystem::path(local.path).stem().string();
    image.mimeType = mime;
    image.bufferView = b.addBufferView(bytes.data(), bytes.size(), 0);
    b.model.images.push_back(std::move(image));
    const int index = static_cast<int>(b.model.images.size() - 1);
    b.images[local.path] = index;
    return index;
  }
  b.warn("gltf-texture-missing", texture.loc,
         "ImageTexture not embedded (" + (why.empty() ? std::string("no url") : why) +
             "): the material is written without it");
  return -1;
}

int textureFor(GltfBuilder& b, const parser::Node& appearance) {
  parser::NodePtr texture = readNode(appearance, "texture");
  if (!texture) return -1;
  if (texture->type != "ImageTexture") {
    b.warn("gltf-texture-missing", texture->loc,
           texture->type + " is not written to glTF (only ImageTexture with a PNG or JPEG file)");
    return -1;
  }
  if (readNode(appearance, "textureTransform"))
    b.warn("gltf-texture-transform", appearance.loc,
           "TextureTransform is not written to glTF: the texture is placed without it");
  if (auto it = b.textures.find(texture.get()); it != b.textures.end()) return it->second;
  const int image = imageFor(b, *texture);
  b.textures[texture.get()] = -1;
  if (image < 0) return -1;
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = readNumber(*texture, "repeatS", 1) != 0 ? TINYGLTF_TEXTURE_WRAP_REPEAT
                                                          : TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  sampler.wrapT = readNumber(*texture, "repeatT", 1) != 0 ? TINYGLTF_TEXTURE_WRAP_REPEAT
                                                          : TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  b.model.samplers.push_back(sampler);
  tinygltf::Texture t;
  t.sampler = static_cast<int>(b.model.samplers.size() - 1);
  t.source = image;
  b.model.textures.push_back(t);
  return b.textures[texture.get()] = static_cast<int>(b.model.textures.size() - 1);
}

void useExtension(GltfBuilder& b, const std::string& name) {
  if (std::find(b.model.extensionsUsed.begin(), b.model.extensionsUsed.end(), name) ==
      b.model.extensionsUsed.end())
    b.model.extensionsUsed.push_back(name);
}

void unlit(GltfBuilder& b, tinygltf::Material& m) {
  m.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  useExtension(b, "KHR_materials_unlit");
}

// The material's own fields; `textured` X3D textures replace the diffuse colour.
void materialFields(GltfBuilder& b, const parser::Node* mat, bool textured, tinygltf::Material& m) {
  auto& pbr = m.pbrMetallicRoughness;
  pbr.metallicFactor = 0;
  pbr.roughnessFactor = 1;
  if (!mat) {  // X3D: no Material = unlit, white (or the texture)
    unlit(b, m);
    return;
  }
  double alpha = 1 - readNumber(*mat, "transparency", 0);
  if (mat->type == "PhysicalMaterial") {
    pbr.baseColorFactor =
        rgba(textured ? Vec3::Ones() : readVec3(*mat, "baseColor", Vec3::Constant(0.8)), alpha);
    pbr.metallicFactor = std::clamp(readNumber(*mat, "metallic", 1), 0.0, 1.0);
    pbr.roughnessFactor = std::clamp(readNumber(*mat, "roughness", 1), 0.0, 1.0);
    m.emissiveFactor = rgb(readVec3(*mat, "emissiveColor", Vec3::Zero()));
  } else if (mat->type == "UnlitMaterial") {
    pbr.baseColorFactor =
        rgba(textured ? Vec3::Ones() : readVec3(*mat, "emissiveColor", Vec3::Ones()), alpha);
    unlit(b, m);
  } else {
    pbr.baseColorFactor =
        rgba(textured ? Vec3::Ones() : readVec3(*mat, "diffuseColor", Vec3::Constant(0.8)), alpha);
    pbr.roughnessFactor = std::clamp(1 - readNumber(*mat, "shininess", 0.2), 0.0, 1.0);
    m.emissiveFactor = rgb(readVec3(*mat, "emissiveColor", Vec3::Zero()));
  }
  if (alpha < 1) m.alphaMode = "BLEND";
}

}  // namespace

int materialFor(GltfBuilder& b, const parser::Node& shape) {
  parser::NodePtr geometry = readNode(shape, "geometry");
  const bool doubleSided = geometry && readNumber(*geometry, "solid", 1) == 0;
  parser::NodePtr appearance = readNode(shape, "appearance");
  const auto key = std::make_pair(static_cast<const parser::Node*>(appearance.get()), doubleSided);
  if (auto it = b.materials.find(key); it != b.materials.end()) return it->second;
  tinygltf::Material m;
  m.doubleSided = doubleSided;
  const int texture = appearance ? textureFor(b, *appearance) : -1;
  parser::NodePtr mat = appearance ? readNode(*appearance, "material") : nullptr;
  materialFields(b, mat.get(), texture >= 0, m);
  if (texture >= 0) m.pbrMetallicRoughness.baseColorTexture.index = texture;
  if (appearance) m.name = !appearance->def.empty() ? appearance->def : mat ? mat->def : "";
  b.model.materials.push_back(std::move(m));
  const int index = static_cast<int>(b.model.materials.size() - 1);
  b.materials[key] = index;
  return index;
}

}  // namespace hanim::gltf::detail
