"use strict";
// Every corpus humanoid (../shared/models/external), through `hanim convert IN OUT.x3d` and
// through `hanim export IN -o OUT.x3d` (X3D 4.0), loads in X_ITE (Node, x_ite-node): export
// outputs with no error and no warning; convert outputs (lossless, so they keep the input's own
// faults, e.g. the ROUTE into HAnimSegment.set_translation of Castle's hanim_transforms.x3dv)
// with no error and no warning about undeclared components (convert adds the COMPONENT
// statements a header lacks; X_ITE reports "Unknown node type" when it has not loaded the
// component yet and "does not match component/profile statements" when an earlier file did),
// and what else X_ITE says about them is listed. Files export refuses
// (PROTO humanoids: `hanim upgrade` first; files our reader rejects) are listed.
// Usage: node web/xite/corpus_exports.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const { execFileSync, spawnSync } = require("child_process");

const SKIP = 77;
const here = __dirname;
const corpus = path.resolve(here, "../../../shared/models/external");
const cli = process.argv[2];
if (!cli || !fs.existsSync(cli)) { console.log("SKIP: usage: corpus_exports.js HANIM_CLI"); process.exit(SKIP); }
if (!fs.existsSync(path.join(here, "node_modules", "x_ite-node"))) { console.log("SKIP: web/xite/node_modules missing (scripts/setup-web)"); process.exit(SKIP); }
if (!fs.existsSync(corpus)) { console.log("SKIP: ../shared/models/external missing"); process.exit(SKIP); }

const files = [];
(function walk(d) {
  for (const e of fs.readdirSync(d, { withFileTypes: true })) {
    const p = path.join(d, e.name);
    if (e.isDirectory()) walk(p);
    else if (/\.(x3d|x3dv|wrl)(\.gz)?$/.test(e.name)) files.push(p);
  }
})(corpus);
files.sort();

const out = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-corpus-"));
const jobs = []; // {kind, input, output}
const refused = [];
for (const f of files) {
  const base = path.relative(corpus, f).replace(/[\\/]/g, "__").replace(/\./g, "_");
  for (const kind of ["convert", "export"]) {
    const output = path.join(out, `${base}.${kind}.x3d`);
    const args = kind === "convert" ? ["convert", f, output] : ["export", f, "-o", output];
    const r = spawnSync(cli, args, { encoding: "utf8" });
    if (r.status === 0) jobs.push({ kind, input: f, output });
    else refused.push(`${kind} ${path.relative(corpus, f)}: exit ${r.status}: ${(r.stderr.match(/error: .*/) || [""])[0].slice(0, 160)}`);
  }
}
const r = spawnSync(process.execPath, [path.join(here, "inspect.js"), ...jobs.map((j) => j.output)],
  { encoding: "utf8", maxBuffer: 1 << 28 });
const results = new Map(r.stdout.split("\n").filter(Boolean).map((l) => JSON.parse(l)).map((j) => [j.file, j]));
let failures = 0;
for (const j of jobs) {
  const x = results.get(j.output);
  const problems = !x ? ["no result"] : [...x.errors, ...x.warnings];
  const fatal = !x ? [] : j.kind === "export" ? problems
    : [...x.errors, ...x.warnings.filter((w) => /component\/profile statements/.test(w))];
  const bad = !x || !x.ok || fatal.length > 0;
  if (bad) failures++;
  const h = x?.humanoids?.map((h) => `${h.jointsFieldCount}/${h.skeletonJointCount}`).join(",") ?? "";
  console.log(`${bad ? "FAIL" : problems.length ? "note" : "ok  "} ${j.kind} ${path.relative(corpus, j.input)}: errors=${x?.errors.length} warnings=${x?.warnings.length} joints listed/in skeleton=${h}`);
  for (const p of (fatal.length ? fatal : problems).slice(0, 3)) console.log(`     ${p.slice(0, 240)}`);
}
for (const line of refused) console.log(`not written: ${line}`);
fs.rmSync(out, { recursive: true, force: true });
console.log(`${jobs.length} outputs loaded, ${failures} failed, ${refused.length} not written`);
process.exit(failures ? 1 : 0);
