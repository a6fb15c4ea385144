// The X3D 4.0 XML Schema check of written files, by xmllint (an independent validator), for
// the CLI tests; and the small file helpers those tests share.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace hanim::test {

// A folder of its own per process (ctest runs test cases in parallel processes), removed after.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& prefix)
      : path(std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

inline std::filesystem::path x3d4Schema() {
  return sharedDir() / "reference" / "x3d-schema" / "x3d-4.0.xsd";
}

inline bool haveXmllint() {
  return std::system("command -v xmllint >/dev/null 2>&1") == 0 &&
         std::filesystem::exists(x3d4Schema());
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// xmllint's verdict per file (one run: loading the schema is the slow part), and everything
// it said. `dir` holds its log.
inline std::pair<std::map<std::string, bool>, std::string> validateX3d4(
    const std::vector<std::filesystem::path>& files, const std::filesystem::path& dir) {
  std::map<std::string, bool> ok;
  if (files.empty()) return {ok, ""};
  const std::filesystem::path log = dir / "xmllint.log";
  std::string cmd = "xmllint --noout --nonet --schema " + shellQuote(x3d4Schema().string());
  for (const std::filesystem::path& f : files) cmd += " " + shellQuote(f.string());
  cmd += " >" + shellQuote(log.string()) + " 2>&1";
  (void)std::system(cmd.c_str());
  std::string all = slurp(log);
  std::stringstream in(all);
  for (std::string line; std::getline(in, line);)
    for (const std::filesystem::path& f : files) {
      if (line == f.string() + " validates") ok[f.string()] = true;
      if (line == f.string() + " fails to validate") ok[f.string()] = false;
    }
  return {ok, all};
}

// How many times `what` occurs in `text`.
inline std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace hanim::test
