"use strict";
// `hanim export` of every bundled model and of animated files, and the X3D 4 outputs of
// `hanim animate`, `hanim edit` and `hanim import-bvh` (which go through the same rewrites),
// load in X_ITE in headless Chromium with no console error or warning, and the joint centres
// X_ITE computes at several times of each animation agree with `hanim sample --json` to 1e-5 m.
// Usage: node web/browser/test/xite_exports.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const s = require("../lib/session.js");

const TOLERANCE = 1e-5; // m; X_ITE keeps keys and key values in float32 (see web/xite/README.md)
const TIMES = [0.5, 1.3, 2.9]; // none a multiple of a cycleInterval

async function main() {
  const cli = process.argv[2];
  if (!cli || !fs.existsSync(cli)) s.skip("usage: xite_exports.js HANIM_CLI");
  s.requireBrowser();
  const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-xite-"));
  // name: the output's file name; args(out): the hanim command that writes it.
  const inputs = [];
  const exported = (file, animated, corpus) => inputs.push({
    name: path.basename(path.dirname(file)) + "_" + path.basename(file),
    args: (out) => ["export", file, "-o", out], animated, corpus });
  const model = (f) => path.join(s.projectRoot, "models", f);
  for (const f of fs.readdirSync(path.join(s.projectRoot, "models")).filter((f) => f.endsWith(".x3d")))
    exported(model(f), false, false);
  exported(path.join(__dirname, "data", "kick.x3d"), true, false);
  for (const rel of ["x3dschema/KoreanCharacterMotionAnnexC01Jin.x3d", // interpolators
    "x3djsonld/KoreanCharacterMotionAnnexD01Jin.x3d", // HAnimMotion
    "hanimutilitykit/JoeHAnimKick1a.x3d"]) { // skin + interpolators
    const p = s.sharedModel(rel);
    if (p) exported(p, true, true);
    else console.log(`note: ../shared/models/external/${rel} absent, not checked`);
  }
  // The animation verbs' own X3D 4 outputs. Inputs without an animation of their own, or (edit)
  // whose own clip the verb disables, so no two clips drive one joint.
  const made = (name, args, corpus) => inputs.push({ name, args, animated: true, corpus });
  const walk = model("loa1_walk.keys.json");
  made("animate_loa1_interpolators.x3d", (o) => ["animate", model("loa1_humanoid.x3d"), walk, "-o", o], false);
  made("animate_skinned_motion.x3d", (o) => ["animate", model("skinned_humanoid.x3d"), walk, "--motion", "-o", o], false);
  made("edit_loa1_walk.x3d", (o) => ["edit", model("loa1_humanoid.x3d"), "--keys", walk, "--walk", "-o", o], false);
  const bvh = s.sharedModel("pybvh/cmu_12_01_walk.bvh");
  if (bvh) {
    made("import_bvh_own_motion.x3d", (o) => ["import-bvh", bvh, "--fps", "30", "-o", o], false);
    made("import_bvh_onto_loa1_interpolators.x3d",
      (o) => ["import-bvh", bvh, "--onto", model("loa1_humanoid.x3d"), "--interpolators", "--fps", "30", "-o", o], false);
  }
  const jin = s.sharedModel("x3dschema/JinLOA1.x3d"); // textured, no animation
  if (jin) {
    made("animate_jin_motion.x3d", (o) => ["animate", jin, walk, "--motion", "-o", o], true);
    if (bvh) made("import_bvh_onto_jin_motion.x3d", (o) => ["import-bvh", bvh, "--onto", jin, "--fps", "30", "-o", o], true);
  }
  const joe = s.sharedModel("hanimutilitykit/JoeHAnimKick1a.x3d"); // a site under a joint
  if (joe) made("edit_joe_kick.x3d", (o) => ["edit", joe, "--constrain", "l_ankle:plant", "-o", o], true);
  let failures = 0;
  const browser = await s.launch();
  try {
    await s.withServer({ "/files/": out + path.sep }, async (base) => {
      for (const { name, args, animated, corpus } of inputs) {
        const exported = path.join(out, name);
        s.hanim(cli, args(exported));
        const t = Date.now();
        const { page, log, ok } = await s.openInXite(browser, base, `${base}/files/${name}`);
        await page.waitForTimeout(300); // messages of the first frames
        // A corpus file's missing textures and Inlines are the input's, not the export's.
        const all = [...log.errors, ...log.warnings];
        const problems = corpus ? all.filter((m) => !s.isMissingResource(m)) : all;
        let line = `${name}: loaded=${ok} errors=${log.errors.length} warnings=${log.warnings.length}` +
          (all.length > problems.length ? ` (${all.length - problems.length} about the input's missing resources)` : "");
        if (!ok || problems.length) failures++;
        if (animated && ok) {
          const poses = await s.posesAt(page, TIMES);
          let worst = 0, joints = 0, where = "";
          for (const pose of poses) {
            const ours = JSON.parse(s.hanim(cli, ["sample", exported, "--time", String(pose.time), "--json"]));
            if (pose.running === 0) { failures++; line += " NO RUNNING TIMESENSOR"; }
            ours.humanoids.forEach((h, hi) => {
              const theirs = pose.humanoids[hi]?.joints ?? [];
              if (theirs.length !== h.joints.length) { failures++; line += ` joint count ${theirs.length} != ${h.joints.length}`; }
              h.joints.forEach((j, ji) => {
                const x = theirs[ji];
                if (!x) return;
                if (x.name !== j.name) { failures++; line += ` order ${x.name} != ${j.name}`; }
                const d = Math.hypot(...j.position.map((v, k) => v - x.centerWorld[k]));
                joints++;
                if (d > worst) { worst = d; where = `${j.name} at t=${pose.time}`; }
              });
            });
          }
          line += ` joints compared=${joints} worst=${worst.toExponential(2)} m (${where})`;
          if (!(worst <= TOLERANCE) || joints === 0) { failures++; line += " TOO FAR"; }
        }
        console.log(`${line} ${Date.now() - t} ms`);
        for (const p of problems.slice(0, 5)) console.log(`    ${p.slice(0, 300)}`);
        await page.close();
      }
    });
  } finally {
    await browser.close();
    fs.rmSync(out, { recursive: true, force: true });
  }
  console.log(failures ? `FAILED: ${failures} problems` : "all exports load cleanly in X_ITE");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
