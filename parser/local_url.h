// Turning EXTERNPROTO / Inline URLs into local file paths. Nothing is ever fetched from the
// network; URLs that leave the model's folder are refused unless the caller allows it.
#pragma once

#include <string>

namespace hanim::parser {

struct LocalUrl {
  std::string path;      // resolved file path, empty when refused
  std::string fragment;  // after '#', e.g. the PROTO name
  std::string refusal;   // why it was refused (network URL, outside the folder, ...)
};

// `baseFile` is the file holding the URL. `allowOutside` lets absolute paths, `..` and
// symlinks leave the base file's folder.
LocalUrl resolveLocalUrl(const std::string& baseFile, const std::string& url, bool allowOutside);

}  // namespace hanim::parser
