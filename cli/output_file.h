// Output files of the writing verbs (convert, reach, render, animate, export, upgrade, …), one
// policy for all: an existing file is kept unless --force is given, an output never replaces
// one of the command's inputs, and every file is written atomically (a temporary file beside
// it, then a rename), so a failed command leaves no partial output.
#pragma once

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "parser/diagnostic.h"
#include "parser/scene.h"
#include "parser/write.h"

namespace hanim::cli {

struct OutputPath {
  std::string path;  // "-" = standard output (where the verb allows it)
  bool force = false;
};

// Adds `-o,--output PATH` (with `help`) and `-f,--force` to `cmd`.
CLI::Option* addOutputOptions(CLI::App* cmd, OutputPath& out, const std::string& help,
                              bool required = true);
// Only `-f,--force`, for verbs whose output is positional (convert IN OUT).
void addForceFlag(CLI::App* cmd, OutputPath& out);

// May `out` be written? False, with "PATH: error: …" on `err`, when it exists and --force was not
// given, or when it is one of `inputs` (same file, even under another name). "-" and an empty
// path always may.
bool checkOutput(const OutputPath& out, std::initializer_list<std::string_view> inputs,
                 std::ostream& err);

// Writes bytes atomically; false with "PATH: error: …" on `err` on failure. "-" writes stdout.
bool writeOutput(const std::string& path, std::string_view bytes, std::ostream& err);

// The encoding for a scene output: `to` ("x3d", "x3dv", "wrl") when given, else from the
// extension; nullopt with a message on `err` (naming `verb`) when neither says.
std::optional<parser::Encoding> outputEncoding(const std::string& path, const std::string& to,
                                               std::string_view verb, std::ostream& err);

}  // namespace hanim::cli
