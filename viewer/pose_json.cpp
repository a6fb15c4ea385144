#include "viewer/pose_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hanim::viewer {
namespace {

bool numbersOf(const nlohmann::json& value, std::size_t count, double* out) {
  if (!value.is_array() || value.size() != count) return false;
  for (std::size_t i = 0; i < count; ++i) {
    if (!value[i].is_number()) return false;
    out[i] = value[i].get<double>();
  }
  return true;
}

std::string jointKey(const Joint& joint, int index) {
  if (!joint.name.empty()) return joint.name;
  if (!joint.def.empty()) return joint.def;
  return "joint_" + std::to_string(index);
}

}  // namespace

bool applyPoseJson(std::string_view text, const Humanoid& humanoid, Pose& pose, std::string& error,
                   std::vector<std::string>* warnings) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) {
    error = "not a JSON object";
    return false;
  }
  if (pose.jointCount() != humanoid.jointCount()) pose = restPose(humanoid);
  for (const auto& [section, size] : {std::pair{"rotations", 4}, std::pair{"translations", 3}}) {
    if (!doc.contains(section)) continue;
    const nlohmann::json& entries = doc[section];
    if (!entries.is_object()) {
      error = std::string("\"") + section + "\" must be an object of joint names";
      return false;
    }
    for (const auto& [name, value] : entries.items()) {
      double v[4] = {0, 0, 0, 0};
      if (!numbersOf(value, static_cast<std::size_t>(size), v)) {
        error =
            std::string(section) + "." + name + ": expected " + std::to_string(size) + " numbers";
        return false;
      }
      const int j = humanoid.findJoint(name);
      if (j < 0) {
        if (warnings) warnings->push_back("no joint named \"" + name + "\"; ignored");
        continue;
      }
      if (size == 4)
        pose.rotation[j] = quaternionFromAxisAngle(v[0], v[1], v[2], v[3]);
      else
        pose.translation[j] = Vec3(v[0], v[1], v[2]);
    }
  }
  for (const auto& [key, value] : doc.items())
    if (key != "rotations" && key != "translations" && warnings)
      warnings->push_back("unknown key \"" + key + "\"; ignored");
  return true;
}

bool applyPoseFile(const std::string& path, const Humanoid& humanoid, Pose& pose,
                   std::string& error, std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  if (!applyPoseJson(text.str(), humanoid, pose, error, warnings)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

std::string poseToJson(const Humanoid& humanoid, const Pose& pose, const Pose* rest) {
  nlohmann::ordered_json rotations = nlohmann::ordered_json::object();
  nlohmann::ordered_json translations = nlohmann::ordered_json::object();
  for (int j = 0; j < pose.jointCount() && j < humanoid.jointCount(); ++j) {
    const std::string key = jointKey(humanoid.joints[j], j);
    const Eigen::Vector4d r = axisAngleFromQuaternion(pose.rotation[j]);
    rotations[key] = {r[0], r[1], r[2], r[3]};
    const Vec3& t = pose.translation[j];
    const bool differs = rest && j < rest->jointCount() ? t != rest->translation[j] : !t.isZero();
    if (differs) translations[key] = {t.x(), t.y(), t.z()};
  }
  nlohmann::ordered_json doc;
  doc["rotations"] = rotations;
  if (!translations.empty()) doc["translations"] = translations;
  return doc.dump(2) + "\n";
}

}  // namespace hanim::viewer
