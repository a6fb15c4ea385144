#include "viewer/contact_sheet.h"

#include <doctest/doctest.h>

#include <vector>

namespace hanim::viewer {
namespace {

std::vector<Image> frames(int n, int w, int h) {
  std::vector<Image> out;
  for (int i = 0; i < n; ++i) out.emplace_back(w, h, 3, Color{i / 10.0f, 1.0f, 0.0f});
  return out;
}

}  // namespace

TEST_CASE("five frames make a 3 x 2 sheet, filled left to right, top to bottom") {
  const Image sheet = contactSheet(frames(5, 20, 10));
  CHECK(sheet.width == 60);
  CHECK(sheet.height == 20);
  CHECK(sheet.channels == 3);
  CHECK(sheet.at(0, 0)[0] == toByte(0.0f));
  CHECK(sheet.at(45, 5)[0] == toByte(0.2f));   // frame 2: row 0, column 2
  CHECK(sheet.at(25, 15)[0] == toByte(0.4f));  // frame 4: row 1, column 1
  CHECK(sheet.at(45, 15)[1] == 0);             // the unused cell has the background
}

TEST_CASE("columns and gaps set the sheet's size") {
  ContactSheetOptions options;
  options.gap = 2;
  CHECK(contactSheet(frames(5, 20, 10), options).width == 3 * 20 + 2 * 2);
  CHECK(contactSheet(frames(5, 20, 10), options).height == 2 * 10 + 1 * 2);
  options.columns = 5;
  const Image row = contactSheet(frames(5, 20, 10), options);
  CHECK(row.width == 5 * 20 + 4 * 2);
  CHECK(row.height == 10);
  options.columns = 1;
  CHECK(contactSheet(frames(4, 20, 10), options).height == 4 * 10 + 3 * 2);
  CHECK(contactSheet(frames(4, 20, 10)).width == 40);  // 4 frames: 2 x 2
  CHECK(contactSheet(frames(1, 7, 3)).width == 7);
}

TEST_CASE("an empty list gives an empty sheet; any RGBA frame makes the sheet RGBA") {
  CHECK(contactSheet({}).empty());
  std::vector<Image> mixed = frames(2, 4, 4);
  mixed.emplace_back(4, 4, 4, Color{});
  const Image sheet = contactSheet(mixed);
  CHECK(sheet.channels == 4);
  CHECK(sheet.at(0, 0)[3] == 255);
}

}  // namespace hanim::viewer
