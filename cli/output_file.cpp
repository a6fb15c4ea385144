#include "cli/output_file.h"

#include <filesystem>
#include <iostream>

namespace hanim::cli {

CLI::Option* addOutputOptions(CLI::App* cmd, OutputPath& out, const std::string& help,
                              bool required) {
  CLI::Option* o = cmd->add_option("-o,--output", out.path, help);
  if (required) o->required();
  addForceFlag(cmd, out);
  return o;
}

void addForceFlag(CLI::App* cmd, OutputPath& out) {
  cmd->add_flag("-f,--force", out.force, "Overwrite an existing output file");
}

bool checkOutput(const OutputPath& out, std::initializer_list<std::string_view> inputs,
                 std::ostream& err) {
  if (out.path.empty() || out.path == "-") return true;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(out.path);
  for (std::string_view in : inputs) {
    if (in.empty() || in == "-") continue;
    fs::path q{std::string(in)};
    if (fs::exists(p, ec) && fs::exists(q, ec) && fs::equivalent(p, q, ec)) {
      err << out.path << ": error: the output would replace the input file; choose another name\n";
      return false;
    }
  }
  if (fs::exists(p, ec) && !out.force) {
    err << out.path << ": error: output file exists; use --force to overwrite it\n";
    return false;
  }
  return true;
}

bool writeOutput(const std::string& path, std::string_view bytes, std::ostream& err) {
  if (path == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    return static_cast<bool>(std::cout);
  }
  std::string error;
  if (!parser::writeFileAtomically(path, bytes, error)) {
    err << path << ": error: " << error << '\n';
    return false;
  }
  return true;
}

std::optional<parser::Encoding> outputEncoding(const std::string& path, const std::string& to,
                                               std::string_view verb, std::ostream& err) {
  if (!to.empty()) {
    auto enc = parser::encodingFromExtension("x." + to);
    if (!enc)
      err << "hanim " << verb << ": error: --to must be x3d, x3dv, wrl or x3dj, not '" << to
          << "'\n";
    return enc;
  }
  auto enc = parser::encodingFromExtension(path);
  if (!enc)
    err << "hanim " << verb << ": error: cannot tell the output encoding from '" << path
        << "': use a .x3d, .x3dv, .wrl or .x3dj name, or --to\n";
  return enc;
}

}  // namespace hanim::cli
