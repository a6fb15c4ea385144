// Where tests find their inputs: the project tree and the read-only shared corpus beside it.
#pragma once

#include <filesystem>
#include <string>

namespace hanim::test {

inline std::filesystem::path sourceDir() { return HANIM_SOURCE_DIR; }
// ../shared relative to the project root; tests skip cleanly when it is absent.
inline std::filesystem::path sharedDir() { return sourceDir() / ".." / "shared"; }
inline bool haveShared() { return std::filesystem::exists(sharedDir() / "models" / "external"); }
inline std::filesystem::path external(const std::string& rel) {
  return sharedDir() / "models" / "external" / rel;
}

}  // namespace hanim::test
