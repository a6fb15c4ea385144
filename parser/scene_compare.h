// Structural equality of scenes, for round-trip tests: same nodes, DEF/USE sharing, field
// values, ROUTEs, PROTOs, IMPORT/EXPORT. Header statements (version, profile, components, units,
// meta) are compared only when asked, since converting encodings changes them.
#pragma once

#include <string>

#include "parser/scene.h"

namespace hanim::parser {

struct CompareOptions {
  bool compareHeader = false;
};

// True when equal; otherwise false and `why` says where they first differ.
bool scenesEqual(const Scene& a, const Scene& b, std::string* why = nullptr,
                 const CompareOptions& options = {});

}  // namespace hanim::parser
