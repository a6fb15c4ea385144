// Reading scenes for the animation tests: the per-encoding readers plus local EXTERNPROTO
// resolution done here (the same job readScene does, which needs the scene writers to link).
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "hanim/humanoid.h"
#include "parser/file_bytes.h"
#include "parser/read.h"

namespace hanim::test {

inline parser::ReadResult readAny(std::string_view text, const std::string& name) {
  std::size_t i = 0;
  if (text.starts_with("\xEF\xBB\xBF")) i = 3;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\n' || text[i] == '\r')) ++i;
  if (i < text.size() && text[i] == '<') return parser::readXml(text, name, {});
  return parser::readClassic(text, name, {});
}

inline parser::ReadResult readModelFile(const std::filesystem::path& path) {
  std::string bytes, error, text;
  REQUIRE_MESSAGE(parser::readFileBytes(path.string(), bytes, std::size_t{1} << 30, error), error);
  if (parser::isGzip(bytes)) {
    REQUIRE(parser::gunzip(bytes, text, std::size_t{1} << 30, error));
  } else {
    text = std::move(bytes);
  }
  parser::ReadResult r = readAny(text, path.string());
  // EXTERNPROTO "file.wrl#Name" next to the file.
  for (auto& s : r.scene.body.statements) {
    auto* p = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&s);
    if (!p || !*p || !(*p)->external || (*p)->resolved) continue;
    for (const std::string& url : (*p)->urls) {
      const std::string file = url.substr(0, url.find('#'));
      const std::string frag = url.find('#') == std::string::npos ? "" : url.substr(url.find('#') + 1);
      const auto other = path.parent_path() / file;
      if (file.find(':') != std::string::npos || !std::filesystem::exists(other)) continue;
      std::string ob, oe;
      if (!parser::readFileBytes(other.string(), ob, std::size_t{1} << 30, oe)) continue;
      auto ext = std::make_shared<parser::ReadResult>(readAny(ob, other.string()));
      for (auto& es : ext->scene.body.statements) {
        auto* ep = std::get_if<std::shared_ptr<parser::ProtoDecl>>(&es);
        if (ep && *ep && (frag.empty() || (*ep)->name == frag)) {
          (*p)->resolved = std::shared_ptr<const parser::ProtoDecl>(ext, ep->get());
          break;
        }
      }
      if ((*p)->resolved) break;
    }
  }
  return r;
}

}  // namespace hanim::test
