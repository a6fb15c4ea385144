"use strict";
// Issue 9: every VRML97 / PROTO humanoid that `hanim upgrade` brings to native X3D 4.0 HAnim
// nodes (models/*.wrl and the corpus files of tests/cli/upgrade_test.cpp) loads in X3DOM with
// our HAnim component (web/x3dom/x3dom-hanim.js) without errors or warnings, is drawn, and when
// animated plays: joint centres read from X3DOM's runtime move and agree with
// `hanim sample --time T --json` on the upgraded file to 1e-5 m.
// Usage: node web/browser/test/x3dom_upgrades.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");
const c = require("../lib/x3dom_check.js");
const { foregroundMask } = require("../lib/png.js");

const MIN_PIXELS = 300;
// As tests/cli/upgrade_test.cpp: file, --inline-protos, a TimeSensor starts at load.
const CORPUS = [
  ["freewrl/nancy_h-anim.wrl", false, false], ["freewrl/gunner.wrl", false, false],
  ["xj3d/DiamondManLOA-0.wrl", false, false], ["openhrp3/sample1.wrl", false, false],
  ["h3dapi/BoxMan.x3d", true, true],
];

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: x3dom_upgrades.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-x3dom-upgrade-"));
  const inputs = fs.readdirSync(path.join(s.projectRoot, "models")).filter((f) => f.endsWith(".wrl"))
    .map((f) => ({ file: path.join(s.projectRoot, "models", f), inlineProtos: false, animated: false, corpus: false }));
  for (const [rel, inlineProtos, animated] of CORPUS) {
    const p = s.sharedModel(rel);
    if (p) inputs.push({ file: p, inlineProtos, animated, corpus: true });
    else console.log(`note: ../shared/models/external/${rel} absent, not checked`);
  }
  let failures = 0;
  const browser = await s.launch();
  try {
    await s.withServer({ "/files/": out + path.sep }, async (base) => {
      for (const { file, inlineProtos, animated, corpus } of inputs) {
        const name = path.basename(file).replace(/\.(wrl|x3d)$/, "") + ".x3d";
        const upgraded = path.join(out, name);
        s.hanim(cli, ["upgrade", file, "-o", upgraded, "--force", ...(inlineProtos ? ["--inline-protos"] : [])]);
        const t0 = Date.now();
        const r = await c.openWithComponent(browser, base, `${base}/files/${name}`, {}, 1500);
        const problems = c.complaints(r, corpus), aboutInput = c.complaints(r).length - problems.length;
        let line = `${name}: state=${r.state} complaints=${problems.length}` +
          (aboutInput ? ` (+${aboutInput} about the input's own textures/Inlines/faces or its Script/ProximitySensor)` : "");
        let bad = r.state !== "loaded" || problems.length > 0;
        const extra = [];
        if (animated) {
          const play = await c.checkPlays(r.page, cli, upgraded);
          line += ` joints compared=${play.joints} worst=${play.worst.toExponential(2)} m moved=${play.moved.toFixed(3)} m`;
          if (play.problems.length) bad = true;
          extra.push(...play.problems);
        }
        // Drawn: X3DOM's own viewpoint or default camera; the figure covers some pixels.
        // showAll() moves the camera in a transition (NavigationInfo transitionTime, 1 s by
        // default), so the picture is taken once the transition is over, and again a few times
        // on a slow machine until the figure is in view.
        await r.page.evaluate(() => document.querySelector("x3d").runtime.showAll());
        await r.page.waitForTimeout(1200);
        let shot = foregroundMask(await c.canvasShot(r.page));
        for (let k = 0; k < 8 && shot.count < MIN_PIXELS; k++) {
          await r.page.waitForTimeout(500);
          shot = foregroundMask(await c.canvasShot(r.page));
        }
        line += ` pixels drawn=${shot.count}`;
        if (shot.count < MIN_PIXELS) bad = true;
        if (bad) failures++;
        console.log(`${line} ${Date.now() - t0} ms${bad ? " FAILED" : ""}`);
        for (const m of [...problems, ...extra].slice(0, 6)) console.log(`    ${m.slice(0, 300)}`);
        await r.page.close();
      }
    });
  } finally {
    await browser.close();
    fs.rmSync(out, { recursive: true, force: true });
  }
  console.log(failures ? `FAILED: ${failures} files` : "every upgraded humanoid loads in X3DOM, and the animated ones play");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
