"use strict";
// The page of `hanim export --html` (X_ITE, and X3DOM with `--viewer x3dom`) plays in headless
// Chromium both from file:// and from a web server: it reports "loaded", prints nothing to the console, and its screenshot is not blank
// (pixels that differ from the background colour, counted in the PNG).
// Usage: node web/browser/test/html_page.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");
const { foregroundMask } = require("../lib/png.js");

// Pixels that differ from the background (the top-left pixel), counted in the PNG.
function nonBackgroundPixels(png) {
  const { count, total } = foregroundMask(png);
  return { count, total };
}

async function check(browser, url, shot) {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  const log = s.collectConsole(page);
  await page.goto(url, { waitUntil: "domcontentloaded", timeout: 180000 });
  const state = await page.waitForFunction(() => document.documentElement.dataset.hanim, null, { timeout: 120000 })
    .then((h) => h.jsonValue()).catch(() => "timeout");
  await page.waitForTimeout(1500); // a few frames of the animation
  const png = await page.screenshot({ path: shot });
  await page.close();
  const { count, total } = nonBackgroundPixels(png);
  return { state, log, count, total };
}

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: html_page.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-html-"));
  const keep = process.env.HANIM_KEEP_SCREENSHOTS; // a folder to keep the PNGs in
  let failures = 0;
  const browser = await s.launch();
  try {
    s.hanim(cli, ["export", path.join(__dirname, "data", "kick.x3d"), "-o", path.join(out, "kick.x3d"), "--html",
      "--x_ite", path.join(s.root, "node_modules", "x_ite", "dist")]);
    s.hanim(cli, ["export", path.join(s.projectRoot, "models", "skinned_humanoid.x3d"), "-o", path.join(out, "skinned.x3d"), "--html",
      "--x_ite", path.join(s.root, "node_modules", "x_ite", "dist")]);
    // The X3DOM page (--viewer x3dom): X3DOM with our HAnim component, files in x3dom/.
    s.hanim(cli, ["export", path.join(__dirname, "data", "kick.x3d"), "-o", path.join(out, "kick-x3dom.x3d"), "--html",
      "--viewer", "x3dom", "--x3dom", path.join(s.root, "node_modules", "x3dom")]);
    s.hanim(cli, ["export", path.join(s.projectRoot, "models", "skinned_humanoid.x3d"), "-o", path.join(out, "skinned-x3dom.x3d"),
      "--html", "--viewer", "x3dom", "--x3dom", path.join(s.root, "node_modules", "x3dom")]);
    await s.withServer({ "/out/": out + path.sep }, async (base) => {
      for (const name of ["kick", "skinned", "kick-x3dom", "skinned-x3dom"]) {
        for (const [how, url] of [["file", `file://${path.join(out, name + ".html")}`], ["http", `${base}/out/${name}.html`]]) {
          const shot = path.join(keep || out, `${name}-${how}.png`);
          const r = await check(browser, url, shot);
          const messages = [...r.log.errors, ...r.log.warnings];
          const bad = r.state !== "loaded" || messages.length > 0 || r.count < 500;
          if (bad) failures++;
          console.log(`${name}.html over ${how}: state=${r.state} console=${messages.length} non-background pixels=${r.count}/${r.total}${bad ? " FAILED" : ""}`);
          for (const m of messages.slice(0, 5)) console.log(`    ${m.slice(0, 300)}`);
        }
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
