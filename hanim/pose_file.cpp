#include "hanim/pose_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hanim/name_mapping.h"

namespace hanim {
namespace {

// The location of the key "name" inside the object that follows "section" (nlohmann keeps no
// positions, so the key is found again in the text).
parser::SourceLoc keyLoc(std::string_view text, std::string_view section, std::string_view key) {
  const std::string quotedSection = nlohmann::json(std::string(section)).dump();
  std::size_t from = text.find(quotedSection);
  if (from == std::string_view::npos) from = 0;
  const std::string quoted = nlohmann::json(std::string(key)).dump();
  const std::size_t at = text.find(quoted, from);
  return at == std::string_view::npos ? parser::SourceLoc{} : parser::sourceLocAt(text, at);
}

bool numbers(const nlohmann::json& v, std::size_t n, double* out) {
  if (!v.is_array() || v.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].is_number()) return false;
    out[i] = v[i].get<double>();
  }
  return true;
}

}  // namespace

Result<PoseFile> parsePoseFile(std::string_view text, const std::string& name) {
  Result<PoseFile> r;
  r.value.path = name;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based: the character where parsing stopped.
    r.diagnostics.error("pose-json", name, parser::sourceLocAt(text, e.byte > 0 ? e.byte - 1 : 0),
                        std::string("invalid JSON: ") + e.what());
    return r;
  }
  if (!j.is_object()) {
    r.diagnostics.error("pose-format", name, {1, 1}, "a pose file is a JSON object");
    return r;
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& section = it.key();
    if (section != "rotations" && section != "translations") {
      r.diagnostics.warning("pose-format", name, keyLoc(text, section, section),
                            "unknown key '" + section + "' ignored");
      continue;
    }
    if (!it->is_object()) {
      r.diagnostics.error("pose-format", name, keyLoc(text, section, section),
                          "'" + section + "' must map joint names to arrays");
      continue;
    }
    const bool rot = section == "rotations";
    for (auto e = it->begin(); e != it->end(); ++e) {
      const parser::SourceLoc loc = keyLoc(text, section, e.key());
      double v[4];
      if (!numbers(e.value(), rot ? 4 : 3, v)) {
        r.diagnostics.error(
            "pose-format", name, loc,
            "joint '" + e.key() + "': expected " + (rot ? "[x, y, z, angle]" : "[x, y, z]"));
        continue;
      }
      if (rot)
        r.value.rotations.push_back(
            {e.key(), quaternionFromAxisAngle(v[0], v[1], v[2], v[3]), loc});
      else
        r.value.translations.push_back({e.key(), Vec3(v[0], v[1], v[2]), loc});
    }
  }
  return r;
}

Result<PoseFile> readPoseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Result<PoseFile> r;
    r.value.path = path;
    r.diagnostics.error("pose-unreadable", path, {}, "cannot open the pose file");
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parsePoseFile(ss.str(), path);
}

int resolveJointName(const Humanoid& h, std::string_view name) {
  if (int j = h.findJoint(name); j >= 0) return j;
  const std::string_view standard = standardJointName(name);
  if (!standard.empty())
    if (int j = h.findJoint(standard); j >= 0) return j;
  // Course names without a standard joint (CUISSE G.), in any of their spellings.
  const std::string folded = foldCourseName(name);
  for (int j = 0; j < h.jointCount(); ++j)
    if (!h.joints[j].name.empty() && foldCourseName(h.joints[j].name) == folded) return j;
  return -1;
}

bool applyPoseFile(const Humanoid& h, const PoseFile& file, Pose& pose,
                   parser::Diagnostics& diagnostics) {
  bool ok = true;
  auto find = [&](const std::string& joint, parser::SourceLoc loc) {
    const int j = resolveJointName(h, joint);
    if (j < 0 || j >= pose.jointCount()) {
      diagnostics.error("pose-unknown-joint", file.path, loc,
                        "the humanoid has no joint '" + joint + "'");
      ok = false;
      return -1;
    }
    return j;
  };
  for (const auto& r : file.rotations)
    if (int j = find(r.joint, r.loc); j >= 0) pose.rotation[j] = r.rotation;
  for (const auto& t : file.translations)
    if (int j = find(t.joint, t.loc); j >= 0) pose.translation[j] = t.translation;
  return ok;
}

}  // namespace hanim
