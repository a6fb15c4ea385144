#include "viewer/image_stats.h"

#include <doctest/doctest.h>

namespace hanim::viewer {
namespace {

const Color kBlue{0.0f, 0.0f, 1.0f};

void fillRect(Image& image, int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g,
              std::uint8_t b) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = r, p[1] = g, p[2] = b;
    }
}

}  // namespace

TEST_CASE("a background-only image is blank: no share, an empty box") {
  const Image image(10, 8, 3, kBlue);
  CHECK(foregroundShare(image, kBlue) == 0.0);
  CHECK(foregroundBox(image, kBlue).empty());
  CHECK(foregroundBox(image, kBlue).width() == 0);
  CHECK(foregroundShare(Image{}, kBlue) == 0.0);
}

TEST_CASE("a drawn rectangle gives its share, inclusive box, centre and mean colour") {
  Image image(20, 10, 3, kBlue);
  fillRect(image, 4, 2, 7, 5, 200, 100, 0);  // 4 x 4 pixels
  CHECK(foregroundShare(image, kBlue) == doctest::Approx(16.0 / 200.0));
  const PixelBox box = foregroundBox(image, kBlue);
  CHECK(box.xmin == 4);
  CHECK(box.ymin == 2);
  CHECK(box.xmax == 7);
  CHECK(box.ymax == 5);
  CHECK(box.width() == 4);
  CHECK(box.height() == 4);
  CHECK(box.centerX() == 6.0);
  CHECK(box.centerY() == 4.0);
  const Color mean = meanForegroundColor(image, kBlue);
  CHECK(mean.r == doctest::Approx(200.0 / 255.0));
  CHECK(mean.g == doctest::Approx(100.0 / 255.0));
  CHECK(mean.b == doctest::Approx(0.0));
}

TEST_CASE("differences within the tolerance count as background") {
  Image image(5, 5, 3, kBlue);
  fillRect(image, 0, 0, 0, 0, 0, 0, 255 - kDefaultTolerance);  // just within
  fillRect(image, 4, 4, 4, 4, kDefaultTolerance + 1, 0, 255);  // just outside
  const PixelBox box = foregroundBox(image, kBlue);
  CHECK(box.xmin == 4);
  CHECK(box.ymin == 4);
  CHECK(box.width() == 1);
  CHECK(foregroundBox(image, kBlue, 0).xmin == 0);
}

TEST_CASE("alpha is ignored: RGBA images are judged by colour") {
  Image image(3, 3, 4, kBlue);
  image.at(1, 1)[3] = 0;
  CHECK(foregroundShare(image, kBlue) == 0.0);
  fillRect(image, 2, 0, 2, 0, 255, 255, 255);
  CHECK(foregroundShare(image, kBlue) == doctest::Approx(1.0 / 9.0));
}

}  // namespace hanim::viewer
