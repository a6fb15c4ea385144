// The X3DOM variant of the --html page of `hanim export` (`--viewer x3dom`): one HTML file
// that plays an X3D scene in X3DOM (npm x3dom, the core build) with our HAnim component
// web/x3dom/x3dom-hanim.js, the three files copied into a folder beside the page. Nothing is
// fetched from the network, and the page works from file:// and from a web server:
// - The X3D text is inside the page (a JavaScript string): file:// pages cannot fetch files.
//   A script parses it as XML and moves the Scene's nodes into the page's <scene> before X3DOM
//   starts (X3DOM reads the DOM on window load), so element and attribute names keep their
//   case and X3D's self-closed elements stay what they are (the HTML parser would not).
// - When X3DOM is ready the page sets `document.documentElement.dataset.hanim = "loaded"`
//   (or "error"), which the browser tests wait for.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace hanim::cli {

// Where the page's files come from.
struct X3domFiles {
  std::filesystem::path x3domDir;   // holds x3dom.js and x3dom.css (the npm package x3dom)
  std::filesystem::path component;  // x3dom-hanim.js
};

// X3DOM's folder: `explicitDir` when given, else $HANIM_X3DOM_DIR, else the copy that
// scripts/setup-web installs under web/browser of the source tree; the component from
// $HANIM_X3DOM_HANIM_JS, else web/x3dom/x3dom-hanim.js of the source tree. nullopt (with a
// message on `err`) when a file is missing.
std::optional<X3domFiles> findX3domFiles(const std::string& explicitDir, std::ostream& err);

// The folder name the page expects beside it.
inline constexpr std::string_view kX3domFolder = "x3dom";

// The page's HTML for `x3dXml` (an X3D XML document); `title` goes into <title>.
std::string x3domPageHtml(std::string_view x3dXml, std::string_view title);

// Copies x3dom.js, x3dom.css, X3DOM's package.json (its licence statement) and x3dom-hanim.js
// into `folder`, replacing older copies. False with "PATH: error: …" on `err` on failure.
bool copyX3domFiles(const X3domFiles& files, const std::filesystem::path& folder,
                    std::ostream& err);

}  // namespace hanim::cli
