#!/usr/bin/env node
"use strict";
// node inspect.js [--time T ...] [--start DEF ...] [--field DEF.field ...] [--xml] [--vrml] [--pretty] FILE.x3d [FILE2 ...]
// Loads every file in one headless X_ITE browser and prints one JSON object per file (one line
// each, or indented with --pretty) on stdout. See README.md.

const usage = `usage: node inspect.js [--time T ...] [--start DEF ...] [--field DEF.field ...]
                         [--xml] [--vrml] [--pretty] FILE [FILE ...]
  --time T   also report joint positions with every TimeSensor T seconds after its start
             (repeatable; T >= 0)
  --start DEF  also start this TimeSensor when the times begin, as a TouchSensor would
             (startTime = now; repeatable)
  --field DEF.field  also report this field of this node at every --time (repeatable)
  --xml      include X_ITE's serialisation (toXMLString) as "xml"
  --vrml     include X_ITE's serialisation (toVRMLString) as "vrml"
  --pretty   indent the JSON (one object per file, separated by newlines)
  --timing   print load timings to stderr`;

function parseArgs(argv) {
  const opts = { times: [], start: [], fields: [], xml: false, vrml: false, pretty: false, timing: false, files: [] };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--time" || a === "-t") {
      const v = argv[++i];
      const t = Number(v);
      if (v === undefined || !Number.isFinite(t) || t < 0) throw new Error(`--time needs a number >= 0, got ${v}`);
      opts.times.push(t);
    } else if (a.startsWith("--time=")) {
      const t = Number(a.slice(7));
      if (!Number.isFinite(t) || t < 0) throw new Error(`bad ${a}`);
      opts.times.push(t);
    } else if (a === "--start" || a === "--field") {
      const v = argv[++i];
      if (!v) throw new Error(`${a} needs a value`);
      (a === "--start" ? opts.start : opts.fields).push(v);
    } else if (a === "--xml") opts.xml = true;
    else if (a === "--vrml") opts.vrml = true;
    else if (a === "--pretty") opts.pretty = true;
    else if (a === "--timing") opts.timing = true;
    else if (a === "-h" || a === "--help") {
      process.stdout.write(usage + "\n");
      process.exit(0);
    } else if (a === "--") opts.files.push(...argv.slice(i + 1)), (i = argv.length);
    else if (a.startsWith("-") && a.length > 1) throw new Error(`unknown option ${a}`);
    else opts.files.push(a);
  }
  return opts;
}

function write(text) {
  return new Promise((resolve) => {
    if (process.stdout.write(text)) resolve();
    else process.stdout.once("drain", resolve);
  });
}

async function main() {
  let opts;
  try {
    opts = parseArgs(process.argv.slice(2));
  } catch (e) {
    process.stderr.write(`inspect.js: ${e.message}\n${usage}\n`);
    return 2;
  }
  if (!opts.files.length) {
    process.stderr.write(usage + "\n");
    return 2;
  }
  const t0 = Date.now();
  const xite = require("./lib/xite.js");
  const { browser } = await xite.createBrowser();
  const tBrowser = Date.now();
  let failures = 0;
  for (const file of opts.files) {
    const r = await xite.inspectFile(browser, file, opts);
    if (!r.ok) ++failures;
    if (opts.timing) process.stderr.write(`inspect.js: ${file}: ${r.totalMs} ms\n`);
    await write((opts.pretty ? xite.prettyJSON(r) : JSON.stringify(r)) + "\n");
  }
  if (opts.timing)
    process.stderr.write(`inspect.js: start-up ${tBrowser - t0} ms, ${opts.files.length} file(s) ${Date.now() - tBrowser} ms\n`);
  xite.disposeBrowser(browser);
  return failures ? 1 : 0;
}

main().then(
  (code) => {
    // Exit only once stdout has been flushed (a pipe may still hold data).
    process.exitCode = code;
    process.stdout.write("", () => process.exit(code));
  },
  (e) => {
    process.stderr.write(`inspect.js: ${e?.stack ?? e}\n`);
    process.stdout.write("", () => process.exit(3));
  },
);
