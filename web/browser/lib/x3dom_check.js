"use strict";
// What the X3DOM checks share: load a file with our HAnim component (web/x3dom/x3dom-hanim.js)
// and list every complaint, and check that its animation plays: joint centres read from
// X3DOM's runtime at several moments move, and agree with `hanim sample --time T --json` at
// the time X3DOM's clock had in that same frame.
const s = require("./session.js");
const { x3domState } = require("./x3dom_probe.js");

const TOLERANCE = 1e-5; // m; X3DOM keeps keys and key values in float32, as X_ITE does
const MOMENTS = 3; // read-outs per animated file
const APART_MS = 700; // between read-outs

// What X3DOM says about a corpus file's own content rather than about HAnim: textures and
// Inlines that were not copied with the file (or are web addresses, refused offline), and its
// note that an IndexedFaceSet with creaseAngle 0 is drawn in the slower multi-index mode.
// Chromium's hint about X3DOM reading a texture back through a 2D canvas belongs there too.
const INPUT_NOTE = new RegExp(["Can't load Image", "Can't http request", "status: 404", "Couldn't load",
  "Fallback to inefficient multi-index mode since creaseAngle=0", "getImageData are faster with the willReadFrequently"].join("|"));
// Nodes of a corpus file that X3DOM's core build does not have and that are not HAnim (X3DOM
// has no Script node at all; ProximitySensor is in x3dom-full only), and the ROUTEs from a
// ProximitySensor that it then cannot connect.
const NOT_HANIM = /^WARNING: Unrecognised X3D element <(Script|ProximitySensor)>/;
const PROXIMITY_ROUTE = /^WARNING: not yet available route - can't find all DEFs for (position|orientation)_changed -> /;

// Everything X3DOM and the browser said that is not an INFO line (X3DOM's log) or, for a
// corpus file, about the input's own content (INPUT_NOTE) or its non-HAnim nodes (NOT_HANIM).
function complaints({ log, x3domLog }, corpus = false) {
  const all = [...log.errors, ...log.warnings, ...x3domLog.map((m) => m.text).filter((t) => !t.startsWith("INFO:"))];
  if (!corpus) return all;
  const proximity = all.some((m) => /<ProximitySensor>/.test(m));
  return all.filter((m) => !s.isMissingResource(m) && !INPUT_NOTE.test(m) && !NOT_HANIM.test(m) &&
    !(proximity && PROXIMITY_ROUTE.test(m)));
}

// Loads `url` in X3DOM with the component and waits `settleMs` for the first frames.
async function openWithComponent(browser, base, url, options = {}, settleMs = 1000) {
  const r = await s.openInX3dom(browser, base, url, { hanim: true, ...options });
  await r.page.waitForTimeout(settleMs);
  // The log is read again: messages of the first frames.
  r.x3domLog = await r.page.evaluate(() =>
    Array.from(x3dom?.debug?.logContainer?.querySelectorAll("p") ?? []).map((p) => ({ color: p.style.color, text: p.textContent })));
  return r;
}

// A PNG of X3DOM's canvas alone (its log hidden).
async function canvasShot(page, file) {
  await page.evaluate(() => {
    if (x3dom?.debug?.logContainer) x3dom.debug.logContainer.style.display = "none";
  });
  await page.waitForTimeout(100);
  return page.locator("canvas").first().screenshot(file ? { path: file } : {});
}

// The clock that drives the file: the first running TimeSensor, else the first started
// HAnimMotion. T = its frame time − its start (what `hanim sample --time` calls seconds since
// the clips' start).
function driverTime(state) {
  const c = state.clocks.find((k) => k.type === "TimeSensor" && k.isActive) ||
    state.clocks.find((k) => k.type === "HAnimMotion" && k.startTime !== null);
  return c ? { clock: c.DEF || c.name || c.type, T: c.time - c.startTime } : null;
}

// Reads the runtime MOMENTS times and compares with `hanim sample`. Returns
// { moments, joints, worst, where, moved, problems[] }.
async function checkPlays(page, cli, file) {
  const problems = [];
  let worst = 0, where = "", joints = 0, moved = 0;
  let first = null;
  const moments = [];
  for (let k = 0; k < MOMENTS; k++) {
    if (k) await page.waitForTimeout(APART_MS);
    const state = await page.evaluate(x3domState);
    const t = driverTime(state);
    if (!t) {
      problems.push("no running TimeSensor or HAnimMotion");
      break;
    }
    moments.push(t);
    const ours = JSON.parse(s.hanim(cli, ["sample", file, "--time", String(t.T), "--json"]));
    if (ours.humanoids.length !== state.humanoids.length)
      problems.push(`${state.humanoids.length} humanoids in X3DOM, ${ours.humanoids.length} in hanim sample`);
    ours.humanoids.forEach((h, hi) => {
      const theirs = state.humanoids[hi]?.joints ?? [];
      if (theirs.length !== h.joints.length) problems.push(`joint count ${theirs.length} != ${h.joints.length}`);
      h.joints.forEach((j, ji) => {
        const x = theirs[ji];
        if (!x) return;
        if (x.name !== j.name) problems.push(`joint order ${x.name} != ${j.name}`);
        const d = Math.hypot(...j.position.map((v, i) => v - x.centerWorld[i]));
        joints++;
        if (d > worst) {
          worst = d;
          where = `${j.name} at T=${t.T.toFixed(3)}`;
        }
      });
    });
    if (!first) first = state;
    else
      state.humanoids.forEach((h, hi) => h.joints.forEach((j, ji) => {
        const a = first.humanoids[hi]?.joints[ji]?.centerWorld;
        if (a) moved = Math.max(moved, Math.hypot(...a.map((v, i) => v - j.centerWorld[i])));
      }));
  }
  if (joints === 0) problems.push("no joints compared");
  if (!(worst <= TOLERANCE)) problems.push(`joint positions differ by ${worst.toExponential(2)} m (${where})`);
  if (!(moved > 1e-3)) problems.push(`no joint moved more than 1 mm between read-outs (${moved.toExponential(2)} m)`);
  return { moments, joints, worst, where, moved, problems: [...new Set(problems)] };
}

module.exports = { TOLERANCE, complaints, openWithComponent, canvasShot, checkPlays, driverTime };
