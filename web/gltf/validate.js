#!/usr/bin/env node
"use strict";
// validate.js FILE...: the Khronos glTF-Validator's report on each glTF / GLB / VRM file, one JSON
// line per file. Exit 0 when every file has no error and no warning, 1 otherwise, 2 on bad usage
// or when a file cannot be read (or is not recognisable as glTF at all). See README.md.

const fs = require("node:fs");
const path = require("node:path");
const { readInside } = require("./lib/local_files.js");

const SEVERITY = ["error", "warning", "info", "hint"];
const USAGE = "usage: node web/gltf/validate.js FILE [FILE ...]";

// The validator guesses the container from the first byte; naming it from the extension instead
// makes a .glb that is really JSON (or the reverse) an error rather than silently accepted.
// .vrm (VRM 0.x / 1.0) and .vrma (VRM Animation) are GLB files.
function formatOf(file) {
  const ext = path.extname(file).toLowerCase();
  if (ext === ".gltf") return "gltf";
  if (ext === ".glb" || ext === ".vrm" || ext === ".vrma") return "glb";
  return undefined;
}

// The validator's report on one file, reduced to the JSON line we print. Throws if the file
// cannot be read or the validator refuses it outright.
async function validateFile(validator, file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(path.resolve(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    format: formatOf(file),
    maxIssues: 0, // unlimited: report everything, filter nothing
    writeTimestamp: false,
    // .bin / images beside the file. A refusal comes back as an IO_ERROR issue with our reason.
    externalResourceFunction: (uri) => readInside(dir, uri).catch((e) => Promise.reject(e.message)),
  });
  const issues = report.issues;
  return {
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.map(toMessage),
  };
}

function toMessage(m) {
  const out = { code: m.code, severity: SEVERITY[m.severity] ?? String(m.severity), pointer: m.pointer ?? null, message: m.message };
  if (m.offset !== undefined) out.offset = m.offset; // GLB container issues give a byte offset instead of a pointer
  return out;
}

async function main(argv) {
  if (argv.length === 0 || argv.includes("-h") || argv.includes("--help")) {
    console.error(USAGE);
    return 2;
  }
  const option = argv.find((a) => a.startsWith("-") && a !== "-");
  if (option) {
    console.error(`validate.js: unknown option ${option}\n${USAGE}`);
    return 2;
  }
  const validator = require("gltf-validator");
  let status = 0;
  for (const file of argv) {
    let line;
    try {
      line = await validateFile(validator, file);
      if (line.errors > 0 || line.warnings > 0) status = Math.max(status, 1);
    } catch (e) {
      const reason = e instanceof Error ? e.message : String(e);
      console.error(`validate.js: ${file}: ${reason}`);
      line = { file, error: reason };
      status = 2;
    }
    process.stdout.write(JSON.stringify(line) + "\n");
  }
  return status;
}

main(process.argv.slice(2)).then(
  (status) => { process.exitCode = status; },
  (e) => { console.error(`validate.js: ${e && e.stack ? e.stack : e}`); process.exitCode = 2; },
);
