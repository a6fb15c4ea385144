// The --html page of `hanim export`: one HTML file that plays an X3D scene in X_ITE, with
// X_ITE's own files (from the npm package x_ite) copied into a folder beside it. Nothing is
// fetched from the network, and the page works both from file:// and from a web server:
//
// - The X3D text is inside the page (a JavaScript string), because Chromium refuses fetch() of
//   file:// URLs, so <x3d-canvas src='…'> cannot read a file beside the page.
// - X_ITE loads its components (HAnim, Text, …) with import(), which Chromium also refuses for
//   file:// pages; the page loads them as classic <script> elements instead (the same files).
// - X_ITE asks for its stylesheet in CORS mode (crossorigin + integrity), which fails on
//   file:// and keeps the canvas hidden; on file:// the page drops those two attributes.
// When the scene is ready the page sets `document.documentElement.dataset.hanim = "loaded"`
// (or "error"), which the browser tests wait for.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace hanim::cli {

// X_ITE's `dist` folder: `explicitDir` when given, else $HANIM_X_ITE_DIR, else the copies that
// scripts/setup-web installs under web/browser and web/xite of the source tree. nullopt (with a
// message on `err`) when none holds x_ite.min.js.
std::optional<std::filesystem::path> findXiteDist(const std::string& explicitDir,
                                                  std::ostream& err);

// The folder name the page expects beside it.
inline constexpr std::string_view kXiteFolder = "x_ite";

// A JavaScript string literal for `s`; '<', '>' and '&' escaped so that nothing in it can end
// or confuse the <script> element holding it. (Shared with x3dom_page.cpp.)
std::string jsString(std::string_view s);
// `s` with & < > " escaped for HTML text and attribute values.
std::string htmlEscape(std::string_view s);

// Copies one file beside a page, making its folders; says why on err when it cannot.
bool copyFileCreatingFolders(const std::filesystem::path& from, const std::filesystem::path& to,
                             std::ostream& err);

// The page's HTML for `x3dXml` (an X3D XML document); `title` goes into <title>.
std::string webPageHtml(std::string_view x3dXml, std::string_view title);

// Copies what the page needs from `dist` (x_ite.min.js, x_ite.css, LICENSE.md, the minified
// components, fonts, images, hatching and linetype patterns) into `folder`, replacing older
// copies. False with "PATH: error: …" on `err` on failure.
bool copyXiteFiles(const std::filesystem::path& dist, const std::filesystem::path& folder,
                   std::ostream& err);

}  // namespace hanim::cli
