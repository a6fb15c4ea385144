"use strict";
// `hanim export` of every bundled model and of the animated test file, in X3DOM (npm x3dom
// 1.8.3, as an <inline>) in headless Chromium, with our HAnim component
// (web/x3dom/x3dom-hanim.js):
// - zero console errors and warnings and nothing but INFO lines in X3DOM's log;
// - the figure is drawn where X_ITE draws it: the same file (static models) under the same
//   camera in X_ITE and X3DOM, the pixels each draws over its background compared (overlap
//   over union, IoU ≥ MIN_IOU); the animated file must cover MIN_PIXELS pixels;
// - without the component (kick.x3d), X3DOM's only complaints are the known ones: npm's core
//   build has no HAnim nodes ("Unrecognised X3D element <HAnim…>", and the ROUTEs into the
//   joints it then cannot find), and it draws no figure. This check keeps the reason the
//   component exists documented; it fails when a new X3DOM build changes that.
// Usage: node web/browser/test/x3dom_exports.js HANIM_CLI   (exit 77 = skipped)
// HANIM_KEEP_SCREENSHOTS=DIR keeps the PNGs.
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");
const c = require("../lib/x3dom_check.js");
const { foregroundMask } = require("../lib/png.js");

const HANIM_UNKNOWN = /^WARNING: (Unrecognised X3D element <HAnim[A-Za-z]*>|not yet available route - can't find all DEFs)/;
const MIN_IOU = 0.8;
const MIN_PIXELS = 500;

// A camera on +Z that frames the joints and sites (`hanim fk`): 1.5 × the larger extent away.
function camera(cli, file) {
  const fk = JSON.parse(s.hanim(cli, ["fk", file, "--json"]));
  const pts = fk.humanoids.flatMap((h) => [...h.joints, ...(h.sites ?? [])].map((j) => j.position));
  const lo = [0, 1, 2].map((i) => Math.min(...pts.map((p) => p[i])));
  const hi = [0, 1, 2].map((i) => Math.max(...pts.map((p) => p[i])));
  const size = Math.max(hi[1] - lo[1], (hi[0] - lo[0]) * 0.75, 0.3);
  return [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 1.5 * size];
}

// The same camera for X_ITE: a Viewpoint as the first child of the Scene (bound at load).
function withViewpoint(file, out, vp) {
  const xml = fs.readFileSync(file, "utf8");
  fs.writeFileSync(out, xml.replace(/<Scene>/, `<Scene>\n    <Viewpoint position='${vp.join(" ")}'/>`));
}

async function xiteShot(browser, base, url, file) {
  const { page, ok } = await s.openInXite(browser, base, url);
  await page.waitForTimeout(1500);
  const png = await page.locator("x3d-canvas").screenshot(file ? { path: file } : {});
  await page.close();
  return ok ? png : null;
}

function iou(a, b) {
  let both = 0, either = 0;
  for (let i = 0; i < a.mask.length; i++) {
    both += a.mask[i] & b.mask[i];
    either += a.mask[i] | b.mask[i];
  }
  return either ? both / either : 0;
}

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: x3dom_exports.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-x3dom-"));
  const keep = process.env.HANIM_KEEP_SCREENSHOTS;
  const shot = (name) => (keep ? path.join(keep, name) : null);
  const inputs = fs.readdirSync(path.join(s.projectRoot, "models")).filter((f) => f.endsWith(".x3d"))
    .map((f) => ({ file: path.join(s.projectRoot, "models", f), animated: false }));
  inputs.push({ file: path.join(__dirname, "data", "kick.x3d"), animated: true });
  let failures = 0;
  const browser = await s.launch();
  try {
    await s.withServer({ "/files/": out + path.sep }, async (base) => {
      for (const { file, animated } of inputs) {
        const name = path.basename(file);
        const exported = path.join(out, name);
        s.hanim(cli, ["export", file, "-o", exported]);
        const vp = camera(cli, exported);
        const r = await c.openWithComponent(browser, base, `${base}/files/${name}`, { viewpoint: vp }, 1500);
        const problems = c.complaints(r);
        const mine = foregroundMask(await c.canvasShot(r.page, shot(`${name}-x3dom.png`)));
        await r.page.close();
        let line = `${name}: state=${r.state} complaints=${problems.length} pixels drawn=${mine.count}`;
        let bad = r.state !== "loaded" || problems.length > 0 || mine.count < MIN_PIXELS;
        if (!animated) {
          withViewpoint(exported, path.join(out, "xite-" + name), vp);
          const png = await xiteShot(browser, base, `${base}/files/xite-${name}`, shot(`${name}-xite.png`));
          if (!png) {
            bad = true;
            line += " X_ITE did not load it";
          } else {
            const theirs = foregroundMask(png);
            const overlap = iou(mine, theirs);
            line += ` X_ITE pixels=${theirs.count} IoU=${overlap.toFixed(3)}`;
            if (!(overlap >= MIN_IOU)) bad = true;
          }
        }
        if (bad) failures++;
        console.log(line + (bad ? " FAILED" : ""));
        for (const m of problems.slice(0, 5)) console.log(`    ${m.slice(0, 300)}`);
      }
      // Without the component: only the known complaints, and no figure.
      const name = "kick.x3d";
      const vp = camera(cli, path.join(out, name));
      const r = await s.openInX3dom(browser, base, `${base}/files/${name}`, { viewpoint: vp });
      await r.page.waitForTimeout(1000);
      r.x3domLog = await r.page.evaluate(() => Array.from(x3dom.debug.logContainer.querySelectorAll("p")).map((p) => ({ text: p.textContent })));
      const said = c.complaints(r);
      const known = said.filter((m) => HANIM_UNKNOWN.test(m)), other = said.filter((m) => !HANIM_UNKNOWN.test(m));
      const bare = foregroundMask(await c.canvasShot(r.page, shot("kick-without-component.png")));
      await r.page.close();
      const bad = known.length === 0 || other.length > 0 || bare.count >= MIN_PIXELS;
      if (bad) failures++;
      console.log(`${name} without the component: ${known.length} known HAnim complaints, ${other.length} others, ` +
        `pixels drawn=${bare.count}${bad ? " FAILED (expected only the known complaints and no figure)" : ""}`);
      for (const m of other.slice(0, 5)) console.log(`    ${m.slice(0, 300)}`);
    });
  } finally {
    await browser.close();
    fs.rmSync(out, { recursive: true, force: true });
  }
  console.log(failures ? `FAILED: ${failures} problems` : "every export loads cleanly in X3DOM and is drawn");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
