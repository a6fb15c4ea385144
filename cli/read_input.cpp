#include "cli/read_input.h"

namespace hanim::cli {

parser::ReadOptions& inputReadOptions() {
  static parser::ReadOptions options;
  return options;
}

parser::ReadResult readInput(const std::string& path) {
  return parser::readScene(path, inputReadOptions());
}

}  // namespace hanim::cli
