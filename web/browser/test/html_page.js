"use strict";
// The page of `hanim export --html` plays in headless Chromium both from file:// and from a web
// server: it reports "loaded", prints nothing to the console, and its screenshot is not blank
// (pixels that differ from the background colour, counted in the PNG).
// Usage: node web/browser/test/html_page.js HANIM_CLI   (exit 77 = skipped)
const fs = require("fs");
const os = require("os");
const path = require("path");
const zlib = require("zlib");
const s = require("../lib/session.js");

// Pixels of an 8-bit RGB/RGBA PNG (what Chromium writes) that differ from the top-left one.
function nonBackgroundPixels(png) {
  let pos = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (pos < png.length) {
    const len = png.readUInt32BE(pos), type = png.toString("ascii", pos + 4, pos + 8);
    const data = png.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      channels = { 2: 3, 6: 4 }[data[9]];
      if (data[8] !== 8 || !channels || data[12] !== 0) throw new Error("unexpected PNG format");
    } else if (type === "IDAT") idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = [];
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? line[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, Math.floor((a + b) / 2), pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      line[i] = (line[i] + pred) & 255;
    }
    rows.push(line);
    prev = line;
  }
  const bg = rows[0].subarray(0, 3);
  let count = 0;
  for (const line of rows)
    for (let x = 0; x < width; ++x)
      if (Math.abs(line[x * channels] - bg[0]) + Math.abs(line[x * channels + 1] - bg[1]) + Math.abs(line[x * channels + 2] - bg[2]) > 30) count++;
  return { count, total: width * height };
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
    await s.withServer({ "/out/": out + path.sep }, async (base) => {
      for (const name of ["kick", "skinned"]) {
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
