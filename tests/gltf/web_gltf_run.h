// Running the web/gltf Node scripts (three.js, the Khronos validator) from tests. Tests skip
// with a message when node or the npm packages are missing (scripts/setup-web installs them).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace hanim::test {

inline bool haveWebGltf(const std::string& package) {
  return std::filesystem::exists(sourceDir() / "web/gltf/node_modules" / package) &&
         std::system("command -v node >/dev/null 2>&1") == 0;
}

// node web/gltf/SCRIPT ARGS; standard output parsed as one JSON value (discarded on failure).
inline nlohmann::json runWebGltf(const std::string& script, const std::string& args) {
  const std::string cmd = "node " + shellQuote((sourceDir() / "web/gltf" / script).string()) + " " +
                          args + " 2>/dev/null";
  std::string text;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    ::pclose(p);
  }
  return nlohmann::json::parse(text, nullptr, false);
}

// three.js's joints and skinned vertices at `times` (seconds) of clip 0 (three_sample.js).
inline nlohmann::json threeSample(const std::filesystem::path& file,
                                  const std::vector<double>& times) {
  std::string list;
  for (double t : times) list += (list.empty() ? "" : ",") + std::to_string(t);
  return runWebGltf("three_sample.js",
                    shellQuote(file.string()) + " --times " + list + " --vertices");
}

}  // namespace hanim::test
