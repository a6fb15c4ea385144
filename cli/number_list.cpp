#include "cli/number_list.h"

#include <cmath>
#include <sstream>

namespace hanim::cli {

std::optional<std::vector<double>> parseNumberList(const std::string& s, char sep) {
  std::vector<double> v;
  std::string item;
  std::stringstream in(s);
  while (std::getline(in, item, sep)) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(v.back())) return std::nullopt;
    } catch (...) {
      return std::nullopt;
    }
  }
  return v;
}

}  // namespace hanim::cli
