// Printing diagnostics the way compilers do, to standard error.
#pragma once

#include <nlohmann/json.hpp>

#include "parser/diagnostic.h"

namespace hanim::cli {

void printDiagnostics(const parser::Diagnostics& diags);
nlohmann::json diagnosticsJson(const parser::Diagnostics& diags);

}  // namespace hanim::cli
