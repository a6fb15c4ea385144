#include "gltf/data_url.h"

#include <doctest/doctest.h>

TEST_CASE("data URLs decode to their bytes and media type") {
  std::string media, bytes;
  // RFC 4648's examples: "Man" is TWFu, "Ma" is TWE=.
  REQUIRE(
      hanim::gltf::decodeDataUrl("data:application/octet-stream;base64,TWFuTWE=", media, bytes));
  CHECK(media == "application/octet-stream");
  CHECK(bytes == "ManMa");
  CHECK_FALSE(hanim::gltf::decodeDataUrl("data:text/plain,Man", media, bytes));  // not base64
  CHECK_FALSE(hanim::gltf::decodeDataUrl("image.png", media, bytes));
  CHECK(hanim::gltf::encodeDataUrl("image/png", "Man") == "data:image/png;base64,TWFu");
  CHECK(hanim::gltf::describeUrl("data:image/jpeg;base64,TWFu") == "data:image/jpeg, 1 KB");
  CHECK(hanim::gltf::describeUrl("a.png") == "a.png");
}
