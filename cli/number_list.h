// Numbers given on the command line as one argument: "0.3,1.1,0.4" (--target, constraint specs).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hanim::cli {

// The numbers of `s` separated by `sep`; nullopt when an item is not a whole finite number.
std::optional<std::vector<double>> parseNumberList(const std::string& s, char sep = ',');

}  // namespace hanim::cli
