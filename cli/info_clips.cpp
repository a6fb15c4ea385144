#include "cli/info_clips.h"

#include "anim/scene_animation.h"
#include "hanim/humanoid.h"

namespace hanim::cli {
namespace {

struct ClipRow {
  std::string humanoid;
  const anim::Clip* clip;
  std::vector<std::string> joints;
};

}  // namespace

nlohmann::json clipsInfoJson(const parser::Scene& scene) {
  nlohmann::json out = nlohmann::json::array();
  Result<std::vector<Humanoid>> hs = buildHumanoids(scene);
  for (const Humanoid& h : hs.value) {
    Result<std::vector<anim::Clip>> clips = anim::extractClips(scene, h);
    for (const anim::Clip& c : clips.value) {
      const anim::ChannelCounts k = anim::countChannels(c);
      nlohmann::json joints = nlohmann::json::array();
      for (int j : c.jointsDriven()) joints.push_back(h.joints[j].name);
      out.push_back({{"humanoid", h.name},
                     {"name", c.name},
                     {"source", c.source},
                     {"duration", c.duration()},
                     {"loop", c.timing.loop},
                     {"enabled", c.timing.enabled},
                     {"joints_driven", joints},
                     {"channels",
                      {{"rotation", k.rotations},
                       {"translation", k.translations},
                       {"scale", k.scales},
                       {"other", k.other}}}});
    }
  }
  return out;
}

void printClipsInfo(const parser::Scene& scene, std::ostream& out) {
  const nlohmann::json clips = clipsInfoJson(scene);
  if (clips.empty()) return;
  out << "clips: " << clips.size() << '\n';
  for (const auto& c : clips) {
    out << "  " << c["name"].get<std::string>() << " (" << c["source"].get<std::string>()
        << "): " << c["duration"].get<double>() << " s" << (c["loop"].get<bool>() ? ", loop" : "")
        << (c["enabled"].get<bool>() ? "" : ", disabled") << ", " << c["joints_driven"].size()
        << " joints driven (" << c["channels"]["rotation"].get<int>() << " rotation, "
        << c["channels"]["translation"].get<int>() << " translation, "
        << c["channels"]["scale"].get<int>() << " scale";
    if (c["channels"]["other"].get<int>() > 0)
      out << ", " << c["channels"]["other"].get<int>() << " into humanoid/segment/site";
    out << ")\n";
  }
}

}  // namespace hanim::cli
