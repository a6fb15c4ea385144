"use strict";
// `hanim export` of every bundled model and of the animated test file loads in X3DOM (npm
// x3dom 1.8.3, as an <inline>) in headless Chromium without console errors.
// X3DOM's npm build is its core profile: it has no HAnim component (x3dom-full.js is not on
// npm), so it reports each HAnim element as unknown (a warning) and does not draw the figure.
// Those warnings are listed, not failed; anything else X3DOM says is a failure.
// Usage: node web/browser/test/x3dom_exports.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");

// The unknown HAnim elements, and the ROUTEs into the joints inside them that X3DOM then cannot
// connect.
const HANIM_UNKNOWN = /^WARNING: (Unrecognised X3D element <HAnim[A-Za-z]*>|not yet available route - can't find all DEFs)/;

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: x3dom_exports.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-x3dom-"));
  const inputs = fs.readdirSync(path.join(s.projectRoot, "models")).filter((f) => f.endsWith(".x3d"))
    .map((f) => path.join(s.projectRoot, "models", f));
  inputs.push(path.join(__dirname, "data", "kick.x3d"));
  let failures = 0;
  const browser = await s.launch();
  try {
    await s.withServer({ "/files/": out + path.sep }, async (base) => {
      for (const file of inputs) {
        const name = path.basename(file);
        s.hanim(cli, ["export", file, "-o", path.join(out, name)]);
        const { page, log, state, x3domLog } = await s.openInX3dom(browser, base, `${base}/files/${name}`);
        const said = x3domLog.map((m) => m.text).filter((t) => !t.startsWith("INFO:"));
        const hanimUnknown = said.filter((m) => HANIM_UNKNOWN.test(m));
        const other = [...log.errors, ...log.warnings, ...said.filter((m) => !HANIM_UNKNOWN.test(m))];
        const bad = state !== "loaded" || other.length > 0;
        if (bad) failures++;
        console.log(`${name}: state=${state} console errors=${log.errors.length} warnings=${log.warnings.length}, ` +
          `X3DOM log: ${other.length} problems, ${hanimUnknown.length} about HAnim (not in the npm build)${bad ? " FAILED" : ""}`);
        for (const m of other.slice(0, 5)) console.log(`    ${m.slice(0, 300)}`);
        await page.close();
      }
    });
  } finally {
    await browser.close();
    fs.rmSync(out, { recursive: true, force: true });
  }
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
