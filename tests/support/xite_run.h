// Running X_ITE (web/xite/inspect.js under Node) from tests: one process for several files, one
// JSON object per file (see web/xite/README.md). Tests skip when node or the npm packages are
// missing (scripts/setup-web installs them).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/paths.h"

namespace hanim::test {

inline bool haveXite() {
  return std::system("command -v node >/dev/null 2>&1") == 0 &&
         std::filesystem::exists(sourceDir() / "web/xite/node_modules/x_ite-node");
}

// What inspect.js does besides --time: TimeSensors to start as a TouchSensor would (--start
// DEF), fields to report at every time (--field DEF.field). Names must not hold a quote.
struct XiteRunOptions {
  std::vector<std::string> start;
  std::vector<std::string> fields;
};

// inspect.js --time T… FILE…; one JSON object per file, in order (fewer when the harness failed).
inline std::vector<nlohmann::json> runXiteInspect(const std::vector<std::string>& files,
                                                  const std::vector<double>& times,
                                                  const XiteRunOptions& options = {}) {
  std::string cmd = "node '" + (sourceDir() / "web/xite/inspect.js").string() + "'";
  for (double t : times) cmd += " --time " + std::to_string(t);
  for (const std::string& s : options.start) cmd += " --start '" + s + "'";
  for (const std::string& f : options.fields) cmd += " --field '" + f + "'";
  for (const std::string& f : files) cmd += " '" + f + "'";
  cmd += " 2>/dev/null";
  std::vector<nlohmann::json> out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  std::string text;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  ::pclose(p);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line, nullptr, false));
  return out;
}

}  // namespace hanim::test
