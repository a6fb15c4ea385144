"use strict";
// Shared by the browser checks: Debian's Chromium through playwright-core (one browser per
// process, pages opened one after the other), a local web server for the files, X_ITE and
// X3DOM pages that collect every console message, and running the hanim CLI.

const fs = require("fs");
const http = require("http");
const os = require("os");
const path = require("path");
const { execFileSync } = require("child_process");

const root = path.resolve(__dirname, "..");
const projectRoot = path.resolve(root, "../..");
const CHROMIUM = process.env.HANIM_CHROMIUM || "/usr/bin/chromium";
const SKIP = 77; // ctest SKIP_RETURN_CODE

function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(SKIP);
}

// Exits with SKIP when the browser or the npm packages are missing.
function requireBrowser() {
  if (!fs.existsSync(CHROMIUM)) skip(`${CHROMIUM} not found (scripts/setup installs Debian's chromium)`);
  for (const p of ["playwright-core", "x_ite", "x3dom"])
    if (!fs.existsSync(path.join(root, "node_modules", p))) skip(`web/browser/node_modules/${p} missing (scripts/setup-web)`);
  return require(path.join(root, "node_modules", "playwright-core"));
}

async function launch() {
  const { chromium } = requireBrowser();
  // SwiftShader: WebGL without a GPU or a display.
  return chromium.launch({
    executablePath: CHROMIUM,
    args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-gpu-sandbox"],
  });
}

const TYPES = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css",
  ".x3d": "model/x3d+xml", ".x3dv": "model/x3d+vrml", ".wasm": "application/wasm", ".png": "image/png",
  ".svg": "image/svg+xml", ".json": "application/json", ".ttf": "font/ttf", ".woff2": "font/woff2" };

// A static server on 127.0.0.1: `mounts` maps URL prefixes ("/x_ite/") to folders.
function startServer(mounts) {
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(new URL(req.url, "http://x").pathname);
    for (const [prefix, dir] of Object.entries(mounts)) {
      if (!url.startsWith(prefix)) continue;
      const file = path.join(dir, url.slice(prefix.length));
      if (!file.startsWith(dir) || !fs.existsSync(file) || !fs.statSync(file).isFile()) break;
      res.writeHead(200, { "Content-Type": TYPES[path.extname(file)] || "application/octet-stream" });
      fs.createReadStream(file).pipe(res);
      return;
    }
    res.writeHead(404);
    res.end("not found");
  });
  return new Promise((resolve) =>
    server.listen(0, "127.0.0.1", () => resolve({ server, base: `http://127.0.0.1:${server.address().port}` })));
}

// Every console message and page error of `page`, sorted by kind.
function collectConsole(page) {
  const log = { errors: [], warnings: [], messages: [] };
  page.on("console", (m) => {
    const kind = m.type() === "error" ? "errors" : m.type() === "warning" ? "warnings" : "messages";
    log[kind].push(m.text());
  });
  page.on("pageerror", (e) => log.errors.push(`page error: ${e.message}`));
  return log;
}

// Nothing but our own server: a file's absolute URLs (web3d.org textures) are refused.
async function offline(page, base) {
  await page.route((url) => !url.href.startsWith(base + "/"), (route) => route.abort());
}

// Messages about a file's own missing resources (corpus files name textures and Inlines that
// were not copied with them, or web addresses): the input's, not the export's.
const MISSING_RESOURCE = /Failed to load resource|Error loading image|Couldn't load URL|^\s*at |^Error: Not Found|ERR_FAILED|ERR_NAME_NOT_RESOLVED/;
function isMissingResource(text) {
  return text.split("\n").every((l) => !l.trim() || MISSING_RESOURCE.test(l));
}

// Loads `x3dUrl` in X_ITE (served under /x_ite/) and waits until the world is set up.
async function openInXite(browser, base, x3dUrl) {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  const log = collectConsole(page);
  await page.addInitScript({ path: path.join(root, "lib", "probe.js") });
  await offline(page, base);
  await page.goto(`${base}/page/xite.html`, { waitUntil: "domcontentloaded", timeout: 180000 });
  await page.waitForFunction(() => window.X3D && X3D.getBrowser, null, { timeout: 180000 });
  const ok = await page.evaluate(async (url) => {
    const browser = X3D.getBrowser(document.querySelector("x3d-canvas"));
    try {
      await browser.loadURL(new X3D.MFString(url));
      return true;
    } catch (e) {
      console.error(`load failed: ${e?.message ?? e}`);
      return false;
    }
  }, x3dUrl);
  return { page, log, ok };
}

