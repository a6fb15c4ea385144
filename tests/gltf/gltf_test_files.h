// Small glTF files written by tests: JSON text plus one binary buffer, as a .gltf with a .bin
// beside it or as a GLB, so that each case's numbers are in view next to its assertions.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hanim::test {

// Builds a buffer of accessors, one bufferView each.
struct GltfBuilder {
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
  std::string bin;

  int floats(const std::vector<float>& v, const char* type, int components) {
    return add(v.data(), v.size() * 4, v.size() / components, 5126, type, &v);
  }
  int ushorts(const std::vector<std::uint16_t>& v, const char* type, int components) {
    return add(v.data(), v.size() * 2, v.size() / components, 5123, type, nullptr);
  }

  // As .gltf + .bin in `dir`; returns the .gltf path.
  std::filesystem::path writeGltf(const std::filesystem::path& dir, const std::string& stem) {
    std::filesystem::create_directories(dir);
    nlohmann::json d = doc;
    d["buffers"] = {{{"uri", stem + ".bin"}, {"byteLength", bin.size()}}};
    std::ofstream(dir / (stem + ".bin"), std::ios::binary) << bin;
    std::ofstream(dir / (stem + ".gltf")) << d.dump(1);
    return dir / (stem + ".gltf");
  }

  std::string glb() const {
    nlohmann::json d = doc;
    d["buffers"] = {{{"byteLength", bin.size()}}};
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string out = "glTF";
    put(out, 2);
    put(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.size()));
    put(out, static_cast<std::uint32_t>(json.size()));
    put(out, 0x4E4F534A);
    out += json;
    put(out, static_cast<std::uint32_t>(b.size()));
    put(out, 0x004E4942);
    out += b;
    return out;
  }

 private:
  static void put(std::string& s, std::uint32_t v) {
    char c[4];
    std::memcpy(c, &v, 4);
    s.append(c, 4);
  }

  int add(const void* data, std::size_t bytes, std::size_t count, int componentType,
          const char* type, const std::vector<float>* minmax) {
    while (bin.size() % 4) bin += '\0';
    const std::size_t offset = bin.size();
    bin.append(static_cast<const char*>(data), bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    nlohmann::json acc = {{"bufferView", doc["bufferViews"].size() - 1},
                          {"componentType", componentType},
                          {"count", count},
                          {"type", type}};
    if (minmax && std::string(type) == "SCALAR" && !minmax->empty()) {
      acc["min"] = {*std::min_element(minmax->begin(), minmax->end())};
      acc["max"] = {*std::max_element(minmax->begin(), minmax->end())};
    }
    doc["accessors"].push_back(acc);
    return static_cast<int>(doc["accessors"].size() - 1);
  }
};

}  // namespace hanim::test
