"use strict";
// X3DOM plays our animated exports with our HAnim component (web/x3dom/x3dom-hanim.js): the
// joint centres X3DOM's runtime computes, read at several moments together with the clock of
// that frame, move, and agree with `hanim sample --time T --json` to 1e-5 m. Files: the kick
// test file (interpolators), `hanim demo`'s demo.x3d, `hanim animate --motion` (HAnimMotion),
// and the corpus's animated files (interpolators, HAnimMotion, skin) when present.
// Skinned files: every skin vertex X3DOM deforms is also compared with the skinning formula
// applied to `hanim sample --space humanoid` joint matrices (hanim-semantics.md §4.5).
// Usage: node web/browser/test/x3dom_animation.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");
const c = require("../lib/x3dom_check.js");

// X3DOM's skin vertices and the humanoid's joints list, with the driving clock, in one frame.
function skinState() {
  const doc = x3dom.canvases[0].doc;
  const h = (doc._hanimHumanoids || [])[0];
  const coord = h && h._cf.skinCoord.node;
  if (!coord || !h._skin) return null;
  const clocks = doc._nodeBag.timer.map((t) => ({ type: t.typeName(), isActive: t._vf.isActive, time: x3dom.isa(t, x3dom.nodeTypes.TimeSensor) ? t._vf.time : t._time,
    startTime: x3dom.isa(t, x3dom.nodeTypes.TimeSensor) ? t._vf.startTime : t._startTime ?? null, DEF: t._DEF }));
  return {
    clocks,
    points: coord._vf.point.map((p) => [p.x, p.y, p.z]),
    rest: Array.from(h._skin.rest),
    joints: h._skin.joints.map((j) => ({ name: j._vf.name, index: Array.from(j._vf.skinCoordIndex), weight: Array.from(j._vf.skinCoordWeight) })),
  };
}

// p' = p + Σ w·(G·p − p) with our G (humanoid space, no binding matrices in these files).
function worstSkin(state, ours) {
  const G = new Map(ours.humanoids[0].joints.map((j) => [j.name, j.matrix]));
  const out = state.rest.map((v) => v);
  for (const j of state.joints) {
    const m = G.get(j.name);
    if (!m) continue;
    j.index.forEach((v, k) => {
      const w = j.weight.length ? j.weight[Math.min(k, j.weight.length - 1)] : 1;
      const p = state.rest.slice(3 * v, 3 * v + 3);
      for (let r = 0; r < 3; r++) out[3 * v + r] += w * (m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] - p[r]);
    });
  }
  let worst = 0;
  state.points.forEach((p, v) => {
    worst = Math.max(worst, Math.hypot(p[0] - out[3 * v], p[1] - out[3 * v + 1], p[2] - out[3 * v + 2]));
  });
  return worst;
}

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: x3dom_animation.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-x3dom-anim-"));
  const files = []; // { name, file (served from out), corpus }
  const add = (name, args, corpus = false) => {
    s.hanim(cli, [...args, "-o", path.join(out, name), "--force"]);
    files.push({ name, corpus });
  };
  add("kick.x3d", ["export", path.join(__dirname, "data", "kick.x3d")]);
  s.hanim(cli, ["demo", "-o", path.join(out, "demo"), "--force"]);
  files.push({ name: "demo/demo.x3d", corpus: false });
  add("wave_motion.x3d", ["animate", path.join(s.projectRoot, "models", "course_skeleton.x3d"),
    path.join(s.projectRoot, "models", "course_wave.keys.json"), "--motion"]);
  for (const rel of ["x3dschema/KoreanCharacterMotionAnnexC01Jin.x3d", // interpolators
    "x3djsonld/KoreanCharacterMotionAnnexD01Jin.x3d", // HAnimMotion
    "hanimutilitykit/JoeHAnimKick1a.x3d"]) { // skin + interpolators
    const p = s.sharedModel(rel);
    if (p) add(path.basename(path.dirname(rel)) + "_" + path.basename(rel), ["export", p], true);
    else console.log(`note: ../shared/models/external/${rel} absent, not checked`);
  }
  let failures = 0;
  const browser = await s.launch();
  try {
    await s.withServer({ "/files/": out + path.sep }, async (base) => {
      for (const { name, corpus } of files) {
        const file = path.join(out, name);
        const t0 = Date.now();
        const r = await c.openWithComponent(browser, base, `${base}/files/${name}`);
        const problems = c.complaints(r, corpus), aboutInput = c.complaints(r).length - problems.length;
        const play = await c.checkPlays(r.page, cli, file);
        let line = `${name}: complaints=${problems.length}${aboutInput ? ` (+${aboutInput} about the input's own textures/Inlines/faces)` : ""} moments=${play.moments.length} ` +
          `(T=${play.moments.map((m) => m.T.toFixed(3)).join(", ")} by ${play.moments[0]?.clock}) ` +
          `joints compared=${play.joints} worst=${play.worst.toExponential(2)} m moved=${play.moved.toFixed(3)} m`;
        const bad = r.state !== "loaded" || problems.length > 0 || play.problems.length > 0;
        const skin = await r.page.evaluate(skinState);
        let skinBad = false;
        if (skin) {
          const t = c.driverTime(skin);
          const ours = JSON.parse(s.hanim(cli, ["sample", file, "--time", String(t.T), "--space", "humanoid", "--json"]));
          const w = worstSkin(skin, ours);
          line += ` skin vertices=${skin.points.length} worst=${w.toExponential(2)} m`;
          skinBad = !(w <= c.TOLERANCE);
        }
        if (bad || skinBad) failures++;
        console.log(`${line} ${Date.now() - t0} ms${bad || skinBad ? " FAILED" : ""}`);
        for (const m of [...problems, ...play.problems].slice(0, 6)) console.log(`    ${m.slice(0, 300)}`);
        await r.page.close();
      }
    });
  } finally {
    await browser.close();
    fs.rmSync(out, { recursive: true, force: true });
  }
  console.log(failures ? `FAILED: ${failures} files` : "X3DOM plays every animation as hanim samples it");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
