// The animation part of `hanim info`: every humanoid's clips (TimeSensor-driven interpolators
// and HAnimMotions) with duration and the joints they drive.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "parser/scene.h"

namespace hanim::cli {

nlohmann::json clipsInfoJson(const parser::Scene& scene);
void printClipsInfo(const parser::Scene& scene, std::ostream& out);

}  // namespace hanim::cli