async function posesAt(page, times) {
  return page.evaluate((t) => window.hanimPosesAt(X3D.getBrowser(document.querySelector("x3d-canvas")), t), times);
}

// Loads `x3dUrl` in X3DOM (an <inline> in an <x3d> element) and waits for it; with
// `{ hanim: true }` our HAnim component (web/x3dom/x3dom-hanim.js) is loaded after x3dom.js.
async function openInX3dom(browser, base, x3dUrl, { hanim = false, viewpoint = null } = {}) {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  const log = collectConsole(page);
  await offline(page, base);
  const html = hanim ? "x3dom-hanim.html" : "x3dom.html";
  const vp = viewpoint ? `&viewpoint=${viewpoint.join(",")}` : "";
  await page.goto(`${base}/page/${html}?url=${encodeURIComponent(x3dUrl)}${vp}`, { waitUntil: "domcontentloaded", timeout: 180000 });
  const state = await page
    .waitForFunction(() => document.documentElement.dataset.hanim, null, { timeout: 180000 })
    .then((h) => h.jsonValue())
    .catch(() => "timeout");
  // X3DOM's own log (x3dom.debug, shown with showLog): one paragraph per message.
  const x3domLog = await page.evaluate(() =>
    Array.from(x3dom?.debug?.logContainer?.querySelectorAll("p") ?? []).map((p) => ({ color: p.style.color, text: p.textContent })));
  return { page, log, state, x3domLog };
}

// The pages the checks open (written to a temporary folder served under /page/).
function pagesDir() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "hanim-pages-"));
  fs.writeFileSync(path.join(dir, "xite.html"),
    `<!DOCTYPE html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script src="/x_ite/x_ite.min.js"></script>
<style>x3d-canvas{width:640px;height:480px;display:block}</style></head>
<body><x3d-canvas splashScreen="false"></x3d-canvas></body></html>\n`);
  // X3DOM logs through x3dom.debug; its messages reach the console once debug is active.
  for (const [name, extra] of [["x3dom.html", ""], ["x3dom-hanim.html", `\n<script src="/x3dom-hanim/x3dom-hanim.js"></script>`]])
    fs.writeFileSync(path.join(dir, name),
      `<!DOCTYPE html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script src="/x3dom/x3dom.js"></script>${extra}
<link rel="stylesheet" href="/x3dom/x3dom.css"></head><body>
<x3d width="640px" height="480px" showLog="true"><scene><inline id="model" nameSpaceName="m"></inline></scene></x3d>
<script>
const params = new URLSearchParams(location.search);
const url = params.get("url");
const inline = document.getElementById("model");
// ?viewpoint=x,y,z: a camera of the page's own (an inline's viewpoints are not bound).
if (params.get("viewpoint")) {
  const vp = document.createElement("viewpoint");
  vp.setAttribute("position", params.get("viewpoint").split(",").join(" "));
  inline.parentNode.insertBefore(vp, inline);
}
inline.setAttribute("url", url);
// X3DOM puts the loaded scene's elements under the <inline>: loaded when they are there.
const timer = setInterval(() => {
  if (inline.querySelector("*")) {
    clearInterval(timer);
    document.documentElement.dataset.hanim = "loaded";
  }
}, 100);
</script></body></html>\n`);
  return dir;
}

async function withServer(extraMounts, fn) {
  const pages = pagesDir();
  const { server, base } = await startServer({
    "/x_ite/": path.join(root, "node_modules", "x_ite", "dist") + path.sep,
    "/x3dom/": path.join(root, "node_modules", "x3dom") + path.sep,
    "/x3dom-hanim/": path.join(projectRoot, "web", "x3dom") + path.sep,
    "/page/": pages + path.sep,
    ...extraMounts,
  });
  try {
    return await fn(base);
  } finally {
    server.close();
    fs.rmSync(pages, { recursive: true, force: true });
  }
}

function hanim(cli, args) {
  return execFileSync(cli, args, { encoding: "utf8", stdio: ["ignore", "pipe", "pipe"], maxBuffer: 1 << 28 });
}

function sharedModel(rel) {
  const p = path.join(projectRoot, "..", "shared", "models", "external", rel);
  return fs.existsSync(p) ? p : null;
}

module.exports = { isMissingResource, SKIP, skip, requireBrowser, launch, startServer, withServer, collectConsole, openInXite,
  openInX3dom, posesAt, hanim, sharedModel, projectRoot, root };
