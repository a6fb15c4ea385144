#include "parser/local_url.h"

#include <cctype>
#include <filesystem>

namespace hanim::parser {
namespace fs = std::filesystem;

namespace {

bool isNetworkUrl(const std::string& u) {
  auto colon = u.find(':');
  if (colon == std::string::npos || colon < 2) return false;  // "C:" is a drive, not a scheme
  std::string scheme = u.substr(0, colon);
  for (char c : scheme)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.')
      return false;
  return scheme != "file";
}

std::string percentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

bool isWithin(const fs::path& dir, const fs::path& p) {
  auto d = dir.lexically_normal().string();
  auto q = p.lexically_normal().string();
  if (!d.empty() && d.back() != '/') d += '/';
  return q.compare(0, d.size(), d) == 0;
}

}  // namespace

LocalUrl resolveLocalUrl(const std::string& baseFile, const std::string& url, bool allowOutside) {
  LocalUrl r;
  std::string u = url;
  if (auto hash = u.find('#'); hash != std::string::npos) {
    r.fragment = u.substr(hash + 1);
    u = u.substr(0, hash);
  }
  if (isNetworkUrl(u)) {
    r.refusal = "network URL '" + url + "' is not fetched";
    return r;
  }
  if (u.rfind("file://", 0) == 0) u = u.substr(7);
  u = percentDecode(u);
  if (u.empty()) {
    r.refusal = "empty URL";
    return r;
  }
  std::error_code ec;
  fs::path base =
      baseFile.empty() || baseFile == "-" ? fs::current_path(ec) : fs::path(baseFile).parent_path();
  if (base.empty()) base = ".";
  fs::path dir = fs::absolute(base, ec);
  fs::path target = fs::path(u).is_absolute() ? fs::path(u) : dir / u;
  target = target.lexically_normal();
  if (!allowOutside) {
    if (fs::path(u).is_absolute()) {
      r.refusal = "absolute URL '" + url + "' is refused (it leaves the model's folder)";
      return r;
    }
    if (!isWithin(dir, target)) {
      r.refusal = "URL '" + url + "' leaves the model's folder and is refused";
      return r;
    }
    // A symlink may point outside: compare the real locations too.
    fs::path realDir = fs::weakly_canonical(dir, ec);
    fs::path realTarget = fs::weakly_canonical(target, ec);
    if (!ec && !isWithin(realDir, realTarget)) {
      r.refusal =
          "URL '" + url + "' leads outside the model's folder through a link and is refused";
      return r;
    }
  }
  if (!fs::exists(target, ec)) {
    r.refusal = "file '" + target.string() + "' does not exist";
    return r;
  }
  r.path = target.string();
  return r;
}

}  // namespace hanim::parser
