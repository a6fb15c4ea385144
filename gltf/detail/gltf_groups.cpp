// Which nodes form a humanoid: skins sharing joints, VRM humanoid bones, the nodes between.
#include <tiny_gltf.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>

#include "gltf/detail/gltf_scene.h"

namespace hanim::gltf::detail {
namespace {

std::string jsonString(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

void readVrm0(const nlohmann::json& vrm, VrmInfo& out) {
  out.major = 0;
  if (auto h = vrm.find("humanoid"); h != vrm.end() && h->is_object())
    if (auto bones = h->find("humanBones"); bones != h->end() && bones->is_array())
      for (const auto& b : *bones)
        if (b.is_object() && b.contains("node") && b["node"].is_number_integer())
          out.boneOfNode[b["node"].get<int>()] = jsonString(b, "bone");
  if (auto m = vrm.find("meta"); m != vrm.end() && m->is_object()) {
    out.name = jsonString(*m, "title");
    out.authors = jsonString(*m, "author");
    out.license = jsonString(*m, "licenseName");
  }
}

void readVrm1(const nlohmann::json& vrm, VrmInfo& out) {
  out.major = 1;
  if (auto h = vrm.find("humanoid"); h != vrm.end() && h->is_object())
    if (auto bones = h->find("humanBones"); bones != h->end() && bones->is_object())
      for (const auto& [bone, v] : bones->items())
        if (v.is_object() && v.contains("node") && v["node"].is_number_integer())
          out.boneOfNode[v["node"].get<int>()] = bone;
  if (auto m = vrm.find("meta"); m != vrm.end() && m->is_object()) {
    out.name = jsonString(*m, "name");
    if (auto a = m->find("authors"); a != m->end() && a->is_array())
      for (const auto& s : *a)
        if (s.is_string()) out.authors += (out.authors.empty() ? "" : ", ") + s.get<std::string>();
    out.license = jsonString(*m, "licenseUrl");
  }
}

// Union-find over skins.
int findRoot(std::vector<int>& up, int i) {
  while (up[i] != i) i = up[i] = up[up[i]];
  return i;
}

}  // namespace

VrmInfo readVrmInfo(const GltfSource& src, std::string_view extensionsJson) {
  VrmInfo out;
  if (extensionsJson.empty()) return out;
  nlohmann::json ext = nlohmann::json::parse(extensionsJson, nullptr, false);
  if (!ext.is_object()) return out;
  if (auto v = ext.find("VRMC_vrm"); v != ext.end() && v->is_object())
    readVrm1(*v, out);
  else if (auto v0 = ext.find("VRM"); v0 != ext.end() && v0->is_object())
    readVrm0(*v0, out);
  const int n = static_cast<int>(src.model->nodes.size());
  for (auto it = out.boneOfNode.begin(); it != out.boneOfNode.end();) {
    if (it->first < 0 || it->first >= n) {
      src.warning("vrm-bone-node",
                  out.major == 1 ? "/extensions/VRMC_vrm/humanoid/humanBones"
                                 : "/extensions/VRM/humanoid/humanBones",
                  "bone '" + it->second + "' names node " + std::to_string(it->first) +
                      ", which does not exist");
      it = out.boneOfNode.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

namespace {

// Node sets of the groups: skins joined when they share a joint; VRM bones join the skins
// they touch (all of them form one humanoid), or make a group of their own.
std::vector<std::set<int>> groupNodeSets(const GltfSource& src, const VrmInfo& vrm) {
  const auto& skins = src.model->skins;
  const int n = static_cast<int>(src.model->nodes.size());
  const int s = static_cast<int>(skins.size());
  std::vector<int> up(s + 1);
  std::iota(up.begin(), up.end(), 0);
  std::vector<int> owner(n, -1);  // first group slot touching the node
  auto touch = [&](int node, int slot) {
    if (owner[node] < 0)
      owner[node] = slot;
    else
      up[findRoot(up, slot)] = findRoot(up, owner[node]);
  };
  for (int i = 0; i < s; ++i)
    for (std::size_t k = 0; k < skins[i].joints.size(); ++k) {
      const int j = skins[i].joints[k];
      if (j < 0 || j >= n) {
        src.error("gltf-index", pointer("skins", i, "joints") + "/" + std::to_string(k),
                  "node " + std::to_string(j) + " does not exist");
        continue;
      }
      touch(j, i);
    }
  for (const auto& [node, bone] : vrm.boneOfNode) touch(node, s);
  std::map<int, std::set<int>> sets;
  for (int node = 0; node < n; ++node)
    if (owner[node] >= 0) sets[findRoot(up, owner[node])].insert(node);
  std::vector<std::set<int>> out;
  for (auto& [root, nodes] : sets) out.push_back(std::move(nodes));
  return out;
}

// Adds the nodes on the way from each member up to another member.
void closePaths(const NodeGraph& g, std::set<int>& members) {
  std::vector<int> added;
  for (int j : members) {
    std::vector<int> path;
    for (int p = g.parent[j]; p >= 0; p = g.parent[p]) {
      if (members.count(p)) {
        added.insert(added.end(), path.begin(), path.end());
        break;
      }
      path.push_back(p);
    }
  }
  members.insert(added.begin(), added.end());
}

HumanoidGroup makeGroup(const GltfSource& src, const NodeGraph& g, const std::set<int>& members) {
  HumanoidGroup h;
  for (int node : g.order)
    if (members.count(node)) {
      h.jointOfNode[node] = static_cast<int>(h.joints.size());
      h.joints.push_back(node);
      int p = g.parent[node];
      while (p >= 0 && !members.count(p)) p = g.parent[p];
      h.jointParent.push_back(p >= 0 ? h.jointOfNode.at(p) : -1);
    }
  const auto& skins = src.model->skins;
  for (int i = 0; i < static_cast<int>(skins.size()); ++i)
    for (int j : skins[i].joints)
      if (members.count(j)) {
        h.skins.push_back(i);
        break;
      }
  for (int node : g.order) {
    const int skin = src.model->nodes[node].skin;
    if (skin >= 0 && std::find(h.skins.begin(), h.skins.end(), skin) != h.skins.end() &&
        src.model->nodes[node].mesh >= 0)
      h.skinnedMeshNodes.push_back(node);
  }
  return h;
}

}  // namespace

std::vector<HumanoidGroup> findHumanoids(const GltfSource& src, const NodeGraph& g,
                                         const VrmInfo& vrm) {
  std::vector<HumanoidGroup> out;
  for (std::set<int>& members : groupNodeSets(src, vrm)) {
    closePaths(g, members);
    out.push_back(makeGroup(src, g, members));
  }
  // Document order: by the first joint's position in the node order.
  std::vector<int> rank(g.parent.size(), 0);
  for (std::size_t i = 0; i < g.order.size(); ++i) rank[g.order[i]] = static_cast<int>(i);
  std::sort(out.begin(), out.end(), [&](const HumanoidGroup& a, const HumanoidGroup& b) {
    return rank[a.joints.front()] < rank[b.joints.front()];
  });
  for (std::size_t i = 0; i < g.parent.size(); ++i) {
    const int skin = src.model->nodes[i].skin;
    if (skin >= static_cast<int>(src.model->skins.size()))
      src.error("gltf-index", pointer("nodes", static_cast<int>(i), "skin"),
                "skin " + std::to_string(skin) + " does not exist");
  }
  return out;
}

}  // namespace hanim::gltf::detail
