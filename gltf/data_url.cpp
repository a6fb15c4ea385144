#include "gltf/data_url.h"

namespace tinygltf {
std::string base64_encode(unsigned char const* bytes, unsigned int len);  // in libtinygltf
std::string base64_decode(std::string const& s);
}  // namespace tinygltf

namespace hanim::gltf {

bool isDataUrl(std::string_view url) { return url.substr(0, 5) == "data:"; }

bool decodeDataUrl(std::string_view url, std::string& mediaType, std::string& bytes) {
  if (!isDataUrl(url)) return false;
  const std::size_t comma = url.find(',');
  if (comma == std::string_view::npos) return false;
  std::string_view head = url.substr(5, comma - 5);
  constexpr std::string_view kBase64 = ";base64";
  if (head.size() < kBase64.size() || head.substr(head.size() - kBase64.size()) != kBase64)
    return false;
  mediaType = std::string(head.substr(0, head.size() - kBase64.size()));
  bytes = tinygltf::base64_decode(std::string(url.substr(comma + 1)));
  return true;
}

std::string encodeDataUrl(std::string_view mediaType, std::string_view bytes) {
  return "data:" + std::string(mediaType) + ";base64," +
         tinygltf::base64_encode(reinterpret_cast<const unsigned char*>(bytes.data()),
                                 static_cast<unsigned int>(bytes.size()));
}

std::string describeUrl(std::string_view url) {
  if (!isDataUrl(url)) return std::string(url);
  const std::size_t end = url.find_first_of(";,");
  const std::size_t kb = (url.size() * 3 / 4 + 1023) / 1024;
  return std::string(url.substr(0, end)) + ", " + std::to_string(kb) + " KB";
}

}  // namespace hanim::gltf
